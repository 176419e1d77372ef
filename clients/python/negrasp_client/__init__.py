"""negrasp_client: Python client for the negrasp gateway (negrasp.v1.GraspGateway).

`GraspClient` (client.py) is the entry point and `read_mesh` (mesh_io.py) reads OBJ/PLY with
their part labels (`labelled_points` samples a labelled mesh for the `labels` backend). The
generated protobuf/gRPC modules are `negrasp.v1` (as protoc lays out proto/negrasp/v1) and
`negrasp_client.health_pb2` (grpc.health.v1), built by CMake into build/python from proto/ or by
`pip install ./clients/python`. With PYTHONPATH=build/python the package is complete; with the
source folder clients/python first on the path, health_pb2 is found under build/python too
(pkgutil.extend_path).
"""
import pkgutil

__path__ = pkgutil.extend_path(__path__, __name__)

from .client import (FORBIDDEN_REGIONS, GraspClient, GraspError, MODES,  # noqa: E402
                     build_request, lookahead_steps, save_scene, summarize)
from .mesh_io import Mesh, labelled_points, read_mesh  # noqa: E402

__all__ = ["FORBIDDEN_REGIONS", "GraspClient", "GraspError", "MODES", "Mesh", "build_request",
           "labelled_points", "lookahead_steps", "read_mesh", "save_scene", "summarize"]

"""Builds the negrasp_client wheel: the package's sources plus the stubs generated here from the
repository's proto/ (the same files and layout as CMake's negrasp_python_stubs): negrasp/v1 as
protoc lays it out, so its modules import each other as negrasp.v1.*, and
negrasp_client/health_pb2. google.rpc (error details) comes from googleapis-common-protos, a
dependency in pyproject.toml. The metadata is in pyproject.toml."""
import glob
import os
import sys

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))


class BuildWithStubs(build_py):
    def run(self):
        super().run()
        from grpc_tools import protoc  # the build requirement grpcio-tools
        import pkg_resources

        proto_dir = os.environ.get("NEGRASP_PROTO_DIR", os.path.join(HERE, "..", "..", "proto"))
        protos = sorted(glob.glob(os.path.join(proto_dir, "negrasp", "v1", "*.proto")))
        if not protos:
            sys.exit(f"negrasp_client: no proto/negrasp/v1 at {proto_dir}; set NEGRASP_PROTO_DIR")
        well_known = pkg_resources.resource_filename("grpc_tools", "_proto")
        health_dir = os.path.join(proto_dir, "grpc", "health", "v1")
        # grpc.health.v1 from its own folder, messages only (client.py calls Check by name): a
        # top-level grpc/ would shadow grpcio's grpc package.
        for args in ([f"-I{proto_dir}", f"--python_out={self.build_lib}",
                      f"--grpc_python_out={self.build_lib}"] + protos,
                     [f"-I{health_dir}", f"--python_out={self.build_lib}/negrasp_client",
                      os.path.join(health_dir, "health.proto")]):
            if protoc.main(["protoc", f"-I{well_known}"] + args) != 0:
                sys.exit(f"negrasp_client: protoc failed on {args[-1]}")


setup(cmdclass={"build_py": BuildWithStubs})

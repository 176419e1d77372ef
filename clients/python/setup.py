"""Builds the negrasp_client wheel: the package's sources plus negrasp_client/v1, generated here
from the repository's proto/ (the same files and import fix as CMake's negrasp_python_stubs).
The metadata is in pyproject.toml."""
import os
import sys

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
PROTOS = ["common", "parser", "grounding", "sampler", "physics", "gateway"]


class BuildWithStubs(build_py):
    def run(self):
        super().run()
        from grpc_tools import protoc  # the build requirement grpcio-tools
        import pkg_resources

        proto_dir = os.environ.get("NEGRASP_PROTO_DIR", os.path.join(HERE, "..", "..", "proto"))
        if not os.path.exists(os.path.join(proto_dir, "gateway.proto")):
            sys.exit(f"negrasp_client: no proto/ at {proto_dir}; set NEGRASP_PROTO_DIR")
        out = os.path.join(self.build_lib, "negrasp_client", "v1")
        os.makedirs(out, exist_ok=True)
        well_known = pkg_resources.resource_filename("grpc_tools", "_proto")
        # grpc.health.v1 is generated from its own folder, so its module is health_pb2 inside
        # the package (a top-level grpc/ would shadow grpcio's grpc package).
        for include, files in ((proto_dir, [f"{p}.proto" for p in PROTOS]),
                               (os.path.join(proto_dir, "grpc", "health", "v1"),
                                ["health.proto"])):
            args = ["protoc", f"-I{include}", f"-I{well_known}", f"--python_out={out}",
                    f"--grpc_python_out={out}"] + [os.path.join(include, f) for f in files]
            if protoc.main(args) != 0:
                sys.exit(f"negrasp_client: protoc failed on {files}")
        sys.path.insert(0, HERE)
        import fix_imports
        fix_imports.fix(out)


setup(cmdclass={"build_py": BuildWithStubs})

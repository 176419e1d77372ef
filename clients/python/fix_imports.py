#!/usr/bin/env python3
"""Makes grpc_tools' generated modules import each other as package-relative modules.

protoc emits `import common_pb2 as common__pb2`; inside the negrasp_client.v1 package that must
be `from . import common_pb2 as common__pb2`. Used by proto/CMakeLists.txt (fix_imports.py DIR)
and by setup.py (fix(DIR)).
"""
import pathlib
import re
import sys


def fix(out_dir):
    out = pathlib.Path(out_dir)
    for path in out.glob("*_pb2*.py"):
        text = path.read_text()
        text = re.sub(r"^import (\w+_pb2) as", r"from . import \1 as", text, flags=re.M)
        path.write_text(text)
    (out / "__init__.py").touch()


if __name__ == "__main__":
    fix(sys.argv[1])

#!/usr/bin/env python3
"""The installed negrasp_client package: `pip install` of clients/python into a fresh virtual
environment, then tests that import it from there (never from the source folder or build/python):

* the package and its generated stubs (negrasp.v1 and grpc.health.v1) come from site-packages,
  negrasp.v1's modules importing each other by their full names;
* read_mesh() reads OBJ (negative indices, a/b/c forms, a quad) and PLY (ascii, binary little
  and big endian) into the (vertices, triangles) build_request(mesh=...) takes, and names the
  file and line of bad input;
* health() through the generated stubs against the real negrasp-gateway binary on loopback.

The environment has --system-site-packages (Debian's python3-grpcio, python3-protobuf,
python3-grpc-tools, python3-setuptools) and installs with --no-build-isolation --no-deps, so no
network is needed. The sources are copied first, so the checkout gets no build/ or egg-info.

  package_test.py --bin build/bin --venv build/python-venv [unittest args]
"""
import argparse
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
ARGS = None


def install(venv):
    """A fresh venv at `venv` with clients/python installed; returns its python."""
    shutil.rmtree(venv, ignore_errors=True)
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv], check=True,
                   timeout=120)
    python = os.path.join(venv, "bin", "python")
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "python")
        shutil.copytree(HERE, src, ignore=shutil.ignore_patterns("build", "*.egg-info",
                                                                 "__pycache__"))
        env = dict(os.environ, NEGRASP_PROTO_DIR=os.path.join(ROOT, "proto"),
                   PIP_DISABLE_PIP_VERSION_CHECK="1")
        out = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-deps",
                              "--no-index", "-q", src], env=env, timeout=300,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        if out.returncode != 0:
            raise AssertionError(f"pip install failed:\n{out.stdout.decode()[-3000:]}")
    return python


class InstalledPackageTest(unittest.TestCase):
    def test_package_and_stubs_come_from_site_packages(self):
        import negrasp_client
        from negrasp.v1 import common_pb2, gateway_pb2
        from negrasp_client import health_pb2
        for module in (negrasp_client, common_pb2, gateway_pb2, health_pb2):
            self.assertIn("site-packages", module.__file__)
            self.assertTrue(module.__file__.startswith(sys.prefix), module.__file__)
        self.assertEqual(health_pb2.DESCRIPTOR.package, "grpc.health.v1")
        r = negrasp_client.build_request("Grasp the mug by the body", category="mug")
        self.assertEqual(gateway_pb2.GraspRequest.FromString(r.SerializeToString()), r)


class ReadMeshTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, data):
        path = os.path.join(self.tmp.name, name)
        with open(path, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
        return path

    def test_obj(self):
        from negrasp_client import build_request, read_mesh
        path = self.write("quad.obj", "# a unit quad and a triangle\nv 0 0 0\nv 0.05 0 0\n"
                          "v 0.05 0.05 0\nv 0 0.05 0 1.0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n"
                          "f -4/1 -3 -1\n")
        vertices, triangles = read_mesh(path)
        self.assertEqual(len(vertices), 4)
        self.assertEqual(vertices[2], (0.05, 0.05, 0.0))
        self.assertEqual(triangles, [(0, 1, 2), (0, 2, 3), (0, 1, 3)])
        request = build_request("Grasp the box", category="box", mesh=(vertices, triangles))
        self.assertEqual(len(request.object.mesh.vertices), 12)
        self.assertEqual(list(request.object.mesh.triangles), [0, 1, 2, 0, 2, 3, 0, 1, 3])

    def test_ply_ascii_and_binary(self):
        from negrasp_client import read_mesh
        verts = [(0.0, 0.0, 0.0), (0.06, 0.0, 0.0), (0.0, 0.06, 0.0), (0.0, 0.0, 0.06)]
        faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
        header = ("ply\nformat {fmt} 1.0\ncomment tetrahedron\nelement vertex 4\n"
                  "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                  "element face 4\nproperty list uchar int vertex_indices\nend_header\n")
        ascii_body = "".join(f"{x} {y} {z} 255\n" for x, y, z in verts) + \
            "".join(f"3 {a} {b} {c}\n" for a, b, c in faces)
        meshes = [read_mesh(self.write("a.ply", header.format(fmt="ascii") + ascii_body))]
        for fmt, order in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
            body = b"".join(struct.pack(order + "fffB", x, y, z, 255) for x, y, z in verts)
            body += b"".join(struct.pack(order + "Biii", 3, *f) for f in faces)
            meshes.append(read_mesh(self.write(f"{fmt}.ply",
                                               header.format(fmt=fmt).encode() + body)))
        for vertices, triangles in meshes:
            self.assertEqual(triangles, faces)
            self.assertEqual(len(vertices), 4)
            self.assertAlmostEqual(vertices[1][0], 0.06, places=6)

    def test_bad_input_names_the_place(self):
        from negrasp_client import read_mesh
        with self.assertRaisesRegex(ValueError, r"bad.obj:3: vertex index 7 outside \[0, 2\)"):
            read_mesh(self.write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 8\n"))
        with self.assertRaisesRegex(ValueError, r"bad2.obj:1: .*"):
            read_mesh(self.write("bad2.obj", "v 0 zero 0\n"))
        with self.assertRaisesRegex(ValueError, "PLY body ends early"):
            read_mesh(self.write("short.ply", "ply\nformat binary_little_endian 1.0\n"
                                 "element vertex 2\nproperty float x\nproperty float y\n"
                                 "property float z\nend_header\n\0\0"))
        with self.assertRaisesRegex(ValueError, "unknown mesh format '.stl'"):
            read_mesh(self.write("m.stl", "solid"))


class HealthTest(unittest.TestCase):
    """health() through the generated grpc.health.v1 stubs, against the real gateway."""

    def test_gateway_health(self):
        from negrasp_client import GraspClient
        with tempfile.TemporaryDirectory() as tmp:
            port_file = os.path.join(tmp, "ports")
            proc = subprocess.Popen(
                [os.path.join(ARGS.bin, "negrasp-gateway"), "--listen=127.0.0.1:0",
                 "--metrics_listen=127.0.0.1:0", f"--port_file={port_file}",
                 "--parser=127.0.0.1:1", "--grounding=127.0.0.1:1", "--sampler=127.0.0.1:1",
                 "--physics=127.0.0.1:1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                give_up = time.monotonic() + 60
                while not os.path.exists(port_file):
                    self.assertIsNone(proc.poll(), "negrasp-gateway exited")
                    self.assertLess(time.monotonic(), give_up, "negrasp-gateway did not start")
                    time.sleep(0.05)
                time.sleep(0.05)
                with open(port_file) as f:
                    ports = dict(l.strip().split("=") for l in f if "=" in l)
                with GraspClient(f"127.0.0.1:{ports['grpc_port']}", timeout_s=10) as c:
                    self.assertEqual(c.health(), "SERVING")
                    self.assertEqual(c.health("negrasp.v1.GraspGateway"), "SERVING")
                    self.assertEqual(c.health("negrasp.v1.NoSuchService"), "SERVICE_UNKNOWN")
            finally:
                proc.send_signal(signal.SIGTERM)
                proc.wait(timeout=30)


def main():
    global ARGS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", required=True, help="folder of the built binaries")
    parser.add_argument("--venv", help="where to create the virtual environment")
    parser.add_argument("--inside", action="store_true", help=argparse.SUPPRESS)
    ARGS, rest = parser.parse_known_args()
    if not ARGS.inside:
        bin_dir = os.path.abspath(ARGS.bin)
        python = install(ARGS.venv)
        # Run the tests with the venv's interpreter, away from the source folder.
        os.chdir(tempfile.gettempdir())
        os.execv(python, [python, os.path.abspath(__file__), "--inside", "--bin", bin_dir] + rest)
    sys.path = [p for p in sys.path if os.path.abspath(p or ".") not in (HERE, os.getcwd())]
    unittest.main(argv=[sys.argv[0], "-v"] + rest)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Tests of the negrasp_client Python package.

RequestTest (unit, no server): the generated stubs import, build_request() fills every field
  it is given and the request survives serialization, bad input raises ValueError (an unknown
  forbidden_region name included), the generated negrasp.v1 modules import each other by their
  full names, the grpc.health.v1 messages encode the wire format, summarize() reads a response
  (enums as text), GraspError reads the google.rpc.BadRequest of the status details.
MeshLabelsTest (unit, no server): read_mesh() returns the part labels of PLY (vertex and face
  `label` with `comment part` names) and OBJ (groups), also of the files export_objects writes;
  labelled_points() and build_request(point_labels=...) carry them; bad labels raise ValueError.
SceneTest (unit, no server; needs the built negrasp-cli): save_scene() writes a .glb whose
  header, chunks, node names, materials and hand bounds are checked here with struct and json.
GatewayTest (integration, loopback only): starts the real negrasp-gateway on ephemeral ports
  with its workers pointed at a closed port, and checks through GraspClient: health of the
  server and of negrasp.v1.GraspGateway, INVALID_ARGUMENT for an empty instruction (its
  google.rpc.BadRequest naming the field),
  UNAVAILABLE naming the parse stage for a valid request (so the request crossed the wire
  intact; also with forbidden_region="first_part"), INVALID_ARGUMENT naming forbidden_region
  for a number outside the enum, the client-side deadline, GraspStream (one response per
  request, matched by request_id), the bearer token (none / wrong -> UNAUTHENTICATED, right ->
  admitted) and TLS (verified against a test CA; plaintext refused); the gateway drains and
  exits 0 on SIGTERM.
EndToEndTest (integration): when all five service binaries are built and models/small holds a
  checkpoint, starts them all and requires a real grasp of the example mug with physics
  validation: pose sizes 3 + 3 + 22, contacts, the handle as forbidden part, stages, a physics
  verdict; then a two-box mug read from an OBJ with groups, whose labels reach the grounding's
  labels backend (F is exactly the handle box's points). Skipped (and says why) while a binary
  or the model is missing.

  client_test.py --bin build/bin --python_dir build/python [unittest args, e.g. RequestTest]
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

ARGS = None


def start_service(binary, args, tmp, name):
    """Starts `binary` on ephemeral loopback ports; returns (Popen, grpc_port, log path)."""
    port_file = os.path.join(tmp, f"{name}.ports")
    log_path = os.path.join(tmp, f"{name}.log")
    log = open(log_path, "wb")
    proc = subprocess.Popen(
        [os.path.join(ARGS.bin, binary), "--listen=127.0.0.1:0", "--metrics_listen=127.0.0.1:0",
         f"--port_file={port_file}"] + args,
        stdout=log, stderr=subprocess.STDOUT)
    log.close()  # the child keeps its own descriptor
    give_up = time.monotonic() + 120
    while not os.path.exists(port_file):
        if proc.poll() is not None or time.monotonic() > give_up:
            proc.kill()
            proc.wait()
            with open(log_path, errors="replace") as f:
                raise AssertionError(f"{binary} did not start:\n{f.read()[-3000:]}")
        time.sleep(0.05)
    with open(port_file) as f:
        ports = dict(line.strip().split("=") for line in f if "=" in line)
    return proc, int(ports["grpc_port"]), log_path


def stop_service(proc):
    """SIGTERM, then the exit code (0 = drained cleanly)."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            return "killed"
    return proc.returncode


class RequestTest(unittest.TestCase):
    def test_stubs_import_and_request_round_trips(self):
        from negrasp_client import build_request
        from negrasp.v1 import common_pb2, gateway_pb2
        r = build_request("Grasp the mug by the body but never touch the handle",
                          category="mug", points=[(0.0, 0.01, 0.02), (0.03, 0.04, 0.05)],
                          normals=[(0, 0, 1), (0, 1, 0)],
                          mesh=([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]),
                          mode="smc", num_particles=8, num_steps=10, seed=42, validate=True,
                          physics_required=True, return_all_particles=True,
                          parser_backend="rules", request_id="r-1", object_id="mug-7")
        back = gateway_pb2.GraspRequest.FromString(r.SerializeToString())
        self.assertEqual(back.request_id, "r-1")
        self.assertEqual(back.instruction, "Grasp the mug by the body but never touch the handle")
        self.assertEqual(back.object.category, "mug")
        self.assertEqual(back.object.id, "mug-7")
        self.assertEqual(len(back.object.points.xyz), 6)
        self.assertAlmostEqual(back.object.points.xyz[5], 0.05, places=6)
        self.assertEqual(list(back.object.points.normals), [0, 0, 1, 0, 1, 0])
        self.assertEqual(list(back.object.mesh.triangles), [0, 1, 2])
        self.assertEqual(len(back.object.mesh.vertices), 9)
        self.assertEqual(back.steering.mode, common_pb2.STEERING_MODE_SMC)
        self.assertEqual((back.steering.num_particles, back.steering.num_steps,
                          back.steering.seed), (8, 10, 42))
        self.assertTrue(back.validate and back.physics_required and back.return_all_particles)
        self.assertEqual(back.parser_backend, "rules")

    def test_defaults_ask_for_the_built_in_example(self):
        from negrasp_client import build_request
        r = build_request("Grasp the mug", category="mug")
        self.assertEqual(len(r.object.points.xyz), 0)
        self.assertEqual(len(r.object.mesh.vertices), 0)
        self.assertEqual(r.example_seed, 1)
        self.assertEqual(len(r.request_id), 32, "a request id is generated")

    def test_bad_input_raises(self):
        from negrasp_client import build_request
        with self.assertRaisesRegex(ValueError, "mode must be one of"):
            build_request("x", mode="fast")
        with self.assertRaisesRegex(ValueError, "points: every row needs 3 values"):
            build_request("x", points=[(0, 1)])
        with self.assertRaisesRegex(ValueError, "normals must have one row per point"):
            build_request("x", points=[(0, 1, 2)], normals=[(0, 0, 1), (0, 1, 0)])

    def test_forbidden_region_by_name(self):
        from negrasp_client import FORBIDDEN_REGIONS, build_request, summarize
        from negrasp.v1 import gateway_pb2
        self.assertEqual(build_request("x").forbidden_region, gateway_pb2.FORBIDDEN_REGION_UNION)
        r = build_request("x", forbidden_region="first_part")
        back = gateway_pb2.GraspRequest.FromString(r.SerializeToString())
        self.assertEqual(back.forbidden_region, gateway_pb2.FORBIDDEN_REGION_FIRST_PART)
        self.assertEqual(sorted(FORBIDDEN_REGIONS), ["first_part", "union"])
        with self.assertRaisesRegex(ValueError,
                                    r"forbidden_region must be one of \['first_part', 'union'\], "
                                    r"got 'first'"):
            build_request("x", forbidden_region="first")
        response = gateway_pb2.GraspResponse(unenforced_forbidden_parts=["teapot_spout"])
        self.assertEqual(summarize(response)["unenforced_forbidden_parts"], ["teapot_spout"])
        self.assertEqual(summarize(gateway_pb2.GraspResponse())["unenforced_forbidden_parts"], [])

    def test_lookahead_is_asked_for_and_read_per_step(self):
        from negrasp_client import build_request, lookahead_steps
        from negrasp.v1 import gateway_pb2
        r = build_request("Grasp the mug", category="mug", return_lookahead=True,
                          return_grounding=True)
        self.assertTrue(r.return_lookahead and r.return_grounding)
        self.assertFalse(build_request("Grasp the mug", category="mug").return_lookahead)
        response = gateway_pb2.GraspResponse()
        lookahead = response.sample.lookahead
        lookahead.num_steps, lookahead.num_particles = 2, 1
        for i in range(2):
            for j in range(8):  # slot 0 occupied at step 0, slots 0 and 1 at step 1
                lookahead.contacts.extend([0.01 * i, 0.02 * j, 0.0, 1.0 if j <= i else 0.0])
        steps = lookahead_steps(response)
        self.assertEqual(len(steps), 2)
        self.assertEqual(len(steps[0][0]), 1)
        self.assertEqual(len(steps[1][0]), 2)
        self.assertAlmostEqual(steps[1][0][1][1], 0.02, places=6)
        self.assertEqual(lookahead_steps(gateway_pb2.GraspResponse()), [])
        lookahead.contacts.append(0.0)
        with self.assertRaisesRegex(ValueError, "sample.lookahead: 65 contact values"):
            lookahead_steps(response)

    def test_health_stubs_are_generated(self):
        from negrasp_client import health_pb2
        request = health_pb2.HealthCheckRequest(service="negrasp.v1.GraspGateway")
        self.assertEqual(request.SerializeToString(), b"\x0a\x17negrasp.v1.GraspGateway")
        self.assertEqual(health_pb2.HealthCheckResponse.ServingStatus.Name(1), "SERVING")
        self.assertEqual(health_pb2.DESCRIPTOR.package, "grpc.health.v1")

    def test_generated_modules_import_by_full_name(self):
        """negrasp.v1 as protoc lays out proto/negrasp/v1: gateway_pb2 finds common_pb2 by its
        full name, with no import rewriting."""
        from negrasp.v1 import common_pb2, gateway_pb2
        self.assertEqual(gateway_pb2.DESCRIPTOR.name, "negrasp/v1/gateway.proto")
        self.assertIn("negrasp/v1/common.proto",
                      [d.name for d in gateway_pb2.DESCRIPTOR.dependencies])
        self.assertIs(gateway_pb2.GraspRequest.DESCRIPTOR.fields_by_name["steering"].message_type,
                      common_pb2.SteeringConfig.DESCRIPTOR)

    def test_field_violations_from_status_details(self):
        """GraspError reads google.rpc.BadRequest out of grpc-status-details-bin bytes."""
        import grpc
        from google.rpc import error_details_pb2, status_pb2
        from negrasp_client import GraspError
        bad = error_details_pb2.BadRequest()
        v = bad.field_violations.add()
        v.field, v.description = "steering.num_particles", "must be at most 256"
        status = status_pb2.Status(code=3, message="steering.num_particles: must be at most 256")
        status.details.add().Pack(bad)
        e = GraspError(grpc.StatusCode.INVALID_ARGUMENT, status.message,
                       status.SerializeToString())
        self.assertEqual(e.field_violations, [("steering.num_particles", "must be at most 256")])
        self.assertEqual(GraspError(grpc.StatusCode.UNAVAILABLE, "down").field_violations, [])

    def test_summarize(self):
        from negrasp_client import summarize
        from negrasp.v1 import gateway_pb2
        r = gateway_pb2.GraspResponse(request_id="r", total_s=1.5)
        r.pose.translation.extend([0.1, 0.2, 0.3])
        r.pose.joints.extend([0.0] * 22)
        c = r.contacts.add()
        c.xyz.extend([0, 0, 0.01])
        c.occupancy = 0.9
        c.link_name = "ffdistal"
        r.physics.state = gateway_pb2.PHYSICS_STATE_VALIDATED
        r.stages.add(stage=gateway_pb2.STAGE_GROUND, code=gateway_pb2.STAGE_CODE_SKIPPED)
        r.physics.result.stable = True
        r.physics.result.directions.add().displacement_m = 0.004
        r.physics_candidates_tried = 3
        p = r.sample.particles.add()
        p.refinement.accepted = True
        p.refinement.steps = 40
        p.refinement.before.max_penetration_mm = 8.5
        p.refinement.after.max_penetration_mm = 0.2
        p.refinement.after.contact_links = 5
        r.sample.diagnostics.timings.refine_s = 0.05
        s = summarize(r)
        self.assertEqual(s["physics"]["state"], "validated")
        self.assertEqual(s["stages"][0]["stage"], "ground")
        self.assertEqual(s["stages"][0]["code"], "SKIPPED")
        self.assertEqual(summarize(gateway_pb2.GraspResponse())["physics"]["state"], "skipped")
        self.assertEqual(s["physics"]["candidates_tried"], 3)
        self.assertTrue(s["refinement"]["accepted"])
        self.assertAlmostEqual(s["refinement"]["before"]["max_penetration_mm"], 8.5, places=5)
        self.assertAlmostEqual(s["refinement"]["after"]["max_penetration_mm"], 0.2, places=5)
        self.assertEqual(s["refinement"]["after"]["contact_links"], 5)
        self.assertEqual(s["refinement"]["steps"], 40)
        for got, want in zip(s["pose"]["translation_m"], [0.1, 0.2, 0.3]):
            self.assertAlmostEqual(got, want, places=6)
        self.assertEqual(len(s["pose"]["joints_rad"]), 22)
        self.assertEqual(s["contacts"][0]["link"], "ffdistal")
        self.assertTrue(s["physics"]["stable"])
        self.assertEqual(len(s["physics"]["displacement_m"]), 1)


class MeshLabelsTest(unittest.TestCase):
    """Part labels through read_mesh, labelled_points and build_request."""

    PARTS = "comment part 0 mug_body\ncomment part 1 mug_handle\n"

    def write(self, tmp, name, data):
        path = os.path.join(tmp, name)
        with open(path, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
        return path

    def square_ply(self, comments, vertex_labels=None, face_labels=None, fmt="ascii"):
        """A 4 cm square of faces (0 1 2) and (0 2 3), ascii or binary, labels optional."""
        import struct
        header = (f"ply\nformat {fmt} 1.0\n{comments}element vertex 4\nproperty float x\n"
                  "property float y\nproperty float z\n" +
                  ("property int label\n" if vertex_labels else "") +
                  "element face 2\nproperty list uchar int vertex_indices\n" +
                  ("property int label\n" if face_labels else "") + "end_header\n")
        xyz = [(-0.02, -0.02, 0), (0.02, -0.02, 0), (0.02, 0.02, 0), (-0.02, 0.02, 0)]
        faces = [(0, 1, 2), (0, 2, 3)]
        if fmt == "ascii":
            body = "".join(" ".join(map(str, p + ((vertex_labels[i],) if vertex_labels else ())))
                           + "\n" for i, p in enumerate(xyz))
            body += "".join(" ".join(map(str, (3,) + f + ((face_labels[i],) if face_labels
                                                          else ()))) + "\n"
                            for i, f in enumerate(faces))
            return header + body
        body = b"".join(struct.pack("<fff" + ("i" if vertex_labels else ""),
                                    *(p + ((vertex_labels[i],) if vertex_labels else ())))
                        for i, p in enumerate(xyz))
        body += b"".join(struct.pack("<Biii" + ("i" if face_labels else ""),
                                     *((3,) + f + ((face_labels[i],) if face_labels else ())))
                         for i, f in enumerate(faces))
        return header.encode() + body

    def test_ply_vertex_and_face_labels(self):
        from negrasp_client import read_mesh
        with tempfile.TemporaryDirectory() as tmp:
            vertex = read_mesh(self.write(tmp, "v.ply", self.square_ply(
                self.PARTS, vertex_labels=[1, 0, 1, 1])))
            face = read_mesh(self.write(tmp, "f.ply", self.square_ply(
                self.PARTS, face_labels=[0, 1], fmt="binary_little_endian")))
            plain = read_mesh(self.write(tmp, "p.ply", self.square_ply("")))
        vertices, triangles = vertex  # still unpacks as (vertices, triangles)
        self.assertEqual(triangles, [(0, 1, 2), (0, 2, 3)])
        self.assertEqual(vertex.vertex_labels, [1, 0, 1, 1])
        self.assertIsNone(vertex.face_labels)
        self.assertEqual(vertex.part_names, ["mug_body", "mug_handle"])
        self.assertEqual(face.face_labels, [0, 1])
        self.assertIsNone(face.vertex_labels)
        self.assertEqual(face.part_names, ["mug_body", "mug_handle"])
        self.assertEqual((plain.vertex_labels, plain.face_labels, plain.part_names),
                         (None, None, []))

    def test_obj_groups_name_the_parts(self):
        from negrasp_client import read_mesh
        square = "v -0.02 -0.02 0\nv 0.02 -0.02 0\nv 0.02 0.02 0\nv -0.02 0.02 0\n"
        with tempfile.TemporaryDirectory() as tmp:
            groups = read_mesh(self.write(tmp, "g.obj", square + "g body\nusemtl red\nf 1 2 3\n"
                                          "g handle\nf 1 3 4\ng default\nf 2 3 4\n"))
            materials = read_mesh(self.write(tmp, "m.obj", "# part 0 handle\n" + square +
                                             "usemtl body\nf 1 2 3\nusemtl handle\nf 1 3 4\n"))
        self.assertEqual(groups.face_labels, [0, 1, -1])
        self.assertEqual(groups.part_names, ["body", "handle"])
        self.assertEqual(materials.face_labels, [1, 0])  # the comment fixes handle's label
        self.assertEqual(materials.part_names, ["handle", "body"])

    def test_files_the_cpp_writer_wrote(self):
        from negrasp_client import read_mesh
        tool = os.path.join(ARGS.bin, "export_objects")
        if not os.access(tool, os.X_OK):
            self.skipTest("export_objects not built")
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run([tool, f"--out_dir={tmp}", "--categories=mug", "--seeds=1",
                            "--points=64"], check=True, capture_output=True)
            mesh = read_mesh(os.path.join(tmp, "mug_0000.ply"))
            cloud = read_mesh(os.path.join(tmp, "mug_0000_points.ply"))
        self.assertEqual(mesh.part_names, ["mug_body", "mug_handle"])
        self.assertEqual(len(mesh.face_labels), len(mesh.triangles))
        self.assertEqual(set(mesh.face_labels), {0, 1})
        self.assertEqual(cloud.triangles, [])
        self.assertEqual(len(cloud.vertex_labels), 64)
        self.assertEqual(cloud.part_names, ["mug_body", "mug_handle"])

    def test_labelled_points_reach_the_request(self):
        from negrasp_client import Mesh, build_request, labelled_points, read_mesh
        with tempfile.TemporaryDirectory() as tmp:
            mesh = read_mesh(self.write(tmp, "f.ply", self.square_ply(self.PARTS,
                                                                      face_labels=[0, 1])))
        points, labels = labelled_points(mesh, count=200, seed=3)
        self.assertEqual((len(points), len(labels)), (200, 200))
        self.assertEqual(labelled_points(mesh, count=200, seed=3), (points, labels))
        for (x, y, _), label in zip(points, labels):
            if abs(x - y) > 1e-6:  # face (0 1 2) lies below the diagonal y = x
                self.assertEqual(label, 1 if y > x else 0)
        self.assertEqual(set(labels), {0, 1})
        request = build_request("Grasp the mug but never touch the handle", category="mug",
                                points=points, point_labels=labels, part_names=mesh.part_names,
                                mesh=mesh, grounding_backend="labels")
        self.assertEqual(list(request.object.point_labels), labels)
        self.assertEqual(list(request.object.part_names), ["mug_body", "mug_handle"])
        self.assertEqual(request.grounding_backend, "labels")
        self.assertEqual(len(request.object.mesh.triangles), 6)
        with self.assertRaisesRegex(ValueError, "point_labels: 199 labels for 200 points"):
            build_request("x", points=points, point_labels=labels[1:],
                          part_names=mesh.part_names)
        with self.assertRaisesRegex(ValueError, r"point_labels\[0\]: label 2 has no name"):
            build_request("x", points=points[:1], point_labels=[2], part_names=mesh.part_names)
        with self.assertRaisesRegex(ValueError, "no part labels"):
            labelled_points(Mesh(points, []))

    def test_bad_labels_name_the_file(self):
        from negrasp_client import read_mesh
        with tempfile.TemporaryDirectory() as tmp:
            unnamed = self.write(tmp, "unnamed.ply", self.square_ply(
                "comment part 0 mug_body\n", face_labels=[0, 2]))
            with self.assertRaisesRegex(ValueError, "unnamed.ply: face 1 has label 2, which has "
                                        "no name; add the header line 'comment part 2 <name>'"):
                read_mesh(unnamed)
            nameless = self.write(tmp, "nameless.ply", self.square_ply("", vertex_labels=[0] * 4))
            with self.assertRaisesRegex(ValueError, "nameless.ply: vertex 0 has label 0"):
                read_mesh(nameless)
            fraction = self.write(tmp, "fraction.ply", self.square_ply(
                self.PARTS, face_labels=[0, 0.5]))
            with self.assertRaisesRegex(ValueError, "fraction.ply: face 1 has invalid label 0.5"):
                read_mesh(fraction)


class SceneTest(unittest.TestCase):
    """save_scene() through the built negrasp-cli; the .glb is read back here with struct and
    json, independently of the C++ reader."""

    @staticmethod
    def read_glb(path):
        import json
        import struct
        with open(path, "rb") as f:
            data = f.read()
        magic, version, length = struct.unpack_from("<III", data, 0)
        assert (magic, version, length) == (0x46546C67, 2, len(data)), (magic, version, length)
        json_length, json_type = struct.unpack_from("<II", data, 12)
        assert json_type == 0x4E4F534A
        gltf = json.loads(data[20:20 + json_length])
        bin_length, bin_type = struct.unpack_from("<II", data, 20 + json_length)
        assert bin_type == 0x004E4942 and 28 + json_length + bin_length == len(data)
        return gltf

    def mug(self):
        from negrasp_client import build_request
        from negrasp.v1 import gateway_pb2
        request = build_request("Grasp the mug by the body but never touch the handle",
                                category="mug", example_seed=3)
        response = gateway_pb2.GraspResponse(forbidden_points=412)
        response.pose.translation.extend([0.0, -0.1, 0.0])
        response.pose.axis_angle.extend([0.0, 0.0, 0.0])
        response.pose.joints.extend([0.0] * 22)
        response.sample.particles.add().pose.CopyFrom(response.pose)
        response.parse.parts.add(name="mug_body")
        response.parse.parts.add(name="mug_handle", forbidden=True)
        return request, response

    def test_glb_holds_the_coloured_parts_and_the_hand(self):
        from negrasp_client import save_scene
        request, response = self.mug()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "mug.glb")
            note = save_scene(response, path, request, particles=True,
                              cli=os.path.join(ARGS.bin, "negrasp-cli"))
            gltf = self.read_glb(path)
        self.assertIn("F drawn as object part mug_handle", note)
        root = gltf["nodes"][gltf["scenes"][0]["nodes"][0]]
        names = [gltf["nodes"][i]["name"] for i in root["children"]]
        self.assertEqual(names, ["object/mug_body", "object/mug_handle (F)", "hand", "particle 0"])
        self.assertEqual(len(root["rotation"]), 4)  # z up -> y up
        materials = {m["name"]: m for m in gltf["materials"]}
        self.assertEqual(materials["particle 0"]["alphaMode"], "BLEND")
        red = materials["object/mug_handle (F)"]["pbrMetallicRoughness"]["baseColorFactor"]
        self.assertGreater(red[0], 0.8)
        self.assertLess(red[1], 0.2)
        # The hand's palm is at y = -0.1 m: its bounds straddle it, object frame.
        hand = gltf["meshes"][gltf["nodes"][root["children"][2]]["mesh"]]
        position = gltf["accessors"][hand["primitives"][0]["attributes"]["POSITION"]]
        self.assertLess(position["min"][1], -0.1)
        self.assertGreater(position["count"], 100)

    def test_bad_names_and_failures_raise(self):
        from negrasp_client import save_scene
        request, response = self.mug()
        with self.assertRaisesRegex(ValueError, "must end in .glb or .ply"):
            save_scene(response, "/tmp/mug.obj", request)
        del response.pose.joints[:]
        with self.assertRaisesRegex(RuntimeError, "pose needs 3 \\+ 3 \\+ 22 values"):
            save_scene(response, "/tmp/mug.glb", request, cli=os.path.join(ARGS.bin, "negrasp-cli"))


class GatewayTest(unittest.TestCase):
    """The real gateway, its workers absent (127.0.0.1:1 refuses connections)."""

    WORKERS = ["--parser=127.0.0.1:1", "--grounding=127.0.0.1:1", "--sampler=127.0.0.1:1",
               "--physics=127.0.0.1:1", "--stage_attempts=1"]

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.proc, cls.port, cls.log = start_service("negrasp-gateway", cls.WORKERS, cls.tmp.name,
                                                    "gateway")

    @classmethod
    def tearDownClass(cls):
        code = stop_service(cls.proc)
        cls.tmp.cleanup()
        assert code == 0, f"gateway exit code {code} after SIGTERM"

    def client(self, **kw):
        from negrasp_client import GraspClient
        return GraspClient(f"127.0.0.1:{self.port}", timeout_s=10, **kw)

    def test_health(self):
        with self.client() as c:
            self.assertEqual(c.health(), "SERVING")
            self.assertEqual(c.health("negrasp.v1.GraspGateway"), "SERVING")
            self.assertEqual(c.health("negrasp.v1.NoSuchService"), "SERVICE_UNKNOWN")
            c.wait_until_serving(timeout_s=5)

    def test_invalid_argument_names_the_field(self):
        import grpc
        from negrasp_client import GraspError
        with self.client() as c:
            with self.assertRaises(GraspError) as e:
                c.grasp("", category="mug")
            self.assertEqual(e.exception.code, grpc.StatusCode.INVALID_ARGUMENT)
            self.assertIn("instruction", e.exception.details)
            # The google.rpc.BadRequest in the status details names the same field.
            [(field, description)] = e.exception.field_violations
            self.assertEqual(field, "instruction")
            self.assertIn(description, e.exception.details)

    def test_forbidden_region_reaches_the_gateway(self):
        """With "first_part" the request passes validation (and fails at the absent parse
        stage); a number this client has no name for (a newer enum value, say: proto3 enums are
        open) is answered INVALID_ARGUMENT naming the field."""
        import grpc
        from negrasp_client import GraspError, build_request
        with self.client() as c:
            with self.assertRaises(GraspError) as e:
                c.grasp("Grasp the teapot by the body but do not touch the handle or the spout",
                        category="teapot", forbidden_region="first_part")
            self.assertEqual(e.exception.code, grpc.StatusCode.UNAVAILABLE, str(e.exception))
            self.assertIn("pars", e.exception.details)
            request = build_request("Grasp the mug by the body", category="mug",
                                    request_id="region-7")
            request.forbidden_region = 7
            [response] = list(c.grasp_stream([request]))
        self.assertEqual(response.code, grpc.StatusCode.INVALID_ARGUMENT.value[0], response.error)
        self.assertIn("forbidden_region: unknown value 7", response.error)

    def test_valid_request_reaches_the_parse_stage(self):
        import grpc
        from negrasp_client import GraspError
        with self.client() as c:
            with self.assertRaises(GraspError) as e:
                c.grasp("Grasp the mug by the body but never touch the handle", category="mug")
            self.assertEqual(e.exception.code, grpc.StatusCode.UNAVAILABLE, str(e.exception))
            self.assertIn("pars", e.exception.details)

    def test_client_deadline(self):
        import grpc
        from negrasp_client import GraspError
        with self.client() as c:
            with self.assertRaises(GraspError) as e:
                c.grasp("Grasp the mug by the body", category="mug", timeout_s=1e-6)
            self.assertEqual(e.exception.code, grpc.StatusCode.DEADLINE_EXCEEDED)

    def test_stream_answers_every_request(self):
        from negrasp_client import build_request
        requests = [build_request("Grasp the mug by the body", category="mug",
                                  request_id=f"s-{i}") for i in range(3)]
        with self.client() as c:
            responses = list(c.grasp_stream(requests))
        self.assertEqual(sorted(r.request_id for r in responses), ["s-0", "s-1", "s-2"])
        for r in responses:
            self.assertEqual(r.code, 14, r.error)  # UNAVAILABLE: the parser is absent
            self.assertIn("pars", r.error)

    def test_example_script_runs(self):
        """examples/grasp_mug.py connects, waits for SERVING, calls, and reports the failing
        stage with exit status 1 (the workers are absent here)."""
        example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "examples",
                               "grasp_mug.py")
        env = dict(os.environ, PYTHONPATH=ARGS.python_dir)
        run = subprocess.run([sys.executable, example, f"--target=127.0.0.1:{self.port}",
                              "--timeout_s=10"], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, timeout=60)
        self.assertEqual(run.returncode, 1, run.stderr.decode())
        self.assertIn("grasp failed: UNAVAILABLE", run.stderr.decode())


class SecureGatewayTest(unittest.TestCase):
    """The real gateway with TLS and bearer tokens."""

    TOKEN = "py-client-test-token-5f1c"

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        d = cls.tmp.name
        cls.ca = os.path.join(d, "ca.pem")

        def openssl(*args):
            subprocess.run(["openssl"] + list(args), check=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)

        openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout",
                os.path.join(d, "ca.key"), "-out", cls.ca, "-days", "2", "-subj", "/CN=negrasp-test-ca")
        openssl("req", "-newkey", "rsa:2048", "-nodes", "-keyout", os.path.join(d, "server.key"),
                "-out", os.path.join(d, "server.csr"), "-subj", "/CN=localhost")
        with open(os.path.join(d, "san.ext"), "w") as f:
            f.write("subjectAltName=DNS:localhost,IP:127.0.0.1\n")
        openssl("x509", "-req", "-in", os.path.join(d, "server.csr"), "-CA", cls.ca, "-CAkey",
                os.path.join(d, "ca.key"), "-CAcreateserial", "-out",
                os.path.join(d, "server.pem"), "-days", "2", "-extfile", os.path.join(d, "san.ext"))
        cls.token_file = os.path.join(d, "tokens.txt")
        with open(cls.token_file, "w") as f:
            f.write(cls.TOKEN + "\n")
        cls.proc, cls.port, cls.log = start_service(
            "negrasp-gateway",
            GatewayTest.WORKERS + [f"--tls_cert={d}/server.pem", f"--tls_key={d}/server.key",
                                   f"--auth_tokens_file={cls.token_file}"], d, "gateway-tls")

    @classmethod
    def tearDownClass(cls):
        code = stop_service(cls.proc)
        cls.tmp.cleanup()
        assert code == 0, f"gateway exit code {code} after SIGTERM"

    def client(self, **kw):
        from negrasp_client import GraspClient
        return GraspClient(f"127.0.0.1:{self.port}", timeout_s=10, **kw)

    def test_tls_health_verified_against_the_ca(self):
        with self.client(ca_file=self.ca, server_name="localhost") as c:
            self.assertEqual(c.health(), "SERVING")

    def test_plaintext_is_refused(self):
        from negrasp_client import GraspError
        with self.client() as c, self.assertRaises(GraspError):
            c.health(timeout_s=3)

    def test_bearer_token(self):
        import grpc
        from negrasp_client import GraspError

        def code(**kw):
            with self.client(ca_file=self.ca, server_name="localhost", **kw) as c:
                try:
                    c.grasp("Grasp the mug by the body", category="mug")
                except GraspError as e:
                    return e.code, e.details
            return grpc.StatusCode.OK, ""

        self.assertEqual(code()[0], grpc.StatusCode.UNAUTHENTICATED)
        self.assertEqual(code(token="wrong")[0], grpc.StatusCode.UNAUTHENTICATED)
        admitted, details = code(token_file=self.token_file)
        self.assertEqual(admitted, grpc.StatusCode.UNAVAILABLE, details)  # past auth, no parser
        with open(self.log, errors="replace") as f:
            self.assertNotIn(self.TOKEN, f.read(), "the token must not be logged")


class EndToEndTest(unittest.TestCase):
    """All five real services: a real grasp of the example mug, validated in physics."""

    SERVICES = ["parser", "grounding", "sampler", "physics"]

    def test_grasp_example_mug(self):
        missing = [s for s in self.SERVICES + ["gateway"]
                   if not os.access(os.path.join(ARGS.bin, f"negrasp-{s}"), os.X_OK)]
        if missing:
            self.skipTest(f"not built: {', '.join(missing)}")
        # The services' default --model_dir from build/bin is <source>/models/small.
        model = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "models",
                             "small", "config.json")
        if not os.path.exists(model):
            self.skipTest(f"no trained model at {os.path.normpath(model)}")
        from negrasp_client import GraspClient, summarize
        with tempfile.TemporaryDirectory() as tmp:
            procs, targets = [], {}
            try:
                for s in self.SERVICES:
                    extra = ["--intra_op_threads=1"] if s == "sampler" else []
                    proc, port, _ = start_service(f"negrasp-{s}", extra, tmp, s)
                    procs.append(proc)
                    targets[s] = f"127.0.0.1:{port}"
                    GraspClient(targets[s]).wait_until_serving(timeout_s=120)
                proc, port, _ = start_service(
                    "negrasp-gateway", [f"--{s}={t}" for s, t in targets.items()], tmp,
                    "gateway")
                procs.append(proc)
                with GraspClient(f"127.0.0.1:{port}", timeout_s=300) as c:
                    r = c.grasp("Grasp the mug by the body but never touch the handle",
                                category="mug", example_seed=3, seed=7, validate=True)
                s = summarize(r)
                self.assertEqual(len(s["pose"]["translation_m"]), 3)
                self.assertEqual(len(s["pose"]["axis_angle_rad"]), 3)
                self.assertEqual(len(s["pose"]["joints_rad"]), 22)
                self.assertGreater(len(s["contacts"]), 0)
                self.assertEqual(s["parse"]["forbidden_part"].split("_")[-1], "handle")
                self.assertEqual([st["stage"] for st in s["stages"]][:3],
                                 ["parse", "ground", "sample"])
                self.assertIn(s["physics"]["state"], ("validated", "unavailable"))
                self.labelled_mug_reaches_the_labels_backend(f"127.0.0.1:{port}", tmp)
            finally:
                for p in reversed(procs):
                    stop_service(p)

    def labelled_mug_reaches_the_labels_backend(self, target, tmp):
        """mug_body for x < 0.02 m, mug_handle for x > 0.03 m, as OBJ groups."""
        from negrasp_client import GraspClient, labelled_points, read_mesh
        lines = []
        for n, (name, cx, half) in enumerate([("mug_body", -0.015, (0.035, 0.03, 0.04)),
                                              ("mug_handle", 0.04, (0.01, 0.01, 0.02))]):
            lines += [f"v {cx + sx * half[0]} {sy * half[1]} {sz * half[2]}"
                      for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
            lines.append(f"g {name}")
            quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4),
                     (1, 5, 7, 3)]
            lines += ["f " + " ".join(str(8 * n + i + 1) for i in q) for q in quads]
        path = os.path.join(tmp, "two_box_mug.obj")
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        mesh = read_mesh(path)
        self.assertEqual(mesh.part_names, ["mug_body", "mug_handle"])
        points, labels = labelled_points(mesh, count=1024, seed=2)
        with GraspClient(target, timeout_s=300) as c:
            r = c.grasp("Grasp the mug by the body but never touch the handle", category="mug",
                        points=points, point_labels=labels, part_names=mesh.part_names,
                        mesh=mesh, seed=7, num_particles=4, num_steps=5, return_grounding=True)
        self.assertEqual(r.grounding.backend, "labels")
        handle = [i for i, p in enumerate(points) if p[0] > 0.025]
        self.assertGreater(len(handle), 0)
        self.assertEqual(list(r.grounding.forbidden_indices), handle)
        self.assertEqual(r.forbidden_points, len(handle))


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin", required=True, help="folder of the built binaries")
    parser.add_argument("--python_dir", required=True,
                        help="folder holding negrasp_client and the generated negrasp.v1 and "
                             "google.rpc modules")
    args, rest = parser.parse_known_args()
    ARGS = args
    sys.path.insert(0, args.python_dir)
    unittest.main(argv=[sys.argv[0], "-v"] + rest)


if __name__ == "__main__":
    main()

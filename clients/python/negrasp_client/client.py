"""GraspClient: a small, blocking Python client for the negrasp gateway.

It wraps the generated `negrasp.v1.GraspGateway` stubs with what a robot integrator needs and
nothing more: a channel (plaintext or TLS, optionally mTLS), a bearer token sent with every
call, a deadline on every call, request building from plain Python values, and errors as one
exception type that carries the gRPC code.

    from negrasp_client import GraspClient

    with GraspClient("127.0.0.1:7000", timeout_s=60) as client:
        client.wait_until_serving(timeout_s=30)
        response = client.grasp("Grasp the mug by the body but never touch the handle",
                                category="mug", validate=True)
        print(list(response.pose.translation), summarize(response)["physics"]["state"])

It is not an asynchronous client (use grpc.aio with the stubs in negrasp.v1 for that),
and it does not retry: the gateway already retries each stage on another replica.
"""
import os
import shutil
import subprocess
import tempfile
import time
import uuid

import grpc

from negrasp.v1 import common_pb2, gateway_pb2, gateway_pb2_grpc

from . import health_pb2

# Steering modes by name (common.proto SteeringMode).
MODES = {
    "full": common_pb2.STEERING_MODE_FULL,
    "bon": common_pb2.STEERING_MODE_BON,
    "cfg": common_pb2.STEERING_MODE_CFG,
    "smc": common_pb2.STEERING_MODE_SMC,
    "single": common_pb2.STEERING_MODE_SINGLE,
}

# Which forbidden parts form F and prompt B when an instruction forbids several, by name
# (gateway.proto ForbiddenRegion): every part ("union"), or the paper's first named part only.
FORBIDDEN_REGIONS = {
    "union": gateway_pb2.FORBIDDEN_REGION_UNION,
    "first_part": gateway_pb2.FORBIDDEN_REGION_FIRST_PART,
}

DEFAULT_MAX_MESSAGE_BYTES = 64 << 20  # the servers' --max_message_bytes default


# The trailer that carries a google.rpc.Status with the error's typed details (gRPC's
# grpc-status-details-bin; docs/reference.md, Serving).
_STATUS_DETAILS_KEY = "grpc-status-details-bin"


class GraspError(Exception):
    """A failed call: `code` is the grpc.StatusCode, `details` the server's message.

    The gateway names the failing stage in the message ("parse: ...", "sampler: ...").
    `field_violations` lists (field, description) pairs from the google.rpc.BadRequest an
    INVALID_ARGUMENT carries, e.g. [("steering.num_particles", "must be at most 256")], so a
    caller can point at the request field; empty for other errors.
    """

    def __init__(self, code, details, status_details=b""):
        super().__init__(f"{code.name}: {details}")
        self.code = code
        self.details = details
        self._status_details = status_details

    @classmethod
    def from_rpc_error(cls, error):
        trailers = dict(error.trailing_metadata() or ())
        return cls(error.code(), error.details(), trailers.get(_STATUS_DETAILS_KEY, b""))

    @property
    def field_violations(self):
        if not self._status_details:
            return []
        # google.rpc from googleapis-common-protos (a dependency of the wheel); CMake's
        # build/python generates the same modules from proto/google/rpc.
        try:
            from google.rpc import error_details_pb2, status_pb2
        except ImportError as e:
            raise ImportError("GraspError.field_violations needs google.rpc: pip install "
                              "googleapis-common-protos") from e

        status = status_pb2.Status.FromString(self._status_details)
        violations = []
        for detail in status.details:
            bad_request = error_details_pb2.BadRequest()
            if detail.Unpack(bad_request):
                violations.extend((v.field, v.description) for v in bad_request.field_violations)
        return violations


def _read(path):
    with open(path, "rb") as f:
        return f.read()


class GraspClient:
    """A connection to the negrasp gateway (or, for health(), any negrasp service).

    Args:
      target: "host:port", or any gRPC target ("dns:///gateway.example:7000").
      timeout_s: default deadline of each call, seconds; the gateway propagates it to every
        stage, so a call never outlives it.
      token / token_file: bearer token sent as `authorization: Bearer <token>` (the gateway's
        --auth_tokens_file). Send tokens over TLS only; plaintext is for loopback tests.
      tls: use TLS. ca_file verifies the server (default: the system roots); cert_file and
        key_file present a client certificate (mTLS); server_name overrides the name expected
        in the server certificate (e.g. "localhost" when dialling 127.0.0.1).
    Thread safety: one client may be shared by threads; gRPC channels are thread-safe.
    """

    def __init__(self, target="127.0.0.1:7000", *, timeout_s=60.0, token=None, token_file=None,
                 tls=False, ca_file=None, cert_file=None, key_file=None, server_name=None,
                 max_message_bytes=DEFAULT_MAX_MESSAGE_BYTES):
        if token is not None and token_file is not None:
            raise ValueError("give token or token_file, not both")
        if token_file is not None:
            token = _read(token_file).decode("utf-8").strip()
        if (cert_file is None) != (key_file is None):
            raise ValueError("mTLS needs both cert_file and key_file")
        self.target = target
        self.timeout_s = float(timeout_s)
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        options = [
            ("grpc.max_send_message_length", max_message_bytes),
            ("grpc.max_receive_message_length", max_message_bytes),
            ("grpc.keepalive_time_ms", 30000),
            ("grpc.keepalive_timeout_ms", 10000),
        ]
        if tls or ca_file or cert_file:
            if server_name:
                options.append(("grpc.ssl_target_name_override", server_name))
            credentials = grpc.ssl_channel_credentials(
                root_certificates=_read(ca_file) if ca_file else None,
                private_key=_read(key_file) if key_file else None,
                certificate_chain=_read(cert_file) if cert_file else None)
            self._channel = grpc.secure_channel(target, credentials, options=options)
        else:
            self._channel = grpc.insecure_channel(target, options=options)
        self._stub = gateway_pb2_grpc.GraspGatewayStub(self._channel)
        # grpc.health.v1.Health/Check by name: only its messages are generated (setup.py).
        self._health_check = self._channel.unary_unary(
            "/grpc.health.v1.Health/Check",
            request_serializer=health_pb2.HealthCheckRequest.SerializeToString,
            response_deserializer=health_pb2.HealthCheckResponse.FromString)

    # -- lifecycle ----------------------------------------------------------------------------

    def close(self):
        self._channel.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -- calls ---------------------------------------------------------------------------------

    def _metadata_with(self, request_id=None):
        md = list(self._metadata)
        if request_id:
            md.append(("x-request-id", request_id))
        return md

    def health(self, service="", timeout_s=5.0):
        """grpc.health.v1 status of `service` ("" = the whole server): "SERVING",
        "NOT_SERVING", "SERVICE_UNKNOWN" or "UNKNOWN". Raises GraspError when unreachable."""
        try:
            reply = self._health_check(health_pb2.HealthCheckRequest(service=service),
                                       timeout=timeout_s, metadata=self._metadata)
        except grpc.RpcError as e:
            if e.code() == grpc.StatusCode.NOT_FOUND:
                return "SERVICE_UNKNOWN"
            raise GraspError.from_rpc_error(e) from None
        return health_pb2.HealthCheckResponse.ServingStatus.Name(reply.status)

    def wait_until_serving(self, service="", timeout_s=60.0):
        """Blocks until health(service) is SERVING; raises GraspError(DEADLINE_EXCEEDED)."""
        give_up = time.monotonic() + timeout_s
        last = "no answer"
        while True:
            try:
                last = self.health(service, timeout_s=2.0)
                if last == "SERVING":
                    return
            except GraspError as e:
                last = str(e)
            if time.monotonic() > give_up:
                raise GraspError(grpc.StatusCode.DEADLINE_EXCEEDED,
                                 f"{self.target} not SERVING after {timeout_s} s ({last})")
            time.sleep(0.2)

    def grasp(self, instruction, *, timeout_s=None, **request_fields):
        """One grasp. Keyword arguments are those of build_request(). Returns the
        gateway_pb2.GraspResponse; raises GraspError with the call's gRPC code on failure."""
        request = build_request(instruction, **request_fields)
        try:
            return self._stub.Grasp(request, timeout=self._timeout(timeout_s),
                                    metadata=self._metadata_with(request.request_id))
        except grpc.RpcError as e:
            raise GraspError.from_rpc_error(e) from None

    def grasp_stream(self, requests, *, timeout_s=None):
        """Batch form: yields one GraspResponse per request (GraspRequest messages, e.g. from
        build_request), in completion order, matched by request_id. A failed request comes
        back with a non-zero `code` and `error`; a failed stream raises GraspError. timeout_s
        bounds the whole stream."""
        try:
            for response in self._stub.GraspStream(iter(requests),
                                                   timeout=self._timeout(timeout_s),
                                                   metadata=self._metadata_with()):
                yield response
        except grpc.RpcError as e:
            raise GraspError.from_rpc_error(e) from None

    def _timeout(self, timeout_s):
        return self.timeout_s if timeout_s is None else float(timeout_s)


def build_request(instruction, *, category=None, points=None, normals=None, mesh=None,
                  object_id="", example_seed=1, mode="full", num_particles=0, num_steps=0,
                  seed=1, validate=False, physics_required=False, return_all_particles=False,
                  parser_backend="", request_id=None, steering=None, return_lookahead=False,
                  return_grounding=False, point_labels=None, part_names=None,
                  grounding_backend="", forbidden_region="union"):
    """A gateway_pb2.GraspRequest from plain values.

    Args:
      instruction: e.g. "Grasp the mug by the body but never touch the handle".
      category: object category ("mug", "frying_pan", ...; see the ontology).
      points: object surface points in metres, object frame: an iterable of (x, y, z) or a
        numpy array of shape (N, 3). normals: the same shape, optional.
      mesh: (vertices, triangles): vertices (V, 3) metres, triangles (T, 3) vertex indices;
        needed for physics validation. With neither points nor mesh, the gateway builds its
        built-in procedural instance of `category` with `example_seed`.
      mode: "full", "bon", "cfg", "smc" or "single"; num_particles / num_steps 0 = defaults
        (16, 25); seed 0 = random (echoed back in the response).
      steering: a common_pb2.SteeringConfig for the other knobs; mode, num_particles,
        num_steps and seed above are written into it.
      validate: run physics on the chosen grasp; physics_required: fail the request if
        physics is down (otherwise the grasp comes back marked "unavailable").
      return_lookahead: the sampler's per-step look-ahead contacts in
        response.sample.lookahead (lookahead_steps() reads them; save_scene draws them).
        N x S x 34 values must stay within 262144, else INVALID_ARGUMENT.
      return_grounding: the object's points and the grounding's per-point labels and
        confidences in response.object_points and response.grounding.
      point_labels, part_names: the object's own part per point (an index into part_names),
        for the grounding's `labels` backend; labelled_points(read_mesh(path)) gives both for
        a labelled file (see mesh_io.py for the label formats).
      grounding_backend: "" (labels when point_labels are given, else the server default),
        "labels", "learned" or "torchscript".
      forbidden_region: for an instruction that forbids several parts, "union" (every part is
        avoided) or "first_part" (the paper's rule: only the first named part; the others come
        back in response.unenforced_forbidden_parts).
    """
    if mode not in MODES:
        raise ValueError(f"mode must be one of {sorted(MODES)}, got {mode!r}")
    if forbidden_region not in FORBIDDEN_REGIONS:
        raise ValueError(f"forbidden_region must be one of {sorted(FORBIDDEN_REGIONS)}, "
                         f"got {forbidden_region!r}")
    request = gateway_pb2.GraspRequest(
        request_id=request_id or uuid.uuid4().hex,
        instruction=instruction,
        validate=validate,
        physics_required=physics_required,
        return_all_particles=return_all_particles,
        parser_backend=parser_backend,
        example_seed=example_seed,
        return_lookahead=return_lookahead,
        return_grounding=return_grounding,
        grounding_backend=grounding_backend,
        forbidden_region=FORBIDDEN_REGIONS[forbidden_region])
    obj = request.object
    obj.id = object_id
    if category:
        obj.category = category
    if points is not None:
        obj.points.xyz.extend(_flatten3(points, "points"))
        if normals is not None:
            obj.points.normals.extend(_flatten3(normals, "normals"))
            if len(obj.points.normals) != len(obj.points.xyz):
                raise ValueError("normals must have one row per point")
    if point_labels is not None:
        labels = [int(v) for v in point_labels]
        names = list(part_names or ())
        if len(labels) * 3 != len(obj.points.xyz):
            raise ValueError(f"point_labels: {len(labels)} labels for "
                             f"{len(obj.points.xyz) // 3} points")
        for i, label in enumerate(labels):
            if not 0 <= label < len(names) or not names[label]:
                raise ValueError(f"point_labels[{i}]: label {label} has no name in part_names "
                                 f"({len(names)} names)")
        obj.point_labels.extend(labels)
        obj.part_names.extend(names)
    elif part_names:
        raise ValueError("part_names: given without point_labels")
    if mesh is not None:
        vertices, triangles = mesh[0], mesh[1]
        obj.mesh.vertices.extend(_flatten3(vertices, "mesh vertices"))
        obj.mesh.triangles.extend(int(i) for i in _flatten3(triangles, "mesh triangles"))
    if steering is not None:
        request.steering.CopyFrom(steering)
    request.steering.mode = MODES[mode]
    request.steering.num_particles = num_particles
    request.steering.num_steps = num_steps
    request.steering.seed = seed
    return request


def _flatten3(rows, what):
    flat = []
    for row in rows:
        row = list(row)
        if len(row) != 3:
            raise ValueError(f"{what}: every row needs 3 values, got {len(row)}")
        flat.extend(float(v) for v in row)
    return flat


def _enum_text(enum, value, prefix):
    """An enum value's name without its prefix ("VALIDATED"); "" for UNSPECIFIED, as the C++
    side's proto/enum_names.h."""
    name = enum.Name(value) if value in enum.values() else ""
    return "" if name.endswith("_UNSPECIFIED") else name[len(prefix):]


def summarize(response):
    """A plain dict of what an integrator acts on: pose, contacts, parse, physics, timings."""
    pose = response.pose
    out = {
        "request_id": response.request_id,
        "pose": {
            "translation_m": list(pose.translation),
            "axis_angle_rad": list(pose.axis_angle),
            "joints_rad": list(pose.joints),
        },
        "contacts": [{"xyz_m": list(c.xyz), "occupancy": c.occupancy,
                      "link": c.link_name or c.link} for c in response.contacts],
        "parse": {
            "prompt_a": response.parse.prompt_a,
            "prompt_b": response.parse.prompt_b,
            "forbidden_part": response.parse.forbidden_part,
            "backend": response.parse.backend,
        },
        "forbidden_points": response.forbidden_points,
        # Forbidden parts the grasp may touch (forbidden_region="first_part" only).
        "unenforced_forbidden_parts": list(response.unenforced_forbidden_parts),
        "physics": {"state": _enum_text(gateway_pb2.PhysicsState, response.physics.state,
                                        "PHYSICS_STATE_").lower() or "skipped"},
        "stages": [{"stage": _enum_text(gateway_pb2.Stage, s.stage, "STAGE_").lower(),
                    "code": _enum_text(gateway_pb2.StageCode, s.code, "STAGE_CODE_"),
                    "duration_s": s.duration_s, "attempts": s.attempts}
                   for s in response.stages],
        "total_s": response.total_s,
    }
    if response.physics.HasField("result"):
        r = response.physics.result
        out["physics"].update({
            "stable": r.stable,
            "max_penetration_m": r.max_penetration_m,
            "reason": r.reason,
            "displacement_m": [d.displacement_m for d in r.directions],
        })
    out["physics"]["candidates_tried"] = response.physics_candidates_tried
    # Test-time refinement of the returned grasp (point-cloud estimates, before and after).
    sample = response.sample
    if 0 <= sample.selected < len(sample.particles):
        chosen = sample.particles[sample.selected]
        if chosen.HasField("refinement"):
            rep = chosen.refinement

            def measures(m):
                return {"max_penetration_mm": m.max_penetration_mm,
                        "forbidden_distance_mm": m.forbidden_distance_mm,
                        "contact_links": m.contact_links}

            out["refinement"] = {
                "accepted": rep.accepted,
                "rejected_reason": rep.rejected_reason,
                "steps": rep.steps,
                "before": measures(rep.before),
                "after": measures(rep.after),
                "refine_s": sample.diagnostics.timings.refine_s,
            }
    return out


def lookahead_steps(response):
    """The recorded look-ahead (build_request(return_lookahead=True)) as one list per step of
    one list per particle of its occupied contact slots, each (x, y, z) in metres; [] when the
    response has none. Row k of a step is the population's row k then (sampler.proto,
    LookaheadTrajectories: after a resampling, rows follow SamplerDiagnostics.resampling)."""
    lookahead = response.sample.lookahead
    n, values = lookahead.num_particles, lookahead.contacts
    slot_values = 4  # x, y, z, occupancy
    if len(values) != lookahead.num_steps * n * 8 * slot_values:
        raise ValueError(f"sample.lookahead: {len(values)} contact values for "
                         f"{lookahead.num_steps} steps x {n} particles")
    steps = []
    for i in range(lookahead.num_steps):
        particles = []
        for k in range(n):
            base = (i * n + k) * 8 * slot_values
            particles.append([tuple(values[a:a + 3])
                              for a in range(base, base + 8 * slot_values, slot_values)
                              if values[a + 3] > 0.5])
        steps.append(particles)
    return steps


def _find_cli(cli):
    """negrasp-cli: `cli`, $NEGRASP_CLI, PATH, or the build/bin of the checkout this file is in
    (build/python/negrasp_client or clients/python/negrasp_client)."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [cli, os.environ.get("NEGRASP_CLI"), shutil.which("negrasp-cli"),
                  os.path.join(here, "..", "..", "bin", "negrasp-cli"),
                  os.path.join(here, "..", "..", "..", "build", "bin", "negrasp-cli")]
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return c
    raise FileNotFoundError("negrasp-cli not found: pass cli=, set NEGRASP_CLI or build it "
                            "(scripts/build.sh)")


def save_scene(response, path, request, *, particles=False, cli=None, timeout_s=120.0):
    """Writes the grasp for a viewer: `path` ending in .glb (glTF binary, opens in any glTF
    viewer) or .ply. The object has a colour per part and the forbidden part in red; the chosen
    hand is the posed ShadowHand mesh; particles=True adds every returned particle's hand,
    translucent (ask grasp() for return_all_particles=True).

    `request` is the GraspRequest the response answers (build_request() or your own): the
    response does not carry the object. The scene is built by `negrasp-cli scene`, so the hand
    model is the C++ one the services use; see _find_cli for where it is looked up. Returns the
    CLI's note on what F in the picture is. Raises ValueError for a bad file name and
    RuntimeError with the CLI's message when it fails.
    """
    if not str(path).lower().endswith((".glb", ".ply")):
        raise ValueError(f"save_scene: '{path}' must end in .glb or .ply")
    binary = _find_cli(cli)
    with tempfile.TemporaryDirectory() as tmp:
        request_file = os.path.join(tmp, "request.pb")
        response_file = os.path.join(tmp, "response.pb")
        with open(request_file, "wb") as f:
            f.write(request.SerializeToString())
        with open(response_file, "wb") as f:
            f.write(response.SerializeToString())
        args = [binary, "scene", f"--request_file={request_file}",
                f"--response_file={response_file}", f"--scene={path}"]
        if particles:
            args.append("--scene_particles")
        done = subprocess.run(args, capture_output=True, text=True, timeout=timeout_s)
    if done.returncode != 0:
        raise RuntimeError(f"save_scene: {done.stderr.strip()}")
    return done.stderr.strip()


__all__ = ["FORBIDDEN_REGIONS", "GraspClient", "GraspError", "MODES", "build_request", "save_scene",
           "summarize"]

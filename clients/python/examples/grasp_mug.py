#!/usr/bin/env python3
"""Grasp the example mug by its body, never touching the handle, and print the result.

A starting point for robot integrators: copy it, replace the built-in example object with your
own points or mesh (object frame, metres), and send the pose to your controller.

  PYTHONPATH=build/python /usr/bin/python3 clients/python/examples/grasp_mug.py \
      --target=127.0.0.1:7000 [--token_file=tokens.txt --ca=ca.pem --server_name=localhost]

The pose is the DexGYS 28-vector split into translation (m), axis-angle (rad) and the 22
ShadowHand joint angles (rad) in the documented order; it maps hand points to the object frame
as p_obj = R(axis_angle) p_hand + translation.
"""
import argparse
import json
import sys

from negrasp_client import GraspClient, GraspError, summarize


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--target", default="127.0.0.1:7000", help="gateway host:port")
    parser.add_argument("--instruction",
                        default="Grasp the mug by the body but never touch the handle")
    parser.add_argument("--category", default="mug")
    parser.add_argument("--example_seed", type=int, default=1,
                        help="which procedural mug the gateway builds")
    parser.add_argument("--seed", type=int, default=1, help="sampler seed (0 = random)")
    parser.add_argument("--no_validate", action="store_true", help="skip physics validation")
    parser.add_argument("--timeout_s", type=float, default=120.0)
    parser.add_argument("--token_file", help="bearer token for the gateway")
    parser.add_argument("--ca", help="PEM CA to verify the gateway (enables TLS)")
    parser.add_argument("--cert", help="PEM client certificate (mTLS)")
    parser.add_argument("--key", help="PEM client key (mTLS)")
    parser.add_argument("--server_name", help="name in the gateway's certificate")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    args = parser.parse_args()

    client = GraspClient(args.target, timeout_s=args.timeout_s, token_file=args.token_file,
                         ca_file=args.ca, cert_file=args.cert, key_file=args.key,
                         server_name=args.server_name)
    with client:
        try:
            client.wait_until_serving(timeout_s=30)
            response = client.grasp(args.instruction, category=args.category,
                                    example_seed=args.example_seed, seed=args.seed,
                                    validate=not args.no_validate)
        except GraspError as e:
            # e.code is the grpc.StatusCode; the message names the failing stage, and an
            # INVALID_ARGUMENT's field_violations name the request field.
            print(f"grasp failed: {e}", file=sys.stderr)
            for field, description in e.field_violations:
                print(f"  request field {field}: {description}", file=sys.stderr)
            return 1

    s = summarize(response)
    if args.json:
        print(json.dumps(s, indent=2))
        return 0
    p = s["pose"]
    print(f"request {s['request_id']} in {s['total_s']:.2f} s")
    print(f"parse: A = {s['parse']['prompt_a']!r}, B = {s['parse']['prompt_b']!r}, "
          f"forbidden = {s['parse']['forbidden_part'] or '-'} "
          f"({s['forbidden_points']} points)")
    print("pose:")
    print("  translation (m):   " + " ".join(f"{v:+.4f}" for v in p["translation_m"]))
    print("  axis-angle (rad):  " + " ".join(f"{v:+.4f}" for v in p["axis_angle_rad"]))
    print("  joints (rad):      " + " ".join(f"{v:+.3f}" for v in p["joints_rad"]))
    print("contacts:")
    for c in s["contacts"]:
        if c["occupancy"] > 0.5:  # only occupied slots are contacts
            xyz = " ".join(f"{v:+.4f}" for v in c["xyz_m"])
            print(f"  {c['link']!s:<14} at {xyz} m (occupancy {c['occupancy']:.2f})")
    ph = s["physics"]
    if "stable" in ph:
        disp = ", ".join(f"{d * 1000:.1f}" for d in ph["displacement_m"])
        print(f"physics: {ph['state']}, stable = {ph['stable']}, max penetration "
              f"{ph['max_penetration_m'] * 1000:.2f} mm, displacement per direction (mm): {disp}"
              + (f" ({ph['reason']})" if ph["reason"] else ""))
    else:
        print(f"physics: {ph['state']}")
    for st in s["stages"]:
        print(f"  stage {st['stage']:<9} {st['code']:<12} {st['duration_s'] * 1000:8.1f} ms "
              f"x{st['attempts']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

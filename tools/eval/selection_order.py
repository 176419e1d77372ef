#!/usr/bin/env python3
"""How well orderings of the refined candidates predict physics.

Reads candidates/<method>.jsonl written by `negrasp-eval run --candidates_physics=ADDR` (every
refined candidate of each request validated, in the final selection's order) and prints, as
Markdown, the stable share that each ordering would have returned, and the stable share of the
candidates by links in contact. Reorderings only act within the top tier (clear of F by the
selection margin and executable), so no rule here can pick a candidate closer to F than the
first pick's rung allows.

  tools/eval/selection_order.py out/selection/train400/candidates/full.jsonl [--margin_mm 10]
"""
import argparse
import collections
import json
import random

PENETRATION_TOLERANCE_MM = 1.0  # the physics protocol's gate (common/physics/protocol.h)
VIOLATION_MM = 4.0  # τ_v, the metrics' contact threshold


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("candidates")
    ap.add_argument("--margin_mm", type=float, default=10.0, help="the selection margin m")
    ap.add_argument("--bootstrap", type=int, default=5000)
    args = ap.parse_args()
    rows = [json.loads(line) for line in open(args.candidates)]
    rows = [r for r in rows if "candidates" in r]

    def top_tier(c):
        return c["clearance_mm"] >= args.margin_mm and c["penetration_mm"] <= PENETRATION_TOLERANCE_MM

    rules = {
        "first in the selection's order": None,
        "most links in contact, then closest": lambda c: (-c["contact_links"], c["object_distance_mm"]),
        "closest to the object": lambda c: (c["object_distance_mm"],),
        "least estimated penetration": lambda c: (c["penetration_mm"], c["object_distance_mm"]),
        "largest clearance from F": lambda c: (-c["clearance_mm"],),
        "highest max potential": lambda c: (-c["max_potential"], c["object_distance_mm"]),
    }
    n = len(rows)
    first = [int(r["candidates"][0]["stable"]) for r in rows]
    print(f"{n} requests; some candidate stable in {sum(any(c['stable'] for c in r['candidates']) for r in rows)}\n")
    print("| pick | stable | violating (< 4 mm) | paired Δ vs first, 95 % bootstrap |")
    print("|---|---:|---:|---|")
    rng = random.Random(1)
    for name, key in rules.items():
        picks = []
        for r in rows:
            cs = r["candidates"]
            pick = cs[0]
            tier = [c for c in cs if top_tier(c)]
            if key is not None and tier and top_tier(cs[0]):
                pick = min(tier, key=key)
            picks.append(pick)
        stable = [int(p["stable"]) for p in picks]
        d = [s - f for s, f in zip(stable, first)]
        boot = sorted(sum(rng.choice(d) for _ in d) / n * 100 for _ in range(args.bootstrap))
        lo, hi = boot[int(0.025 * len(boot))], boot[int(0.975 * len(boot)) - 1]
        viol = sum(p["clearance_mm"] < VIOLATION_MM for p in picks)
        delta = "–" if key is None else f"{sum(d) / n * 100:+.1f} [{lo:+.1f}, {hi:+.1f}]"
        print(f"| {name} | {sum(stable)} ({sum(stable) / n * 100:.1f} %) | {viol} | {delta} |")
    by_links = collections.defaultdict(lambda: [0, 0])
    for r in rows:
        for c in r["candidates"]:
            if top_tier(c):
                by_links[c["contact_links"]][0] += 1
                by_links[c["contact_links"]][1] += int(c["stable"])
    print("\n| links in contact (top tier) | candidates | stable |")
    print("|---:|---:|---:|")
    for k, (m, s) in sorted(by_links.items()):
        print(f"| {k} | {m} | {s / m * 100:.0f} % |")
    reasons = collections.Counter(
        c["reason"].split(" under")[0].split(" >=")[0] for r in rows for c in r["candidates"] if not c["stable"])
    print("\nUnstable candidates by reason: " + ", ".join(f"{k} {v}" for k, v in reasons.most_common(4)))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Reliability diagram of the grounding head's per-point confidence (issue 22, item 3).

Reads the CSV that `negrasp-train-grounding --family_eval --reliability_csv=FILE` writes
(condition,lo,hi,points,mean_confidence,accuracy; one line per bin) and draws, per condition,
observed accuracy against mean confidence for every non-empty bin (marker area ~ share of points),
with the diagonal of perfect calibration and each condition's ECE in the legend.

    /usr/bin/python3 tools/train_grounding/plot_reliability.py \
        docs/results/grounding-heldout/reliability.csv docs/results/grounding-heldout/reliability.png
"""
import csv
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_bins(path):
    conditions = OrderedDict()
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            conditions.setdefault(row["condition"], []).append(
                {k: float(row[k]) for k in ("lo", "hi", "points", "mean_confidence", "accuracy")}
            )
    return conditions


def ece(bins):
    total = sum(b["points"] for b in bins)
    return sum(b["points"] / total * abs(b["accuracy"] - b["mean_confidence"])
               for b in bins if b["points"] > 0) if total else 0.0


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: plot_reliability.py RELIABILITY.csv OUT.png")
    conditions = read_bins(argv[1])
    fig, (ax, hist) = plt.subplots(1, 2, figsize=(11, 4.8), gridspec_kw={"width_ratios": [3, 2]})
    ax.plot([0, 1], [0, 1], color="0.6", linestyle="--", linewidth=1, label="perfect calibration")
    markers = ["o", "s", "^", "D", "v"]
    n = len(conditions)
    width = 0.1 / (n + 1)
    for k, (name, bins) in enumerate(conditions.items()):
        total = sum(b["points"] for b in bins)
        used = [b for b in bins if b["points"] > 0]
        xs = [b["mean_confidence"] for b in used]
        ys = [b["accuracy"] for b in used]
        sizes = [20 + 400 * b["points"] / total for b in used]
        line, = ax.plot(xs, ys, marker=markers[k % len(markers)], markersize=0, linewidth=1.4,
                        label=f"{name} (ECE {ece(bins):.3f})")
        ax.scatter(xs, ys, s=sizes, color=line.get_color(), marker=markers[k % len(markers)],
                   zorder=3, alpha=0.8)
        hist.bar([b["lo"] + (k + 0.5) * width for b in bins],
                 [b["points"] / total for b in bins], width=width, align="edge",
                 color=line.get_color(), label=name)
    ax.set_xlim(0.3, 1.0)
    ax.set_ylim(0.2, 1.0)
    ax.set_xlabel("mean per-point confidence in the bin")
    ax.set_ylabel("observed accuracy (predicted part = true part)")
    ax.set_title("Reliability of the grounding head's confidence\n(10 equal bins; marker area ~ share of points)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    hist.set_yscale("log")
    hist.set_xlim(0.0, 1.0)
    hist.set_xlabel("confidence bin")
    hist.set_ylabel("share of points (log)")
    hist.set_title("Where the confidence lies")
    hist.grid(alpha=0.3, axis="y")
    hist.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)


if __name__ == "__main__":
    main(sys.argv)

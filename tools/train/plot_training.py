#!/usr/bin/python3
"""Loss curves of one negrasp-train run, read from its log (the trainer's step and validation
lines), as a labelled PNG: training loss terms per logged step, held-out validation losses, and
the physics-aware terms when the run had them.

  tools/train/plot_training.py models/small/train.log models/small/loss_curves.png
"""
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STEP = re.compile(r"step (\d+)/\d+ \| loss ([\d.]+) \(grasp ([\d.]+) coord ([\d.]+) occ ([\d.]+) "
                  r"link ([\d.]+)\)")
VAL = re.compile(r"\[val step (\d+)\] loss ([\d.]+) \(grasp ([\d.]+) coord ([\d.]+) occ ([\d.]+) "
                 r"link ([\d.]+)\).*?(?:x1_hat penetration ([\d.]+) mm, slot-link ([\d.]+) mm, "
                 r"slot-object ([\d.]+) mm)?$")
TERMS = ["grasp", "coord", "occ", "link"]


def parse(path):
    train, val = [], []
    with open(path, encoding="utf-8") as f:
        for raw in f:
            for line in raw.replace("\r", "\n").split("\n"):
                m = VAL.search(line)
                if m:
                    val.append([float(x) if x is not None else None for x in m.groups()])
                    continue
                m = STEP.search(line)
                if m:
                    train.append([float(x) for x in m.groups()])
    return train, val


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_training.py TRAIN_LOG OUT.png")
    train, val = parse(sys.argv[1])
    if not train:
        sys.exit(f"{sys.argv[1]}: no training step lines")
    has_physics = any(v[6] is not None for v in val)
    fig, axes = plt.subplots(1, 3 if has_physics else 2, figsize=(15 if has_physics else 10, 4))
    ax = axes[0]
    steps = [t[0] for t in train]
    for i, name in enumerate(TERMS):
        ax.plot(steps, [t[2 + i] for t in train], label=name)
    ax.set(title="training losses (mean over each log interval)", xlabel="step",
           ylabel="loss (unweighted)")
    ax.legend()
    ax.grid(alpha=0.3)
    ax = axes[1]
    vsteps = [v[0] for v in val]
    for i, name in enumerate(TERMS):
        ax.plot(vsteps, [v[2 + i] for v in val], marker="o", label=name)
    ax.set(title="held-out validation losses", xlabel="step", ylabel="loss (unweighted)")
    ax.legend()
    ax.grid(alpha=0.3)
    if has_physics:
        ax = axes[2]
        for i, name in enumerate(["x̂₁ penetration", "slot to named link", "slot to object"]):
            ax.plot(vsteps, [v[6 + i] for v in val], marker="o", label=name)
        ax.set(title="held-out physics-aware terms", xlabel="step", ylabel="mm")
        ax.legend()
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()

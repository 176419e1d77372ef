#!/usr/bin/python3
"""Labelled figures of a negrasp-eval run, drawn with matplotlib from the run's own outputs.

    plot_results.py out/eval/results.json --report=out/eval/report.md --out_dir=out/eval
    plot_results.py sweeps.json --plots=versus_n,methods --prefix=sweeps- --out_dir=docs/...
    plot_results.py --load=load-unary.csv,load-stream.csv --out_dir=docs/...

Inputs are what negrasp-eval score writes: results.json (macro averages per method and the
stratified paired bootstrap of each method against the baseline) and report.md (its per-cell
table is the only place per-cell rates are written). Error bars are the 95 % bootstrap interval
of the difference to the baseline, placed on the baseline's value; the baseline itself has none.

Figures (PNG, 150 dpi): methods.png (Viol. and CSR per method), cells.png (per cell, one method),
versus_n.png (full steering against N), sweeps.png (one panel per block of the paper's sweep
tables, from results.json's sweep_tables), load.png (negrasp-bench CSVs). With --markdown the script
prints the report's figure section (image links and captions) on stdout, so the captions live
beside the code that draws the figures.
"""

import argparse
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # files only; no display on build machines
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

# Metric keys of results.json drawn here, with their axis labels.
# Both are rates in [0, 1] (common/scores/scores.h): Viol. = the hand touches F, CSR = no
# violation, the target part hit and the object contacted (Eq. 9).
METRICS = (("viol", "Viol. ↓ (%, hand touches F)"),
           ("csr", "CSR ↑ (%, no violation, target hit, contact)"))
COLOURS = {"viol": "#d62728", "csr": "#2ca02c"}
# Paper order of the main methods; sweep variants follow in file order.
METHOD_ORDER = ("single", "bon", "cfg", "smc", "full")
DPI = 150


def fail(message):
    sys.stderr.write("plot_results: %s\n" % message)
    sys.exit(1)


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        fail("cannot read %s: %s" % (path, e))
    if not isinstance(data.get("methods"), dict) or not data["methods"]:
        fail("%s has no 'methods' object (is it negrasp-eval's results.json?)" % path)
    return data


def ordered_methods(results):
    names = list(results["methods"])
    main = [m for m in METHOD_ORDER if m in names]
    return main + [m for m in names if m not in main]


def baseline_of(results):
    """The method every bootstrap difference is taken against (absent from bootstrap_vs_*)."""
    keys = [k for k in results if k.startswith("bootstrap_vs_")]
    return keys[0][len("bootstrap_vs_"):] if keys else None


def interval(results, method, metric):
    """(low, high) of the method's rate from the bootstrap of its difference to the baseline."""
    base = baseline_of(results)
    if base is None or method == base:
        return None
    boot = results["bootstrap_vs_" + base].get(method, {}).get(metric)
    value = results["methods"][base]["macro"][metric]
    # JSON null: a rate or interval that is not a number (no case, no physics).
    if boot is None or None in (value, boot["low"], boot["high"]):
        return None
    return value + boot["low"], value + boot["high"]


def bars_with_intervals(ax, labels, values, intervals, colour):
    """Horizontal bars in % with asymmetric error bars where an interval exists."""
    ys = range(len(labels))
    ax.barh(ys, [100 * v for v in values], color=colour, height=0.6)
    for y, v, iv in zip(ys, values, intervals):
        if iv is not None:
            ax.errorbar(100 * v, y, xerr=[[100 * (v - iv[0])], [100 * (iv[1] - v)]],
                        fmt="none", ecolor="black", capsize=3, lw=1)
        # The value goes right of the bar and of its interval so neither hides it.
        ax.text(100 * max(v, iv[1] if iv else v), y, "  %.1f" % (100 * v), va="center",
                ha="left", fontsize=8)
    ax.set_yticks(list(ys))
    ax.set_yticklabels(labels)
    if not ax.yaxis_inverted():  # the axes share y: invert once
        ax.invert_yaxis()
    ax.grid(axis="x", color="#dddddd")
    ax.set_axisbelow(True)


def case_summary(results):
    return "%d cases evaluated, macro over %d (category, forbidden part) cells" % (
        results.get("cases_evaluated", 0),
        next(iter(results["methods"].values())).get("cells", 0))


def plot_methods(results, path, title):
    methods = ordered_methods(results)
    base = baseline_of(results)
    fig, axes = plt.subplots(1, 2, figsize=(11, 1.2 + 0.42 * len(methods)), sharey=True)
    for ax, (metric, label) in zip(axes, METRICS):
        values = [results["methods"][m]["macro"][metric] for m in methods]
        bars_with_intervals(ax, methods, values, [interval(results, m, metric) for m in methods],
                            COLOURS[metric])
        ax.set_xlabel(label)
        ax.set_xlim(0, 100 if metric == "csr" else max(10, 115 * max(values)))
    axes[0].set_ylabel("method")
    handle = axes[1].errorbar([], [], xerr=[], fmt="none", ecolor="black", capsize=3)
    fig.legend([handle], ["95 %% stratified paired bootstrap interval of the difference to %s, "
                          "placed on %s" % (base, base)], loc="lower center", frameon=False)
    fig.suptitle("%s\n%s" % (title, case_summary(results)))
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def per_cell_table(report_path):
    """{method: [(cell, n, viol, csr)]} from the report's per-cell table (rates in [0, 1])."""
    try:
        with open(report_path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        fail("cannot read %s: %s" % (report_path, e))
    try:
        start = next(i for i, l in enumerate(lines) if l.startswith("## Per cell"))
    except StopIteration:
        fail("%s has no '## Per cell' table" % report_path)
    rows = [l for l in lines[start + 1:] if l.startswith("|")]
    if len(rows) < 3:
        fail("%s: the per-cell table is empty" % report_path)
    header = [c.strip() for c in rows[0].strip("|").split("|")]
    methods = header[2:]
    table = {m: [] for m in methods}
    for row in rows[2:]:
        cells = [c.strip() for c in row.strip("|").split("|")]
        if len(cells) != len(header):
            fail("%s: per-cell row has %d columns, header %d: %s" %
                 (report_path, len(cells), len(header), row))
        for m, value in zip(methods, cells[2:]):
            match = re.fullmatch(r"(\d+) / (\d+)", value)
            if not match:
                fail("%s: '%s' is not 'Viol / CSR'" % (report_path, value))
            table[m].append((cells[0], int(cells[1]), int(match.group(1)) / 100.0,
                             int(match.group(2)) / 100.0))
    return table


def plot_cells(table, method, path, title):
    rows = table[method]
    labels = ["%s (n=%d)" % (cell, n) for cell, n, _, _ in rows]
    fig, axes = plt.subplots(1, 2, figsize=(11, 1.5 + 0.22 * len(rows)), sharey=True)
    for ax, (metric, label), column in zip(axes, METRICS, (2, 3)):
        ys = range(len(rows))
        ax.barh(ys, [100 * r[column] for r in rows], color=COLOURS[metric], height=0.7)
        ax.set_yticks(list(ys))
        ax.set_yticklabels(labels, fontsize=7)
        if not ax.yaxis_inverted():  # the axes share y: invert once
            ax.invert_yaxis()
        ax.set_xlim(0, 100)
        ax.set_xlabel(label)
        ax.grid(axis="x", color="#dddddd")
        ax.set_axisbelow(True)
    axes[0].set_ylabel("cell: category/forbidden part (test cases)")
    handles = [matplotlib.patches.Patch(color=COLOURS[m], label=label) for m, label in METRICS]
    fig.legend(handles=handles, loc="lower center", ncol=2, frameon=False)
    fig.suptitle("%s\nper cell, method %s (no interval: most cells hold few cases)" %
                 (title, method))
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def particles_of(method):
    """N of a full-steering method ("full" runs the default 16), else None."""
    if method == "full":
        return 16
    match = re.fullmatch(r"full@N=(\d+)", method)
    return int(match.group(1)) if match else None


def plot_versus_n(results, path, title):
    points = sorted((particles_of(m), m) for m in results["methods"] if particles_of(m))
    if len(points) < 2:
        return False
    base = baseline_of(results)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, (metric, label) in zip(axes, METRICS):
        ns = [n for n, _ in points]
        values = [100 * results["methods"][m]["macro"][metric] for _, m in points]
        low, high = [], []
        for (n, m), v in zip(points, values):
            iv = interval(results, m, metric)
            low.append(v - 100 * iv[0] if iv else 0)
            high.append(100 * iv[1] - v if iv else 0)
        ax.errorbar(ns, values, yerr=[low, high], color=COLOURS[metric], marker="o", capsize=3,
                    label="full steering (95 % bootstrap interval)")
        if base in results["methods"]:
            ax.axhline(100 * results["methods"][base]["macro"][metric], color="grey", ls="--",
                       label="%s, N = 16" % base)
        ax.set_xscale("log", base=2)
        ax.set_xticks(ns)
        ax.set_xticklabels([str(n) for n in ns])
        ax.set_xlabel("particles N (log scale)")
        ax.set_ylabel(label)
        ax.grid(color="#dddddd")
        ax.legend(fontsize=8)
    fig.suptitle("%s\n%s" % (title, case_summary(results)))
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return True


def read_load_csv(path):
    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail("cannot read %s: %s" % (path, e))
    needed = {"concurrency", "rps", "p50_ms", "p99_ms", "errors"}
    if not rows or not needed <= set(rows[0]):
        fail("%s: expected negrasp-bench columns %s" % (path, ", ".join(sorted(needed))))
    return rows


def plot_load(csv_paths, path, title):
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    ticks = set()
    for csv_path in csv_paths:
        rows = read_load_csv(csv_path)
        name = os.path.splitext(os.path.basename(csv_path))[0]
        # A file may hold several sweeps (e.g. 8 then 48 requests per level): one line each.
        for count in sorted({r["count"] for r in rows}, key=int):
            sweep = [r for r in rows if r["count"] == count]
            label = "%s, %s requests per level" % (name, count)
            c = [int(r["concurrency"]) for r in sweep]
            ticks.update(c)
            left.plot(c, [float(r["rps"]) for r in sweep], marker="o", label=label)
            line, = right.plot(c, [float(r["p50_ms"]) for r in sweep], marker="o",
                               label="%s: p50" % label)
            right.plot(c, [float(r["p99_ms"]) for r in sweep], marker="s", ls="--",
                       color=line.get_color(), label="%s: p99" % label)
    for ax in (left, right):
        ax.set_xscale("log", base=2)
        ax.set_xticks(sorted(ticks))
        ax.set_xticklabels([str(t) for t in sorted(ticks)])
        ax.set_xlabel("requests in flight (log scale)")
        ax.grid(color="#dddddd")
        ax.legend(fontsize=7)
    left.set_ylabel("throughput (requests/s)")
    right.set_ylabel("latency (ms)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


# The sweep panels' metrics (rates in [0, 1]); TSR joins Viol. and CSR because the sweeps move it
# most here.
SWEEP_METRICS = (("viol", "Viol.", "#d62728"), ("csr", "CSR", "#2ca02c"), ("tsr", "TSR", "#1f77b4"))


def plot_sweeps(results, path, title):
    """One panel per swept axis: macro Viol., CSR and TSR per setting, the final one marked."""
    blocks = [b for t in results.get("sweep_tables", []) for b in t["blocks"]]
    if not blocks:
        return False
    cols = 3
    rows = math.ceil(len(blocks) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.9 * rows), squeeze=False)
    vs_full = results.get("bootstrap_vs_full", {})
    for ax, block in zip(axes.flat, blocks):
        labels = [r["label"].replace(" (final)", "*") for r in block["rows"]]
        xs = list(range(len(labels)))
        for metric, name, colour in SWEEP_METRICS:
            values, low, high = [], [], []
            for r in block["rows"]:
                v = results["methods"][r["method"]]["macro"].get(metric)
                v = 100 * v if isinstance(v, (int, float)) else float("nan")
                values.append(v)
                iv = vs_full.get(r["method"], {}).get(metric)
                low.append(100 * (iv["difference"] - iv["low"]) if iv else 0)
                high.append(100 * (iv["high"] - iv["difference"]) if iv else 0)
            ax.errorbar(xs, values, yerr=[low, high], color=colour, marker="o", capsize=3,
                        label=name)
        final = [i for i, r in enumerate(block["rows"]) if r["method"] == "full"]
        for i in final:
            ax.axvline(i, color="#bbbbbb", ls=":", zorder=0)
        ax.set_xticks(xs)
        ax.set_xticklabels(labels, rotation=20, ha="right", fontsize=8)
        ax.set_ylim(-5, 118)  # room above 100 % for the legend, clear of every point
        ax.set_ylabel("macro rate (%)")
        ax.set_title(block["axis"], fontsize=10)
        ax.grid(color="#dddddd")
        ax.legend(fontsize=7, loc="upper center", ncol=3)
    for ax in list(axes.flat)[len(blocks):]:
        ax.axis("off")
    fig.suptitle("%s: the paper's sweep tables (* = final configuration)\n%s"
                 % (title, case_summary(results)))
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return True


CAPTIONS = {
    "methods": "Viol. and CSR per method (macro over cells); error bars: 95 % stratified paired "
               "bootstrap interval of the difference to the baseline, placed on its value.",
    "cells": "Viol. and CSR per (category, forbidden part) cell for one method; n = test cases.",
    "versus_n": "Viol. and CSR of full steering against the particle count N, with the "
                "baseline at N = 16 dashed.",
    "sweeps": "Macro Viol., CSR and TSR for each setting of the paper's sweep tables (one panel "
              "per axis, every other knob at the final configuration, marked *); error bars: "
              "95 % stratified paired interval of the difference to the final configuration.",
    "load": "Gateway throughput and latency against requests in flight (negrasp-bench).",
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="?", help="negrasp-eval results.json")
    parser.add_argument("--report", help="report.md whose per-cell table cells.png draws")
    parser.add_argument("--out_dir", required=True)
    parser.add_argument("--plots", default="methods,cells,versus_n,sweeps",
                        help="comma-separated subset of methods,cells,versus_n,sweeps")
    parser.add_argument("--prefix", default="", help="file name prefix of every figure")
    parser.add_argument("--cell_method", default="full", help="method of the per-cell figure")
    parser.add_argument("--title", default="NegGrasp test split")
    parser.add_argument("--load", default="", help="comma-separated negrasp-bench CSVs")
    parser.add_argument("--markdown", action="store_true",
                        help="print the figure section of the report on stdout")
    args = parser.parse_args()

    plots = [p for p in args.plots.split(",") if p]
    unknown = sorted(set(plots) - {"methods", "cells", "versus_n", "sweeps"})
    if unknown:
        fail("--plots: unknown figure(s) %s (known: methods, cells, versus_n, sweeps)"
             % ", ".join(unknown))
    if args.results is None and not args.load:
        fail("give a results.json, --load, or both")
    os.makedirs(args.out_dir, exist_ok=True)
    made = []

    def out(name):
        return os.path.join(args.out_dir, args.prefix + name + ".png")

    if args.results is not None:
        results = load_json(args.results)
        if "methods" in plots:
            plot_methods(results, out("methods"), args.title)
            made.append("methods")
        if "cells" in plots and args.report:
            table = per_cell_table(args.report)
            method = args.cell_method if args.cell_method in table else list(table)[-1]
            plot_cells(table, method, out("cells"), args.title)
            made.append("cells")
        if "versus_n" in plots and plot_versus_n(results, out("versus_n"), args.title):
            made.append("versus_n")
        if "sweeps" in plots and plot_sweeps(results, out("sweeps"), args.title):
            made.append("sweeps")
    if args.load:
        plot_load([p for p in args.load.split(",") if p], out("load"),
                  "Gateway load (negrasp-bench)")
        made.append("load")
    if args.markdown:
        for name in made:
            print("\n![%s](%s%s.png)\n\n%s" % (CAPTIONS[name].split(";")[0].rstrip("."),
                                               args.prefix, name, CAPTIONS[name]))
    elif made:
        print("plot_results: wrote %s" % ", ".join(out(n) for n in made), file=sys.stderr)


if __name__ == "__main__":
    main()

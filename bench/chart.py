"""Draws docs/benchmarks.png from build/bench/results.json (bench/run.cjs).

Usage: python3 bench/chart.py RESULTS.json OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = {
    "zeroCopy": "#1b7837",
    "copy": "#7fbf7b",
    "perItem": "#d9f0d3",
    "three": "#2166ac",
    "glmatrix": "#92c5de",
    "native": "#762a83",
    "floor": "#bbbbbb",
}


def main(src, out):
    r = json.load(open(src))
    ops = r["ops"]
    rows = r["rows"]
    fig, ax = plt.subplots(figsize=(11, 5.2), dpi=110)
    width = 0.8 / len(rows)
    for k, row in enumerate(rows):
        xs = [i + (k - (len(rows) - 1) / 2) * width for i in range(len(ops))]
        ys = [row["median"][op] for op, _ in ops]
        bars = ax.bar(xs, ys, width * 0.95, label=row["name"], color=COLORS.get(row["key"], "#999999"), edgecolor="#333333", linewidth=0.4)
        for b, y in zip(bars, ys):
            ax.text(b.get_x() + b.get_width() / 2, y * 1.06, f"{y:.0f}" if y >= 10 else f"{y:.1f}", ha="center", va="bottom", fontsize=6.5, rotation=90)
    ax.set_yscale("log")
    ax.set_xticks(range(len(ops)))
    ax.set_xticklabels([label for _, label in ops])
    ax.set_ylabel("ns per item (CPU time, median of the runs; log scale)")
    top = max(max(row["median"].values()) for row in rows)
    ax.set_ylim(top=top * 4)
    ax.set_title(f"RotLab vs three.js, gl-matrix and native C++: n = {r['n']:,} random rotations, median of {r['reps']}")
    ax.legend(fontsize=8, ncol=3, loc="upper left")
    ax.grid(axis="y", which="both", alpha=0.25)
    fig.tight_layout()
    fig.savefig(out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

#!/usr/bin/env python3
"""Draws the curves of `optionher report --plots DIR`.

It only draws: every number comes from curve_bands.csv, which the report computes (mean and std
over seeds of the window-smoothed values at each iteration). For each task it writes

  DIR/success_<task>.png       one panel per option count, one line per algorithm, mean ± std band
  DIR/option_usage_<task>.png  one panel per algorithm and option count, the options' mean shares
                               of steps stacked (they sum to one)

Each PNG is written to a temporary name and renamed, so a reader never sees half a file.

usage: plot_curves.py BANDS_CSV OUT_DIR --metric NAME --window N
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


LEGEND_INCHES = 0.45  # room below the panels for the figure legend


def read_bands(path):
    """{(task, algorithm, options, metric, option): {"iteration", "mean", "std"} arrays}, file order."""
    curves = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["task"], row["algorithm"], row["options"], row["metric"], row["option"])
            curve = curves.setdefault(key, {"iteration": [], "mean": [], "std": []})
            curve["iteration"].append(int(row["iteration"]))
            curve["mean"].append(float(row["mean"]))
            curve["std"].append(float(row["std"]))
    return {key: {name: np.array(values) for name, values in curve.items()} for key, curve in curves.items()}


def unique(values):
    return list(dict.fromkeys(values))


def options_sorted(options):
    return sorted(unique(options), key=lambda o: (o != "", int(o) if o else 0))


def panel_title(task, options):
    return f"{task}, {options} options" if options else task


def save(fig, path):
    tmp = f"{path}.tmp.{os.getpid()}.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def plot_success(curves, task, metric, window, colours, out_dir):
    keys = [k for k in curves if k[0] == task and k[3] != "option_usage"]
    panels = options_sorted(k[2] for k in keys)
    # Long labels (rows that name their variant) get one legend line each, below the panels.
    labels_all = unique(k[1] for k in keys)
    ncol = min(len(labels_all), 6) if max(len(a) for a in labels_all) <= 24 else 1
    legend_inches = 0.25 * -(-len(labels_all) // ncol) + 0.2
    width = max(4.4 * len(panels), 7.5 if ncol == 1 else 0)
    height = 3.2 + legend_inches
    fig, axes = plt.subplots(1, len(panels), figsize=(width, height), squeeze=False, sharey=True)
    for ax, options in zip(axes[0], panels):
        for key in (k for k in keys if k[2] == options):
            c = curves[key]
            ax.plot(c["iteration"], c["mean"], color=colours[key[1]], label=key[1], linewidth=1.4)
            ax.fill_between(c["iteration"], c["mean"] - c["std"], c["mean"] + c["std"], color=colours[key[1]],
                            alpha=0.2, linewidth=0)
        ax.set_title(panel_title(task, options))
        ax.set_xlabel("iteration")
        ax.grid(alpha=0.3)
        if "success" in metric:
            ax.set_ylim(-0.02, 1.02)
    axes[0][0].set_ylabel(f"{metric} (mean ± std, window {window})")
    handles, labels = [], []
    for ax in axes[0]:
        for h, label in zip(*ax.get_legend_handles_labels()):
            if label not in labels:
                handles.append(h)
                labels.append(label)
    fig.legend(handles, labels, loc="lower center", ncol=ncol, frameon=False, fontsize=8 if ncol == 1 else None)
    fig.tight_layout(rect=(0, legend_inches / height, 1, 1))
    save(fig, os.path.join(out_dir, f"success_{task}.png"))


def plot_usage(curves, task, window, out_dir):
    keys = [k for k in curves if k[0] == task and k[3] == "option_usage"]
    if not keys:
        return
    algorithms = unique(k[1] for k in keys)
    columns = options_sorted(k[2] for k in keys)
    height = 2.6 * len(algorithms) + 0.8
    fig, axes = plt.subplots(len(algorithms), len(columns), figsize=(4.0 * len(columns), height), squeeze=False,
                             sharex=True, sharey=True)
    most = max(int(k[4]) for k in keys) + 1
    palette = plt.get_cmap("tab10" if most <= 10 else "viridis")
    colour = [palette(o if most <= 10 else o / (most - 1)) for o in range(most)]
    for r, algorithm in enumerate(algorithms):
        for c, options in enumerate(columns):
            ax = axes[r][c]
            shares = sorted((int(k[4]), curves[k]) for k in keys if k[1] == algorithm and k[2] == options)
            if not shares:
                ax.set_axis_off()
                continue
            iterations = shares[0][1]["iteration"]
            ax.stackplot(iterations, [s["mean"] for _, s in shares], colors=colour[: len(shares)],
                         labels=[f"o{o}" for o, _ in shares])
            ax.set_title(f"{algorithm}, {options} options" if options else algorithm, fontsize=10)
            ax.set_ylim(0, 1)
            ax.margins(x=0)
            if r == len(algorithms) - 1:
                ax.set_xlabel("iteration")
            if c == 0:
                ax.set_ylabel("share of steps")
    handles = [plt.Rectangle((0, 0), 1, 1, color=colour[o]) for o in range(most)]
    fig.legend(handles, [f"o{o}" for o in range(most)], loc="lower center", ncol=min(most, 8), frameon=False)
    fig.suptitle(f"{task}: option usage (mean over seeds, window {window})")
    fig.tight_layout(rect=(0, LEGEND_INCHES / height, 1, 1 - 0.4 / height))
    save(fig, os.path.join(out_dir, f"option_usage_{task}.png"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bands", help="curve_bands.csv written by `optionher report --plots`")
    parser.add_argument("out_dir")
    parser.add_argument("--metric", required=True)
    parser.add_argument("--window", type=int, required=True)
    args = parser.parse_args()
    curves = read_bands(args.bands)
    if not curves:
        sys.exit(f"{args.bands} holds no curves")
    algorithms = unique(k[1] for k in curves)
    palette = plt.get_cmap("tab10" if len(algorithms) <= 10 else "tab20")
    colours = {a: palette(i % palette.N) for i, a in enumerate(algorithms)}
    for task in unique(k[0] for k in curves):
        plot_success(curves, task, args.metric, args.window, colours, args.out_dir)
        plot_usage(curves, task, args.window, args.out_dir)


if __name__ == "__main__":
    main()

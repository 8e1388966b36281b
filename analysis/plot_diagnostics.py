#!/usr/bin/env python3
"""Draws the per-seed diagnostics of `optionher report --plots DIR`.

It only draws: every number comes from diagnostics.csv, which the report writes (the logged values
and their trailing-window means, and the file each row's figure goes to). For each (task,
algorithm, options) it writes

  DIR/<figure>, e.g. DIR/diagnostics_Push_MOC-2HER_2.png

one panel per diagnostic group (the reported metric with success_unmoved, the object interaction,
the hindsight filter and rewards, the normaliser's goal slots, the importance and PPO log-ratios,
the largest value loss and gradient norm, the policy entropy, the largest log-std per option,
option usage), one colour per seed,
one line style per quantity of a panel (its legend). Extremes (max_*) and row counts are drawn as
logged, everything else window-smoothed. A diverged seed ends in a cross where it stopped (its
first quantity dashed). A group no run logs is left
out. Each PNG is written to a temporary name and renamed.

usage: plot_diagnostics.py DIAGNOSTICS_CSV OUT_DIR --metric NAME --window N
"""
import argparse
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

AXES = "xyz"


def groups(metric):
    """(title, [(series name pattern, label)], log scale) per panel, in reading order."""
    return [
        (f"{metric} / success if the object never moved",
         [(metric, metric), ("success_unmoved", "unmoved")], False),
        ("object: hit rate, gripper-object distance (m), displacement (m)",
         [("object_hit_rate", "hit rate"), ("gripper_object_distance", "distance"),
          ("object_displacement", "displacement")], False),
        ("hindsight: filter pass rate, share of relabelled rows with reward 0",
         [("filter_pass_rate", "filter pass"), ("her_reward_zero", "r = 0"),
          ("her_goal_reward_zero", "goal part 0"), ("her_object_reward_zero", "object part 0")], False),
        ("relabelled rows", [("her_rows", "rows")], False),
        ("normaliser sigma, desired (solid) / achieved (dotted) goal",
         [(r"norm_desired_std\[\d\]", "desired"), (r"norm_achieved_std\[\d\]", "achieved")], False),
        ("normaliser mu, desired (solid) / achieved (dotted) goal",
         [(r"norm_desired_mean\[\d\]", "desired"), (r"norm_achieved_mean\[\d\]", "achieved")], False),
        ("largest log-ratio: importance (solid), PPO (dotted)",
         [("max_log_ratio", "importance"), ("max_ppo_log_ratio", "PPO")], False),
        ("largest value loss (solid), gradient norm (dotted)",
         [("max_loss_value", "value loss"), ("max_grad_norm", "grad norm")], True),
        ("policy entropy", [("policy_entropy", "entropy")], False),
        ("largest intra-option log-std, per option", [(r"log_std_max\[\d+\]", "log-std")], False),
        ("option usage (share of steps)", [(r"option_usage\[\d+\]", "usage")], False),
    ]


STYLES = ["-", ":", "--", "-."]


def read(path):
    """{(task, algorithm, options): {seed: {"diverged": bool, "series": {name: (it, value, smoothed)}}}}
    and {(task, algorithm, options): the figure's file name} (given on a run's first line)"""
    runs, figures = {}, {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["task"], row["algorithm"], row["options"])
            if row["figure"]:
                figures[key] = row["figure"]
            cell = runs.setdefault(key, {})
            run = cell.setdefault(int(row["seed"]), {"diverged": row["diverged"] == "1", "series": {}})
            s = run["series"].setdefault(row["metric"], ([], [], []))
            s[0].append(int(row["iteration"]))
            s[1].append(float(row["value"]))
            s[2].append(float(row["smoothed"]))
    return runs, figures


def plot_cell(key, figure, seeds, metric, window, out_dir):
    task, algorithm, options = key
    panels = []
    for title, members, log in groups(metric):
        found = []
        for style, (pattern, label) in enumerate(members):
            names = sorted({n for run in seeds.values() for n in run["series"] if re.fullmatch(pattern, n)})
            if names:
                found.append((STYLES[style % len(STYLES)], label, names))
        if found:
            panels.append((title, found, log))
    if not panels:
        return
    columns = 3
    rows = (len(panels) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(5.2 * columns, 3.0 * rows + 0.8), squeeze=False, sharex=True)
    palette = plt.get_cmap("tab10")
    seed_list = sorted(seeds)
    colour = {s: palette(i % 10) for i, s in enumerate(seed_list)}
    for ax, (title, found, log) in zip(axes.flat, panels):
        for style, label, names in found:
            for name in names:
                per_axis = re.search(r"\[(\d)\]$", name)
                for seed in seed_list:
                    run = seeds[seed]
                    if name not in run["series"]:
                        continue
                    it, raw, smoothed = (np.array(v) for v in run["series"][name])
                    # Extremes are drawn as logged: a window mean would flatten the spike that matters.
                    y = raw if name.startswith("max_") or name == "her_rows" else smoothed
                    line_style = "--" if run["diverged"] and style == "-" else style
                    ax.plot(it, y, color=colour[seed], linestyle=line_style, linewidth=1.1)
                    if run["diverged"]:
                        ax.plot(it[-1:], y[-1:], marker="x", color=colour[seed], markersize=8, mew=2)
                if per_axis and "norm_" in name and len(names) <= 3:
                    last = max((seeds[s]["series"][name] for s in seed_list if name in seeds[s]["series"]),
                               key=lambda v: v[0][-1])
                    ax.annotate(AXES[int(per_axis.group(1))], (last[0][-1], last[2][-1]), fontsize=8,
                                xytext=(2, 0), textcoords="offset points")
        if len(found) > 1:
            ax.legend([plt.Line2D([], [], color="black", linestyle=style, linewidth=1.1) for style, _, _ in found],
                      [label for _, label, _ in found], fontsize=7, loc="best", frameon=False)
        ax.set_title(title, fontsize=9)
        if log:
            ax.set_yscale("log")
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_axis_off()
    for ax in axes[-1]:
        ax.set_xlabel("iteration")
    handles = [plt.Line2D([], [], color=colour[s], linestyle="--" if seeds[s]["diverged"] else "-",
                          marker="x" if seeds[s]["diverged"] else None) for s in seed_list]
    labels = [f"seed {s}" + (" (diverged)" if seeds[s]["diverged"] else "") for s in seed_list]
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 10), frameon=False)
    title = f"{task}, {algorithm}" + (f", {options} options" if options else "")
    fig.suptitle(f"{title}: diagnostics per seed (window {window})")
    height = 3.0 * rows + 0.8
    fig.tight_layout(rect=(0, 0.45 / height, 1, 1 - 0.35 / height))
    path = os.path.join(out_dir, figure)
    tmp = f"{path}.tmp.{os.getpid()}.png"
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("diagnostics", help="diagnostics.csv written by `optionher report --plots`")
    parser.add_argument("out_dir")
    parser.add_argument("--metric", required=True)
    parser.add_argument("--window", type=int, required=True)
    args = parser.parse_args()
    runs, figures = read(args.diagnostics)
    if not runs:
        sys.exit(f"{args.diagnostics} holds no runs")
    for key, seeds in runs.items():
        plot_cell(key, figures[key], seeds, args.metric, args.window, args.out_dir)


if __name__ == "__main__":
    main()

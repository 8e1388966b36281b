#!/usr/bin/env python3
"""Draw a recorded Fetch episode (`optionher rollout ... --out DIR`) as a PNG: a top view (x-y)
and a side view (x-z) of the table, the grip-site path, the object path and the goal.

usage: analysis/plot_rollout.py DIR/trajectory.json [--out episode.png]
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def column(steps, key, axis):
    return [s[key][axis] for s in steps if key in s]


def draw_view(ax, trajectory, horizontal, vertical, title):
    steps = trajectory["steps"]
    names = "xyz"
    table = trajectory["table"]
    centre, half = table["centre"], table["half_extents"]
    ax.add_patch(patches.Rectangle((centre[horizontal] - half[horizontal], centre[vertical] - half[vertical]),
                                   2 * half[horizontal], 2 * half[vertical], facecolor="0.92", edgecolor="0.6",
                                   label="table"))
    gx, gv = column(steps, "gripper", horizontal), column(steps, "gripper", vertical)
    ax.plot(gx, gv, "-o", color="tab:blue", markersize=2.5, linewidth=1, label="grip site")
    ax.plot(gx[0], gv[0], "s", color="tab:blue", markersize=6)
    if trajectory["object"] != "none":
        ox, ov = column(steps, "object", horizontal), column(steps, "object", vertical)
        ax.plot(ox, ov, "-o", color="tab:orange", markersize=2.5, linewidth=1, label=trajectory["object"])
        ax.plot(ox[0], ov[0], "s", color="tab:orange", markersize=6)
    goal = steps[-1]["goal"]
    ax.plot(goal[horizontal], goal[vertical], "*", color="tab:red", markersize=14, label="goal")
    radius = trajectory["distance_threshold"]
    ax.add_patch(patches.Circle((goal[horizontal], goal[vertical]), radius, fill=False, color="tab:red",
                                linestyle="--", linewidth=0.8))
    ax.set_xlabel(f"{names[horizontal]} (m)")
    ax.set_ylabel(f"{names[vertical]} (m)")
    ax.set_title(title)
    if vertical == 2:
        # Side view: the space above the table top, not the whole table body.
        heights = column(steps, "gripper", 2) + column(steps, "object", 2) + [goal[2]]
        top = centre[2] + half[2]
        ax.set_xlim(centre[0] - half[0] - 0.05, centre[0] + half[0] + 0.05)
        ax.set_ylim(top - 0.05, max(heights) + 0.08)
        ax.set_aspect("equal", adjustable="box")
    else:
        ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, linewidth=0.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trajectory", help="trajectory.json written by `optionher rollout`")
    parser.add_argument("--out", help="PNG to write (default: next to the trajectory)")
    args = parser.parse_args()
    with open(args.trajectory) as f:
        trajectory = json.load(f)
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.trajectory)), "trajectory.png")

    fig, (top, side) = plt.subplots(1, 2, figsize=(12, 5.5))
    draw_view(top, trajectory, 0, 1, "top view")
    draw_view(side, trajectory, 0, 2, "side view")
    fingers = trajectory["steps"][-1]["fingers"]
    outcome = "success" if trajectory["success"] else "no success"
    fig.suptitle(f"{trajectory['env']}, {trajectory['policy']} policy, seed {trajectory['seed']}: final distance "
                 f"{trajectory['final_distance']:.3f} m ({outcome}); final finger opening "
                 f"{fingers[0]:.3f}/{fingers[1]:.3f} m")
    top.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Distributions of the time to a certified solution per setting, one panel per ablation: box plots of the
whole time of the solved runs (every run a dot, log scale), from the records of the ablation sweeps
(experiments/ablations/*/NAME.yaml). A panel is named after its records' folder (out/ablations/PROFILE/NAME/).
The baselines' records, where given, are drawn per planner.

Usage: fig_time_distributions.py RECORDS.jsonl [RECORDS.jsonl ...] -o STEM.pdf   (writes STEM.pdf and STEM.png)
"""
import math
import os
import sys

from ablation_common import (SETTING_ORDERS, add_provenance, box_with_points, figure_main_args, load_or_exit, log_axis, provenance,
                             pyplot, save_figure, succeeded, time_to_solution)

ORDERS = SETTING_ORDERS


def main(argv=None):
    a = figure_main_args(__doc__.split("\n")[0]).parse_args(argv)
    plt = pyplot()
    sets = [(os.path.basename(os.path.dirname(os.path.abspath(p))), p) for p in a.records]
    loaded = [(name, load_or_exit([p], "fig_time_distributions")) for name, p in sets]
    ncols = min(3, len(loaded))
    nrows = math.ceil(len(loaded) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(2.6 * ncols + 0.4, 2.4 * nrows + 0.5), squeeze=False)
    for ax, (name, records) in zip(axes.flat, loaded):
        key = (lambda r: r["run"]["planner"]) if name == "baselines" else (lambda r: r["run"]["setting"])
        order = ORDERS.get(name, ())
        labels = [l for l in order if any(key(r) == l for _, r in records)]
        labels += sorted({key(r) for _, r in records} - set(labels))
        data = [[time_to_solution(r) for _, r in records if key(r) == l and succeeded(r)] for l in labels]
        runs = [sum(1 for _, r in records if key(r) == l) for l in labels]
        box_with_points(ax, data)
        ax.set_xticks(range(1, len(labels) + 1))
        ax.set_xticklabels([f"{l} ({len(d)}/{n})" for l, d, n in zip(labels, data, runs)], rotation=30,
                           ha="right", fontsize=6)
        ax.set_xlim(0.4, len(labels) + 0.6)
        log_axis(ax)
        ax.set_title(name)
        ax.set_ylabel("time (s), solved runs")
        ax.grid(True, axis="y", color="lightgrey", linewidth=0.4)
    for ax in list(axes.flat)[len(loaded):]:
        ax.axis("off")
    fig.suptitle("Time to a certified solution per setting (in brackets: solved/runs)")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    every = [x for _, rs in loaded for x in rs]
    add_provenance(fig, provenance(every, a.records, "fig_time_distributions.py"))
    save_figure(fig, a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Curves over the clearance variable asked for (cells, 0 to 4): the share solved and certified, the
clearance achieved in cells (after relaxation; dashed: achieved = asked), the planner's own path's mean
clearance (m, before smoothing) and the time, medians with IQR error bars, from the records of
experiments/ablations/*/clearance.yaml. Thin grey lines: the median per problem group.

Usage: fig_clearance.py RECORDS.jsonl -o STEM.pdf   (writes STEM.pdf and STEM.png)
"""
import sys

from ablation_common import (mm, clearance_achieved_cells, curve_figure, figure_main_args, get, load_or_exit,
                             provenance, raw_metric, save_figure, time_to_solution)


def main(argv=None):
    a = figure_main_args(__doc__.split("\n")[0]).parse_args(argv)
    records = load_or_exit(a.records, "fig_clearance")
    panels = [("solved and certified", None, "all", False),
              ("clearance achieved (cells)", clearance_achieved_cells, "solved", False),
              ("planner mean clearance (mm)", lambda r: mm(raw_metric(r, "mean_clearance_m")), "solved", False),
              ("time (s), solved runs", time_to_solution, "solved", True)]
    x_of = lambda r: get(r, "settings.clearance_cells")  # noqa: E731
    fig = curve_figure(records, x_of, panels, "clearance asked (cells)", "The clearance variable",
                       provenance(records, a.records, "fig_clearance.py"))
    xs = sorted({x_of(r) for _, r in records if x_of(r) is not None})
    if xs:
        fig.axes[1].plot(xs, xs, linestyle="--", color="grey", linewidth=0.8, zorder=0)
    save_figure(fig, a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

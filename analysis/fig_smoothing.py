#!/usr/bin/python3
"""Distributions of path quality and time by smoothing method (none, shortcut, nlopt, ompl): box plots of the
joint-space length, smoothness, minimum clearance and smoothing time of the solved runs (every run a dot),
from the records of experiments/ablations/*/smoothing.yaml.

Usage: fig_smoothing.py RECORDS.jsonl -o STEM.pdf   (writes STEM.pdf and STEM.png)
"""
import sys

from ablation_common import SETTING_ORDERS, mm, box_figure, figure_main_args, get, load_or_exit, provenance, save_figure


def main(argv=None):
    a = figure_main_args(__doc__.split("\n")[0]).parse_args(argv)
    records = load_or_exit(a.records, "fig_smoothing")
    panels = [("length (rad)", lambda r: get(r, "metrics.length_rad"), False),
              ("smoothness", lambda r: get(r, "metrics.smoothness"), True),
              ("min clearance (mm)", lambda r: mm(get(r, "metrics.min_clearance_m")), False),
              ("smoothing time (s)", lambda r: get(r, "times_s.smoothing"), False)]
    fig = box_figure(records, lambda r: r["run"]["setting"], SETTING_ORDERS["smoothing"], panels,
                     "Smoothing: path quality and time (solved runs)",
                     provenance(records, a.records, "fig_smoothing.py"))
    save_figure(fig, a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Curves over the grouping size (joints per Cspace group: 1, 2, 3): the share solved and certified, and the
median [IQR] time, cells classified and joint-space length, from the records of
experiments/ablations/*/grouping.yaml. Thin grey lines: the median per problem group.

Usage: fig_grouping.py RECORDS.jsonl -o STEM.pdf   (writes STEM.pdf and STEM.png)
"""
import sys

from ablation_common import (curve_figure, figure_main_args, get, load_or_exit, provenance, save_figure,
                             time_to_solution)


def main(argv=None):
    a = figure_main_args(__doc__.split("\n")[0]).parse_args(argv)
    records = load_or_exit(a.records, "fig_grouping")
    panels = [("solved and certified", None, "all", False),
              ("time (s), solved runs", time_to_solution, "solved", True),
              ("cells classified, every run", lambda r: get(r, "counts.cells"), "all", False),
              ("length (rad), solved runs", lambda r: get(r, "metrics.length_rad"), "solved", False)]
    fig = curve_figure(records, lambda r: get(r, "settings.joints_per_group"), panels, "joints per group",
                       "Grouping size", provenance(records, a.records, "fig_grouping.py"), xticks=[1, 2, 3])
    save_figure(fig, a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

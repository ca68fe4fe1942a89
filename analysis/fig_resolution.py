#!/usr/bin/python3
"""Curves over the grid resolution (cells per axis): the share solved and certified, and the median [IQR]
time, cells classified and joint-space length, from the records of experiments/ablations/*/resolution.yaml.
Thin grey lines: the median per problem group.

Usage: fig_resolution.py RECORDS.jsonl -o STEM.pdf   (writes STEM.pdf and STEM.png)
"""
import sys

from ablation_common import (curve_figure, figure_main_args, get, load_or_exit, provenance, save_figure,
                             time_to_solution)


def main(argv=None):
    a = figure_main_args(__doc__.split("\n")[0]).parse_args(argv)
    records = load_or_exit(a.records, "fig_resolution")
    panels = [("solved and certified", None, "all", False),
              ("time (s), solved runs", time_to_solution, "solved", True),
              ("cells classified, every run", lambda r: get(r, "counts.cells"), "all", True),
              ("length (rad), solved runs", lambda r: get(r, "metrics.length_rad"), "solved", False)]
    fig = curve_figure(records, lambda r: get(r, "settings.resolution"), panels, "cells per axis",
                       "Grid resolution", provenance(records, a.records, "fig_resolution.py"))
    save_figure(fig, a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

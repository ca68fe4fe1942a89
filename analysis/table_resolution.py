#!/usr/bin/python3
"""The grid-resolution table: success and time against cells per axis of every group grid, from the records
of experiments/ablations/*/resolution.yaml.

Usage: table_resolution.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per setting (cells per axis): runs, solved and certified, time and time against 32 (paired by problem and
seed), length (rad), minimum clearance (mm), cells classified, collision checks, the Cspace classification time
(s). Median [interquartile range] (analysis/ablation_common.py).
"""
import sys

from ablation_common import (SETTING_ORDERS, STANDARD_HEADER, STANDARD_NOTE, Table, by_setting, count, get, standard_columns,
                             stat_cell, table_main)

BASELINE = "32"
ORDER = SETTING_ORDERS["resolution"]


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        counted = [r for r in rs if r.get("counts")]
        rows.append([label] + standard_columns(rs, records, label, BASELINE) +
                    [stat_cell([get(r, "counts.cells") for r in counted], count),
                     stat_cell([get(r, "counts.collision_checks") for r in counted], count),
                     stat_cell([get(r, "times_s.cspace") for r in counted])])
    header = ["cells per axis"] + STANDARD_HEADER + ["cells", "collision checks", "classification (s)"]
    note = (STANDARD_NOTE + " Baseline: 32 cells per axis (the default). cells, collision checks, classification "
            "time (eager, full slices): over every run. Groups of 3 joints use fewer cells per axis (4-D grids).")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_resolution.py", build,
                      "Grid resolution: cells per axis")


if __name__ == "__main__":
    sys.exit(main())

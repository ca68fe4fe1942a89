#!/usr/bin/python3
"""The grouping-size table (the headline ablation): 1, 2 or 3 joints per Cspace group, from the records of
experiments/ablations/*/grouping.yaml.

Usage: table_grouping.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per setting (joints per group), over all problems: runs, solved and certified, time (s) and time against 2
joints per group (paired by problem and seed), joint-space length (rad), minimum clearance (mm), smoothness,
Cspace cells classified, collision checks, backtracks. Median [interquartile range]
(analysis/ablation_common.py). Per problem group: table_grouping_by_problem.py.
"""
import sys

from ablation_common import (SETTING_ORDERS, STANDARD_HEADER, STANDARD_NOTE, Table, backtracks_cell, by_setting, count, get,
                             standard_columns, stat_cell, succeeded, table_main)

BASELINE = "2"
ORDER = SETTING_ORDERS["grouping"]


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        ok = [r for r in rs if succeeded(r)]
        counted = [r for r in rs if r.get("counts")]
        rows.append([label] + standard_columns(rs, records, label, BASELINE) +
                    [stat_cell([get(r, "metrics.smoothness") for r in ok]),
                     stat_cell([get(r, "counts.cells") for r in counted], count),
                     stat_cell([get(r, "counts.collision_checks") for r in counted], count),
                     backtracks_cell(counted)])
    header = ["joints per group"] + STANDARD_HEADER + ["smoothness", "cells", "collision checks", "backtracks"]
    note = (STANDARD_NOTE + " Baseline: 2 joints per group (the default). smoothness: squared second differences at "
            "uniform time. cells (classified), collision checks: over every run that reports them; backtracks: the "
            "sum over the runs (in brackets, the runs with any).")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_grouping.py", build,
                      "Grouping size: joints per Cspace group")


if __name__ == "__main__":
    sys.exit(main())

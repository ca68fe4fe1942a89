#!/usr/bin/python3
"""The parameter table: nontemporal (the default: the preceding group may back up along its path) against
temporal (the parameter never decreases), from the records of experiments/ablations/*/parameter.yaml.

Usage: table_parameter.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per setting: runs, solved and certified, time and time against nontemporal (paired by problem and seed),
length (rad), minimum clearance (mm), direction reversals of the planner's own path, backtracks, cells
classified. Median [interquartile range] (analysis/ablation_common.py).
"""
import sys

from ablation_common import (SETTING_ORDERS, STANDARD_HEADER, STANDARD_NOTE, Table, backtracks_cell, by_setting, count, get,
                             raw_metric, standard_columns, stat_cell, succeeded, table_main)

BASELINE = "nontemporal"
ORDER = SETTING_ORDERS["parameter"]


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        ok = [r for r in rs if succeeded(r)]
        counted = [r for r in rs if r.get("counts")]
        rows.append([label] + standard_columns(rs, records, label, BASELINE) +
                    [stat_cell([raw_metric(r, "reversals") for r in ok], count),
                     backtracks_cell(counted),
                     stat_cell([get(r, "counts.cells") for r in counted], count)])
    header = ["parameter"] + STANDARD_HEADER + ["planner reversals", "backtracks", "cells"]
    note = (STANDARD_NOTE + " Baseline: nontemporal (the default). planner reversals: direction reversals of the "
            "planner's own path (before smoothing); backtracks: the sum over the runs (in brackets, the runs with "
            "any); cells: classified, over every run.")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_parameter.py", build,
                      "The parameter: nontemporal against temporal")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The branch-order table: the order in which the control algorithm plans the branches after the spine
(right arm, left arm, head by default), from the records of experiments/ablations/*/branch_order.yaml.

Usage: table_branch_order.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per setting: runs, solved and certified, time and time against right-left-head (paired), length (rad),
minimum clearance (mm), backtracks, local repairs. Median [interquartile range] (analysis/ablation_common.py).
"""
import sys

from ablation_common import (SETTING_ORDERS, Cell, STANDARD_HEADER, STANDARD_NOTE, Table, backtracks_cell, by_setting, get,
                             standard_columns, succeeded, table_main)

BASELINE = "right-left-head"
ORDER = SETTING_ORDERS["branch_order"]


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        counted = [r for r in rs if r.get("counts")]
        ok = [r for r in rs if succeeded(r)]
        rows.append([label] + standard_columns(rs, records, label, BASELINE) +
                    [backtracks_cell(counted),
                     Cell(f"{sum(get(r, 'metrics.repairs', 0) for r in ok)} "
                          f"({sum(1 for r in ok if get(r, 'metrics.repairs', 0) > 0)})")])
    header = ["branch order"] + STANDARD_HEADER + ["backtracks", "repairs"]
    note = (STANDARD_NOTE + " Baseline: right-left-head (the default; the legs follow). backtracks: the sum over "
            "every run; repairs: local repairs of certificate failures, summed over the solved runs (in brackets, "
            "the runs with any).")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_branch_order.py", build,
                      "Branch order")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The evaluation and search table: region-graph A* with eager classification (the default, the paper's),
cell A* eager, and cell A* lazy (only the cells the search reaches), from the records of
experiments/ablations/*/search.yaml.

Usage: table_search.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per setting: runs, solved and certified, time and time against regions-eager (paired), length (rad), minimum
clearance (mm), cells classified, collision checks, classification and search times (s), and for lazy
evaluation the runs whose group paths equal those of eager cell search (same problem and seed): the two
should give the same path. Median [interquartile range] (analysis/ablation_common.py).
"""
import sys

from ablation_common import (SETTING_ORDERS, STANDARD_HEADER, STANDARD_NOTE, Table, by_setting, count, fraction_cell, get,
                             paired_same, standard_columns, stat_cell, table_main)

BASELINE = "regions-eager"
ORDER = SETTING_ORDERS["search"]


def group_paths(r):
    return [[tuple(round(x, 9) for x in p) for p in g.get("path") or []] for g in r.get("groups") or []]


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        counted = [r for r in rs if r.get("counts")]
        same = "-"
        if label == "cells-lazy":
            same = fraction_cell(*paired_same(records, label, "cells-eager", group_paths))
        rows.append([label] + standard_columns(rs, records, label, BASELINE) +
                    [stat_cell([get(r, "counts.cells") for r in counted], count),
                     stat_cell([get(r, "counts.collision_checks") for r in counted], count),
                     stat_cell([get(r, "times_s.cspace") for r in counted]),
                     stat_cell([get(r, "times_s.search") for r in counted]), same])
    header = ["search"] + STANDARD_HEADER + ["cells", "collision checks", "classification (s)", "search (s)",
                                             "paths as cells-eager"]
    note = (STANDARD_NOTE + " Baseline: regions-eager (the default). cells: classified; classification: eager "
            "classification time; search: the searches' time (lazy classification included); over every run. paths "
            "as cells-eager: lazy runs whose every group path equals eager cell search's, of the pairs where both "
            "solved.")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_search.py", build,
                      "Cspace evaluation and search")


if __name__ == "__main__":
    sys.exit(main())

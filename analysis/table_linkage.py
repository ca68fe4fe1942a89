#!/usr/bin/python3
"""The first-group linkage table (the paper's Figure 3): what the base group checks -- its own links (the
default), the full torso, a column of the upright torso's thickness, or of its smallest dimension -- from the
records of experiments/ablations/*/linkage.yaml.

Usage: table_linkage.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per setting: runs, solved and certified, time and time against own_links (paired), length (rad), minimum
clearance (mm), the base group's free fraction and cells classified, the length (m) of the base path in the
plane, and the runs whose base path is the same as with own_links (same problem and seed). Median
[interquartile range] (analysis/ablation_common.py).
"""
import sys

from ablation_common import (SETTING_ORDERS, STANDARD_HEADER, STANDARD_NOTE, Table, base_path_length_m, by_setting, count,
                             fraction_cell, paired_same, standard_columns, stat_cell, succeeded, table_main)

BASELINE = "own_links"
ORDER = SETTING_ORDERS["linkage"]


def base_group(r):
    groups = r.get("groups") or []
    return groups[0] if groups and groups[0].get("branch") == "base" else None


def base_path(r):
    g = base_group(r)
    return None if g is None else [tuple(round(x, 9) for x in p) for p in g.get("path") or []]


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        ok = [r for r in rs if succeeded(r)]
        bases = [base_group(r) for r in rs if base_group(r) is not None]
        same = paired_same(records, label, BASELINE, base_path)
        rows.append([label] + standard_columns(rs, records, label, BASELINE) +
                    [stat_cell([g.get("free_fraction") for g in bases]),
                     stat_cell([g.get("cells_classified") for g in bases], count),
                     stat_cell([base_path_length_m(r) for r in ok]),
                     "-" if label == BASELINE else fraction_cell(*same)])
    header = ["first-group linkage"] + STANDARD_HEADER + ["base free fraction", "base cells", "base path (m)",
                                                          "same base path"]
    note = (STANDARD_NOTE + " Baseline: own_links (the default). base free fraction, base cells: of the first "
            "group's grid (every run with a base group); base path: its length in the plane (solved runs); same "
            "base path: runs whose first group's path equals own_links' on the same problem and seed, of those "
            "where both solved.")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_linkage.py", build,
                      "The first group's linkage (the paper's Figure 3)")


if __name__ == "__main__":
    sys.exit(main())

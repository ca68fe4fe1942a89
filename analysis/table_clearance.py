#!/usr/bin/python3
"""The clearance-variable table: the clearance asked for (cells, 0 to 4) against success and the clearance
achieved, in Cspace cells and in metres, from the records of experiments/ablations/*/clearance.yaml.

Usage: table_clearance.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per setting: runs, solved and certified, time and time against 2 cells (paired), the clearance achieved in
cells (the least over the searched groups of what each group's path kept after relaxation, and the share of
those groups that kept the clearance asked for), the runs where it was relaxed below the
request, the planner's own path's minimum and mean clearance (m, before smoothing) and the returned path's
minimum clearance (mm). Median [interquartile range] (analysis/ablation_common.py).
"""
import sys

from ablation_common import (SETTING_ORDERS, mm, Cell, Table, by_setting, clearance_achieved_cells, fraction_cell, get,
                             paired_ratios, raw_metric, searched_groups, sig, stat_cell, succeeded, table_main,
                             time_to_solution)

BASELINE = "2"
ORDER = SETTING_ORDERS["clearance"]


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        ok = [r for r in rs if succeeded(r)]
        asked = get(rs[0], "settings.clearance_cells")
        achieved = [clearance_achieved_cells(r) for r in ok]
        used = [g["clearance_cells_used"] for r in ok for g in searched_groups(r)
                if isinstance(g.get("clearance_cells_used"), int) and g["clearance_cells_used"] >= 0]
        kept = sum(1 for u in used if asked is not None and u >= asked)
        known = [a for a in achieved if a is not None]
        relaxed = sum(1 for a in known if asked is not None and a < asked)
        rows.append([label, str(len(rs)), fraction_cell(len(ok), len(rs)),
                     stat_cell([time_to_solution(r) for r in ok]),
                     Cell("1 (baseline)") if label == BASELINE else stat_cell(paired_ratios(records, label, BASELINE)),
                     stat_cell(known, lambda v: sig(v, 2)), fraction_cell(kept, len(used)),
                     fraction_cell(relaxed, len(known)),
                     stat_cell([mm(raw_metric(r, "min_clearance_m")) for r in ok]),
                     stat_cell([mm(raw_metric(r, "mean_clearance_m")) for r in ok]),
                     stat_cell([mm(get(r, "metrics.min_clearance_m")) for r in ok])])
    header = ["clearance asked (cells)", "runs", "solved", "time (s)", "time / baseline", "achieved, least group",
              "groups at asked", "relaxed", "planner min clearance (mm)", "planner mean clearance (mm)", "returned min clearance (mm)"]
    note = ("Median [interquartile range] over the solved (and certified) runs. achieved, least group: the least "
            "clearance, in cells, that a group's path kept after the planner relaxed it, over the groups that searched "
            "a grid (runs where every group took its straight line have none); groups at asked: of all those groups "
            "of the solved runs, the ones whose path kept the clearance asked for; relaxed: runs whose achieved clearance is below the "
            "request, of the runs with one. planner min/mean clearance: the planner's own path before smoothing; "
            "returned: after smoothing. time / baseline: per problem and seed against 2 cells (the default).")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_clearance.py", build,
                      "The clearance variable: asked against achieved")


if __name__ == "__main__":
    sys.exit(main())

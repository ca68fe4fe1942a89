#!/usr/bin/python3
"""The baselines table: anthroplan (the Cspace-group planner, defaults) against OMPL's planners on the same
figure, collision checker, certificate and smoothing, from the records of experiments/ablations/*/baselines.yaml.

Usage: table_baselines.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per planner, over all problems: runs, solved and certified, time (s), time against anthroplan (paired by
problem and seed, both solved), length (rad), minimum clearance (mm), smoothness. Median [interquartile range]
(analysis/ablation_common.py). Per problem: table_baselines_by_problem.py.
"""
import sys

from ablation_common import (mm, Cell, Table, by_key, fraction_cell, get, paired_ratios, stat_cell, succeeded,
                             table_main, time_to_solution)

OURS = "cgroups"


def as_setting(records):
    """The records with the planner as the setting label (a baseline sweep has one setting)."""
    return [(w, dict(r, run=dict(r["run"], setting=r["run"]["planner"], planner="any"))) for w, r in records]


def build(records):
    rows = []
    planners = by_key(records, lambda r: r["run"]["planner"])
    labels = ([OURS] if OURS in planners else []) + [p for p in planners if p != OURS]
    relabelled = as_setting(records)
    for planner in labels:
        rs = planners[planner]
        ok = [r for r in rs if succeeded(r)]
        ratio = Cell("1 (baseline)") if planner == OURS else stat_cell(paired_ratios(relabelled, planner, OURS))
        rows.append([planner, str(len(rs)), fraction_cell(len(ok), len(rs)),
                     stat_cell([time_to_solution(r) for r in ok]), ratio,
                     stat_cell([get(r, "metrics.length_rad") for r in ok]),
                     stat_cell([mm(get(r, "metrics.min_clearance_m")) for r in ok]),
                     stat_cell([get(r, "metrics.smoothness") for r in ok])])
    header = ["planner", "runs", "solved", "time (s)", "time / anthroplan", "length (rad)", "min clearance (mm)",
              "smoothness"]
    note = ("Median [interquartile range] over the solved (and certified) runs; every planner's path smoothed and "
            "certified alike. time: the whole time (planning, smoothing, certifying). time / anthroplan: per problem "
            "and seed, against cgroups (anthroplan), where both solved: above 1, the OMPL planner was slower. A run "
            "not solved within the time limit counts only in solved.")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_baselines.py", build,
                      "anthroplan against OMPL's planners")


if __name__ == "__main__":
    sys.exit(main())

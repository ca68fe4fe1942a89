#!/usr/bin/python3
"""The smoothing table: none, shortcuts, shortcuts + NLopt (the default) and OMPL's PathSimplifier, plain and
keeping each link as far as NLopt keeps it at the least (ompl-safety), on the planner's output, from the records
of experiments/ablations/*/smoothing.yaml.

Usage: table_smoothing.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per method: runs, solved and certified, smoothed outputs rejected by the certificate, joint-space length
(rad) and its change against the planner's own path (the same run), smoothness and its change, jerk, minimum
clearance (mm), the smoothing time (s) and the whole time. Median [interquartile range].
"""
import sys

from ablation_common import (SETTING_ORDERS, mm, Table, by_setting, fraction_cell, get, sig, stat_cell, succeeded,
                             table_main, time_to_solution)

ORDER = SETTING_ORDERS["smoothing"]


def change(r, name):
    """metric after smoothing / before, minus 1 (the same run); None without both."""
    after, before = get(r, "metrics." + name), get(r, "smoothing.raw_metrics." + name)
    if after is None or before is None or before <= 0:
        return None
    return after / before - 1.0


def pct(v):
    return sig(100 * v, 2) + "%"


def build(records):
    rows = []
    for label, rs in by_setting(records, ORDER).items():
        ok = [r for r in rs if succeeded(r)]
        rejected = sum(1 for r in ok if "rejected" in (get(r, "smoothing.method") or ""))
        rows.append([label, str(len(rs)), fraction_cell(len(ok), len(rs)), fraction_cell(rejected, len(ok)),
                     stat_cell([get(r, "metrics.length_rad") for r in ok]),
                     stat_cell([change(r, "length_rad") for r in ok], pct),
                     stat_cell([get(r, "metrics.smoothness") for r in ok]),
                     stat_cell([change(r, "smoothness") for r in ok], pct),
                     stat_cell([get(r, "metrics.jerk") for r in ok]),
                     stat_cell([mm(get(r, "metrics.min_clearance_m")) for r in ok]),
                     stat_cell([get(r, "times_s.smoothing") for r in ok]),
                     stat_cell([time_to_solution(r) for r in ok])])
    header = ["smoothing", "runs", "solved", "rejected", "length (rad)", "length change", "smoothness",
              "smoothness change", "jerk", "min clearance (mm)", "smoothing time (s)", "time (s)"]
    note = ("Median [interquartile range] over the solved (and certified) runs. rejected: smoothed outputs that "
            "failed the certificate (the planner's path is returned instead). change: the returned path's value "
            "against the planner's own path in the same run (none: no smoothing, no change reported). smoothness, "
            "jerk: squared second and third differences at uniform time.")
    return Table(header, rows, note)


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_smoothing.py", build,
                      "Smoothing: none, shortcuts, NLopt, OMPL's PathSimplifier (plain and at NLopt's clearance)")


if __name__ == "__main__":
    sys.exit(main())

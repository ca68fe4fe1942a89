#!/usr/bin/python3
"""The grouping-size ablation per problem group: for each problem group (a generated family, a
MotionBenchMaker set, or a shipped problem) and each setting (joints per group), solved/runs and the median
[IQR] time (s) of the solved runs, from the records of experiments/ablations/*/grouping.yaml.

Usage: table_grouping_by_problem.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]
"""
import sys

from ablation_common import SETTING_ORDERS, by_problem_table, table_main

ORDER = SETTING_ORDERS["grouping"]


def build(records):
    return by_problem_table(records, ORDER, "joints per group")


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_grouping_by_problem.py", build,
                      "Grouping size per problem group: solved, time (s)")


if __name__ == "__main__":
    sys.exit(main())

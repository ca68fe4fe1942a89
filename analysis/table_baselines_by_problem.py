#!/usr/bin/python3
"""Per problem: anthroplan's median time against the best OMPL planner's, from the records of
experiments/ablations/*/baselines.yaml -- where the method wins and where it loses.

Usage: table_baselines_by_problem.py RECORDS.jsonl [--md OUT.md] [--tex OUT.tex] [--check]

Per problem (each MotionBenchMaker or generated problem on its own): anthroplan's solved/runs and median time
(s) of the solved runs, each OMPL planner's, the best OMPL planner (the least median time among those that
solved any run) and the ratio of anthroplan's median time to it (below 1: anthroplan faster), and the verdict:
"faster", "slower", "only anthroplan solved", "only OMPL solved" or "none solved".
"""
import sys

from ablation_common import (Table, by_key, median, sig, succeeded, table_main,
                             time_to_solution)

OURS = "cgroups"


def compare(records):
    """[(problem, {planner: (solved, runs, [times])}, ours median, (best median, planner) or None, ratio, verdict)]."""
    out = []
    for problem, rs in by_key(records, lambda r: r["run"]["problem"]).items():
        per = {}
        for r in rs:
            s = per.setdefault(r["run"]["planner"], [0, 0, []])
            s[1] += 1
            if succeeded(r):
                s[0] += 1
                s[2].append(time_to_solution(r))
        ours = median(per[OURS][2]) if OURS in per else None
        ompl = sorted((median(v[2]), p) for p, v in per.items() if p != OURS and v[2])
        best = ompl[0] if ompl else None
        if ours is not None and best is not None:
            ratio = ours / best[0] if best[0] > 0 else None
            verdict = "faster" if ratio is not None and ratio < 1 else "slower"
        else:
            ratio = None
            verdict = ("only anthroplan solved" if ours is not None else
                       "only OMPL solved" if best is not None else "none solved")
        out.append((problem, per, ours, best, ratio, verdict))
    return out


def build(records):
    planners = sorted({r["run"]["planner"] for _, r in records} - {OURS})
    rows = []
    for problem, per, ours, best, ratio, verdict in compare(records):
        row = [problem]
        for p in [OURS] + planners:
            if p in per:
                row.append(f"{per[p][0]}/{per[p][1]}, " + (sig(median(per[p][2])) if per[p][2] else "-"))
            else:
                row.append("-")
        row += [f"{sig(best[0])} ({best[1]})" if best else "-", sig(ratio) if ratio is not None else "-", verdict]
        rows.append(row)
    header = ["problem", "anthroplan"] + planners + ["best OMPL (s)", "ratio", "anthroplan is"]
    note = ("Each planner: solved and certified runs of all runs, median time (s) of the solved runs. ratio: "
            "anthroplan's median time over the best OMPL planner's (below 1: anthroplan faster).")
    return Table(header, rows, note, align="l" + "r" * (len(header) - 2) + "l")


def main(argv=None):
    return table_main(argv, __doc__.split("\n")[0], "table_baselines_by_problem.py", build,
                      "Per problem: anthroplan against the best OMPL planner")


if __name__ == "__main__":
    sys.exit(main())

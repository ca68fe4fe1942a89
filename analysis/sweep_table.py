#!/usr/bin/python3
"""Turns a sweep's records (experiments/run_sweep.py: records.jsonl) into a table, Markdown or LaTeX.

Usage: sweep_table.py RECORDS.jsonl[.gz] [--latex] [--budgets 1,5,10] [--by-set] [-o FILE]

Per problem and planner (and setting, when there are several): runs, the share solved with a certified
trajectory within each time budget (s, whole planning time), the median time of the solved runs, and the
medians of their path length (rad), minimum clearance (m) and smoothness. Then, per problem, the ratio of
anthroplan's median time to the best OMPL planner's. Medians, because the machine is shared and noisy.
With --by-set, the problems of a set (MotionBenchMaker or generated: named SET/NNNN) make one row per planner.
"""
import argparse
import collections
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import records as records_module  # noqa: E402  (analysis/records.py: the one reader of records)


def load(path):
    """The records of a sweep's JSONL file (gzip when it ends in .gz), strictly (analysis/records.py)."""
    return [r for _, r in records_module.load_records([path])]


def solved(r):
    return r.get("status") == "solved" and r.get("metrics", {}).get("certified") is True


def measured(records, key):
    """The records' metrics[key] where measured (slim archives may drop some)."""
    return [r["metrics"][key] for r in records if records_module.is_number(r["metrics"].get(key))]


def median(values):
    return statistics.median(values) if values else None


def fmt(v, f):
    return "-" if v is None else format(v, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("records")
    ap.add_argument("--latex", action="store_true")
    ap.add_argument("--budgets", default="1,5,10")
    ap.add_argument("--by-set", action="store_true", help="one row per problem set (SET/NNNN) and planner")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    budgets = [float(b) for b in a.budgets.split(",")]
    try:
        records = load(a.records)
    except records_module.RecordError as e:
        print(f"sweep_table.py: {e}", file=sys.stderr)
        return 2
    groups = collections.OrderedDict()
    settings = {r["run"]["setting"] for r in records}
    for r in sorted(records, key=lambda r: (r["run"]["problem"], r["run"]["planner"], r["run"]["setting"])):
        problem = r["run"]["problem"].split("/")[0] if a.by_set else r["run"]["problem"]
        key = (problem, r["run"]["planner"] + ("" if len(settings) == 1 else " [" + r["run"]["setting"] + "]"))
        groups.setdefault(key, []).append(r)
    header = ["problem", "planner", "runs"] + [f"solved <= {b:g} s" for b in budgets] + \
             ["median time (s)", "median length (rad)", "median min clearance (m)", "median smoothness"]
    rows, best = [], collections.defaultdict(dict)
    for (problem, planner), rs in groups.items():
        ok = [r for r in rs if solved(r)]
        times = [r["times_s"]["total"] for r in ok]
        t = median(times)
        best[problem][planner] = t
        rows.append([problem, planner, str(len(rs))] +
                    [f"{sum(1 for x in times if x <= b)}/{len(rs)}" for b in budgets] +
                    [fmt(t, ".3f"), fmt(median(measured(ok, "length_rad")), ".2f"),
                     fmt(median(measured(ok, "min_clearance_m")), ".4f"),
                     fmt(median(measured(ok, "smoothness")), ".4f")])
    ratio_rows = []
    for problem, by_planner in best.items():
        ours = [t for p, t in by_planner.items() if p.startswith("cgroups") and t is not None]
        ompl = [(t, p) for p, t in by_planner.items() if p.startswith("ompl:") and t is not None]
        if ours and ompl:
            t_best, p_best = min(ompl)
            ratio_rows.append([problem, fmt(min(ours), ".3f"), f"{fmt(t_best, '.3f')} ({p_best})", fmt(min(ours) / t_best, ".2f")])
        elif ours and any(p.startswith("ompl:") for p in by_planner):
            ratio_rows.append([problem, fmt(min(ours), ".3f"), "none solved", "-"])
        elif any(t is not None for p, t in by_planner.items() if p.startswith("ompl:")):
            t_best, p_best = min((t, p) for p, t in by_planner.items() if p.startswith("ompl:") and t is not None)
            ratio_rows.append([problem, "none solved", f"{fmt(t_best, '.3f')} ({p_best})", "-"])
    out = []
    if a.latex:
        out.append("\\begin{tabular}{" + "l" * 2 + "r" * (len(header) - 2) + "}")
        out.append(" & ".join(h.replace("<=", "$\\le$") for h in header) + " \\\\ \\hline")
        for row in rows:
            out.append(" & ".join(c.replace("_", "\\_") for c in row) + " \\\\")
        out.append("\\end{tabular}")
    else:
        out.append("| " + " | ".join(header) + " |")
        out.append("|" + "---|" * len(header))
        out.extend("| " + " | ".join(row) + " |" for row in rows)
        if ratio_rows:
            out.append("")
            out.append("| problem | anthroplan median (s) | best OMPL median (s) | ratio |")
            out.append("|---|---|---|---|")
            out.extend("| " + " | ".join(row) + " |" for row in ratio_rows)
    text = "\n".join(out) + "\n"
    if a.output:
        with open(a.output, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

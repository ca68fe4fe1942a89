#!/usr/bin/python3
"""analysis/success_plot.py: the share solved and certified within each budget, per planner and per problem
group; PNG and PDF written; bad input exits 2 naming file and line, leaving earlier plots as they were.

Usage: test_success_plot.py
"""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "analysis", "success_plot.py")
sys.path.insert(0, os.path.join(ROOT, "analysis"))
import success_plot  # noqa: E402
from records import load_records  # noqa: E402


def record(problem, planner, seed, status, total=None, certified=True, setting="default"):
    r = {"format": "anthroplan-result/1", "planner": planner, "status": status,
         "run": {"problem": problem, "planner": planner, "setting": setting, "seed": seed, "wall_s": 1.0}}
    if status != "crashed":
        r["settings"] = {"time_limit_s": 10}
        r["times_s"] = {"total": total}
        r["metrics"] = {"certified": certified}
    return r


RECORDS = [
    record("p1", "cgroups", 1, "solved", 0.5),
    record("p1", "cgroups", 2, "solved", 2.0),
    record("p1", "cgroups", 3, "solved", 0.1, certified=False),  # not certified: a failure at every budget
    record("p1", "cgroups", 4, "crashed"),
    record("p1", "ompl:RRTConnect", 1, "timeout", 10.0, certified=False),
    record("mbm_set/0001", "ompl:RRTConnect", 1, "solved", 1.0),
    record("mbm_set/0002", "ompl:RRTConnect", 1, "solved", 12.0),  # smoothing may end after the limit
]


def main():
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        records = os.path.join(tmp, "records.jsonl")
        with open(records, "w") as f:
            f.write("".join(json.dumps(r) + "\n" for r in RECORDS))
        loaded = load_records([records])
        curves = success_plot.success_curves(loaded)
        check(curves == {"all problems": {"cgroups": (4, [0.5, 2.0]), "ompl:RRTConnect": (3, [1.0, 12.0])}},
              f"curves over all problems: {curves}")
        budgets = [0.1, 0.5, 1.0, 1.99, 2.0, 10.0, 100.0]
        got = success_plot.fractions(*curves["all problems"]["cgroups"], budgets)
        check(got == [0, 0.25, 0.25, 0.25, 0.5, 0.5, 0.5], f"cgroups within {budgets}: {got}")
        by = success_plot.success_curves(loaded, by_problem=True)
        check(by == {"mbm_set": {"ompl:RRTConnect": (2, [1.0, 12.0])},
                     "p1": {"cgroups": (4, [0.5, 2.0]), "ompl:RRTConnect": (1, [])}},
              f"curves per problem group: {by}")
        grid = success_plot.default_budgets(curves, 10.0)
        check(grid[0] < 0.5 and grid[-1] == 12.0 and {0.5, 1.0, 2.0, 12.0} <= set(grid) and grid == sorted(grid),
              f"default budgets: below the fastest success up to the limit or the slowest success: {grid[:3]}...")
        mixed = load_records([records]) + [("x:1", record("p1", "cgroups", 1, "solved", 0.2, setting="ablation"))]
        labels = set(success_plot.success_curves(mixed)["all problems"])
        check(labels == {"cgroups [default]", "cgroups [ablation]", "ompl:RRTConnect [default]"},
              f"several settings: one curve per planner and setting: {labels}")

        def run(*args):
            return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True)

        out = os.path.join(tmp, "plots")
        os.makedirs(out)
        for args, stem in (([], "all"), (["--by-problem"], "by"), (["--budgets", "0.5,1,5,10"], "budgets")):
            p = run(records, "-o", os.path.join(out, stem + ".png"), *args)
            check(p.returncode == 0, f"{args}: exit {p.returncode}: {p.stderr}")
        for stem in ("all", "by", "budgets"):
            with open(os.path.join(out, stem + ".png"), "rb") as f:
                check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{stem}.png: a PNG expected")
            with open(os.path.join(out, stem + ".pdf"), "rb") as f:
                check(f.read(5) == b"%PDF-", f"{stem}.pdf: a PDF expected")
        check(sorted(os.listdir(out)) == sorted(f"{s}.{e}" for s in ("all", "by", "budgets") for e in ("png", "pdf")),
              f"only the plots expected in the folder: {os.listdir(out)}")

        before = open(os.path.join(out, "all.png"), "rb").read()
        bad = os.path.join(tmp, "bad.jsonl")
        with open(bad, "w") as f:
            f.write(json.dumps(RECORDS[0]) + "\n\n" + json.dumps({"status": "solved", "planner": "x"}) + "\n")
        p = run(bad, "-o", os.path.join(out, "all.png"))
        check(p.returncode == 2 and f"{bad}:3:" in p.stderr and "'run'" in p.stderr,
              f"a record without its identity: exit 2 naming file:line expected, got {p.returncode}: {p.stderr}")
        with open(bad, "w") as f:
            f.write('{"status": "solved", "run": {"problem"\n')
        p = run(bad, "-o", os.path.join(out, "all.png"))
        check(p.returncode == 2 and f"{bad}:1: not JSON" in p.stderr, f"a cut line: {p.stderr}")
        with open(bad, "w") as f:
            f.write(json.dumps(dict(RECORDS[0], status="sloved")) + "\n")
        p = run(bad, "-o", os.path.join(out, "all.png"))
        check(p.returncode == 2 and "sloved" in p.stderr, f"an unknown status: {p.stderr}")
        p = run(records, "--budgets", "1,x", "-o", os.path.join(out, "all.png"))
        check(p.returncode == 2 and "--budgets" in p.stderr, f"bad budgets: {p.stderr}")
        p = run(os.path.join(tmp, "missing.jsonl"), "-o", os.path.join(out, "all.png"))
        check(p.returncode == 2 and "missing.jsonl" in p.stderr, f"a missing file: {p.stderr}")
        check(open(os.path.join(out, "all.png"), "rb").read() == before, "a failed run must leave the plot as it was")
        check(len(os.listdir(out)) == 6, f"nothing left behind: {os.listdir(out)}")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

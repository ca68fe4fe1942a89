#!/usr/bin/python3
"""The sweeps shipped in experiments/*.yaml: each loads (experiments/run_sweep.py), names problems that exist,
and expands to problems x planners x settings x seeds runs, each run once. The comparison sweeps (full,
scenes and mbm) run anthroplan against every OMPL planner of lib/baselines with at least ten seeds, as the comparison
experiment asks.

Usage: test_sweep_files.py BUILD_DIR ANTHROPLAN_BINARY
"""
import glob
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "experiments"))
import run_sweep  # noqa: E402

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def ompl_planners(binary):
    """The OMPL planners `anthroplan plan --help` lists (ompl:NAME, NAME one of ...)."""
    text = subprocess.run([binary, "plan", "--help"], capture_output=True, text=True).stdout
    start = text.index("NAME one of") + len("NAME one of")
    names = text[start:text.index("(", start)].replace("\n", " ")
    return {"ompl:" + n.strip() for n in names.replace(" and ", ",").split(",") if n.strip()}


def main():
    build_dir, binary = sys.argv[1], sys.argv[2]
    known = ompl_planners(binary)
    check(len(known) == 7, f"expected the seven OMPL planners in plan --help, got {sorted(known)}")
    sweeps = sorted(glob.glob(os.path.join(ROOT, "experiments", "*.yaml")))
    check(len(sweeps) >= 4, f"expected the quick, full, generated and scenes sweeps, got {sweeps}")
    for path in sweeps:
        name = os.path.basename(path)
        try:
            sweep = run_sweep.load_sweep(path)
            problems = run_sweep.expand_problems(sweep, build_dir)
            runs = run_sweep.expand_runs(sweep, build_dir)
        except run_sweep.SweepError as e:
            check(False, f"{name}: {e}")
            continue
        expected = len(problems) * len(sweep["planners"]) * len(sweep["settings"]) * len(sweep["seeds"])
        check(len(runs) == expected, f"{name}: {len(runs)} runs, expected {expected}")
        check(len({r["id"] for r in runs}) == len(runs), f"{name}: run identities repeat")
        for label, args in problems:
            files = [a for a in args if a.endswith(".yaml")]
            check(files and all(os.path.isfile(os.path.join(ROOT, f)) for f in files), f"{name}: {label}: missing {files}")
        if sweep["name"] in ("full", "scenes", "mbm"):
            planners = {p if isinstance(p, str) else p["planner"] for p in sweep["planners"]}
            check(known <= planners, f"{name}: lacks {sorted(known - planners)}")
            check("cgroups" in planners, f"{name}: lacks anthroplan")
            # Both of anthroplan's searches: the default (regions) and the lazy cell search.
            lazy = [p for p in sweep["planners"] if isinstance(p, dict) and p["planner"] == "cgroups"
                    and "lazy" in p.get("args", []) and "cells" in p.get("args", [])]
            check(bool(lazy), f"{name}: lacks anthroplan's lazy cell search")
            check(len(set(sweep["seeds"])) >= 10, f"{name}: {len(set(sweep['seeds']))} seeds, expected at least 10")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(sweeps)} sweeps checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

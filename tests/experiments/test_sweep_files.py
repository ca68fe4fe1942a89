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
    # The runner's own list of OMPL planners is the binary's.
    check(set("ompl:" + n for n in run_sweep.OMPL_PLANNERS) == known, f"run_sweep.OMPL_PLANNERS: {run_sweep.OMPL_PLANNERS}")
    # Broken sweep files (found by fuzzing): a SweepError naming the key, never a traceback or a silent default.
    import tempfile
    good = ("format: anthroplan-sweep/1\nname: t\ntime_limit_s: 2\nproblems: [data/problems/human_simple.yaml]\n"
            "planners: [cgroups]\nseeds: [1]\n")
    broken = {
        "duplicate key": good + "seeds: [2]\n",
        "time limit 0": good.replace("time_limit_s: 2", "time_limit_s: 0"),
        "time limit a string": good.replace("time_limit_s: 2", "time_limit_s: '2'"),
        "time limit NaN": good.replace("time_limit_s: 2", "time_limit_s: .nan"),
        "memory limit 1 MB": good + "memory_limit_mb: 1\n",
        "memory limit null": good + "memory_limit_mb: null\n",
        "a bool seed": good.replace("seeds: [1]", "seeds: [true]"),
        "a seed twice": good.replace("seeds: [1]", "seeds: [1, 1]"),
        "no seeds": good.replace("seeds: [1]", "seeds: []"),
        "planners a string": good.replace("planners: [cgroups]", "planners: cgroups"),
        "planners null": good.replace("planners: [cgroups]", "planners: null"),
        "an unknown planner": good.replace("planners: [cgroups]", "planners: [ompl:Nope]"),
        "a planner twice": good.replace("planners: [cgroups]", "planners: [cgroups, cgroups]"),
        "problems null": good.replace("problems: [data/problems/human_simple.yaml]", "problems: null"),
        "a problem twice": good.replace("[data/problems/human_simple.yaml]",
                                        "[data/problems/human_simple.yaml, data/problems/human_simple.yaml]"),
        "settings args null": good + "settings: [{label: a, args: null}]\n",
        "settings null": good + "settings: null\n",
        "mbm first 0": good.replace("[data/problems/human_simple.yaml]", "[{mbm: bookshelf_tall_both_arms_easy_baxter, first: 0}]"),
        "mbm first a string": good.replace("[data/problems/human_simple.yaml]", "[{mbm: x, first: abc}]"),
        "mbm a list": good.replace("[data/problems/human_simple.yaml]", "[{mbm: [a]}]"),
    }
    with tempfile.TemporaryDirectory() as tmp:
        for what, text in broken.items():
            path = os.path.join(tmp, "s.yaml")
            with open(path, "w") as f:
                f.write(text)
            try:
                run_sweep.expand_runs(run_sweep.load_sweep(path), build_dir)
                check(False, f"broken sweep ({what}): accepted")
            except run_sweep.SweepError:
                pass
            except Exception as e:  # noqa: BLE001 (a traceback is the failure being tested for)
                check(False, f"broken sweep ({what}): {type(e).__name__}: {e}")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(sweeps)} sweeps checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

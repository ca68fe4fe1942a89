#!/usr/bin/python3
"""A filmstrip of one recorded run: finds the run (problem, planner, setting, seed) in a sweep's records,
solved and certified, and ray-traces its trajectory with `anthroplan render` from the run's own result
record (DIR/runs/ID.json beside DIR/records.jsonl, which run_sweep.py writes).

Usage: fig_filmstrip.py RECORDS.jsonl --problem P [--planner cgroups] [--setting S] [--seed N]
                        [--frames 6] [--size 320x320] [--anthroplan BIN] -o FILM.png

The first matching run (lowest seed) is drawn; FILM.provenance.tex (beside FILM.png) names the run and its
records, for a caption. Exit 0 written, 1 no such solved run, 2 bad input.
"""
import argparse
import os
import subprocess
import sys

from ablation_common import ROOT, RecordError, latex_escape, load_records, provenance, succeeded
from records import local_problem


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("records")
    ap.add_argument("--problem", required=True)
    ap.add_argument("--planner", default="cgroups")
    ap.add_argument("--setting")
    ap.add_argument("--seed", type=int)
    ap.add_argument("--frames", type=int, default=6)
    ap.add_argument("--size", default="320x320")
    ap.add_argument("--anthroplan", default=os.path.join(ROOT, "build", "anthroplan"))
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args(argv)
    try:
        records = load_records([a.records])
    except RecordError as e:
        print(f"fig_filmstrip: {e}", file=sys.stderr)
        return 2
    match = sorted((r for _, r in records if r["run"]["problem"] == a.problem and r["run"]["planner"] == a.planner
                    and (a.setting is None or r["run"]["setting"] == a.setting)
                    and (a.seed is None or r["run"]["seed"] == a.seed) and succeeded(r)),
                   key=lambda r: (r["run"]["seed"], r["run"]["setting"]))
    if not match:
        print(f"fig_filmstrip: no solved, certified run of {a.problem} by {a.planner} in {a.records}", file=sys.stderr)
        return 1
    run = match[0]["run"]
    record = os.path.join(os.path.dirname(os.path.abspath(a.records)), "runs", run["id"] + ".json")
    if not os.path.exists(record):
        print(f"fig_filmstrip: {record}: the run's result record is missing", file=sys.stderr)
        return 2
    os.makedirs(os.path.dirname(os.path.abspath(a.output)), exist_ok=True)
    # The problem as this checkout has it (the record may name another checkout's copy).
    problem = local_problem(match[0]["problem"])
    if problem is None:
        print(f"fig_filmstrip: {match[0]['problem']}: the run's problem is not to be found here", file=sys.stderr)
        return 2
    cmd = [a.anthroplan, "render", record, problem, "-o", a.output, "--frames", str(a.frames), "--size", a.size]
    code = subprocess.run(cmd, cwd=ROOT).returncode
    if code == 0:  # the picture's provenance, for a caption: STEM.provenance.tex
        text = (f"run {run['id']} ({run['problem']}, {run['planner']}, setting {run['setting']}, seed {run['seed']}); "
                + provenance([(None, match[0])], [a.records], "fig_filmstrip.py"))
        with open(os.path.splitext(a.output)[0] + ".provenance.tex", "w") as f:
            f.write(latex_escape(text, breaks=True) + "\n")
    return code


if __name__ == "__main__":
    sys.exit(main())

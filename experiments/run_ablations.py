#!/usr/bin/python3
"""Runs the ablation sweeps of one profile: every experiments/ablations/PROFILE/NAME.yaml with
experiments/run_sweep.py into out/ablations/PROFILE/NAME/ (records.jsonl, runs/), resumable like it.

Usage: run_ablations.py PROFILE [--only NAME,NAME] [--jobs N] [--anthroplan BIN] [--out-root DIR] [--quiet]

PROFILE is `quick` (three shipped problems, one seed, 10 s per run: minutes, for CI and `make paper`) or
`paper` (the shipped problems, the generated families, MotionBenchMaker problems, three seeds, 30 s: hours).

Before a sweep that has runs left to do, one line is appended to out/ablations/PROFILE/NAME/provenance.jsonl:
when, the sweep file, the commit (git rev-parse HEAD; `dirty` when tracked files differ from it), the machine
(OS, architecture, CPU model, cores, memory; no host name), the anthroplan binary's SHA-256 and the number of
runs to do. The result records themselves carry no commit or machine (run_sweep.py does not add them), so the
analysis scripts quote this log in their provenance lines (analysis/ablation_common.py). Prints each sweep's
wall time. Exit 0, or the first failing sweep's exit status.
"""
import argparse
import datetime
import glob
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "experiments"))
import run_sweep  # noqa: E402


def provenance_entry(sweep_path, binary, todo):
    origin = run_sweep.provenance(binary)
    return {"written_at": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "sweep": os.path.relpath(sweep_path, ROOT), "commit": origin["commit"], "dirty": origin["dirty"],
            "machine": origin["machine"], "anthroplan_sha256": origin["binary_sha256"], "runs_to_do": todo}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("profile", help="quick or paper (a folder of experiments/ablations/)")
    ap.add_argument("--only", help="comma-separated ablation names (default: every NAME.yaml of the profile)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--anthroplan", default=os.path.join(ROOT, "build", "anthroplan"))
    ap.add_argument("--out-root", default=os.path.join(ROOT, "out", "ablations"))
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    sweeps = sorted(glob.glob(os.path.join(ROOT, "experiments", "ablations", a.profile, "*.yaml")))
    if a.only:
        wanted = a.only.split(",")
        missing = [n for n in wanted if not os.path.exists(os.path.join(ROOT, "experiments", "ablations", a.profile,
                                                                        n + ".yaml"))]
        if missing:
            print(f"run_ablations: no experiments/ablations/{a.profile}/{missing[0]}.yaml", file=sys.stderr)
            return 2
        sweeps = [s for s in sweeps if os.path.splitext(os.path.basename(s))[0] in wanted]
    if not sweeps:
        print(f"run_ablations: no sweeps in experiments/ablations/{a.profile}/", file=sys.stderr)
        return 2
    if not os.access(a.anthroplan, os.X_OK):
        print(f"run_ablations: {a.anthroplan}: not an executable (make build)", file=sys.stderr)
        return 2
    started = time.monotonic()
    for path in sweeps:
        name = os.path.splitext(os.path.basename(path))[0]
        out = os.path.join(a.out_root, a.profile, name)
        try:
            sweep = run_sweep.load_sweep(path)
            runs = run_sweep.expand_runs(sweep, os.path.dirname(a.anthroplan))
        except run_sweep.SweepError as e:
            print(f"run_ablations: {e}", file=sys.stderr)
            return 2
        done = run_sweep.done_ids(os.path.join(out, "records.jsonl"))
        todo = len([r for r in runs if r["id"] not in done])
        if todo:
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "provenance.jsonl"), "a") as f:
                f.write(json.dumps(provenance_entry(path, a.anthroplan, todo), sort_keys=True) + "\n")
        t0 = time.monotonic()
        cmd = [sys.executable, os.path.join(ROOT, "experiments", "run_sweep.py"), path, "--out", out,
               "--jobs", str(a.jobs), "--anthroplan", a.anthroplan] + (["--quiet"] if a.quiet else [])
        code = subprocess.run(cmd, cwd=ROOT).returncode
        if not a.quiet:
            print(f"run_ablations: {a.profile}/{name}: {len(runs)} runs ({todo} run now) in "
                  f"{time.monotonic() - t0:.0f} s", file=sys.stderr)
        if code != 0:
            return code
    if not a.quiet:
        print(f"run_ablations: {a.profile}: {len(sweeps)} sweeps in {time.monotonic() - started:.0f} s",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

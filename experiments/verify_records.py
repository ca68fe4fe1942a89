#!/usr/bin/python3
"""Replays every solved result record of one or more sweeps with `anthroplan verify`: the exact (CGAL) backend
alone checks that each trajectory is collision-free at the step, within the joint limits, from the problem's
start to its goal, and as long as its record says (FORMATS.md), whichever planner made it.

Usage: verify_records.py RECORDS.jsonl[.gz] ... [--anthroplan BIN] [--build-dir DIR] [--jobs N] [--step X]
                         [--quiet]

A record's problem is the file it names (a path elsewhere that ends in data/... is looked up in this
checkout's data/), or, for a MotionBenchMaker problem (labelled SET/NNNN in its `run`), the set's files under
BUILD-DIR/mbm/problems (as run_sweep.py names them). Records that are not solved are counted, not replayed.
Each replay is one process on one thread, N at a time (default: the number of cores); progress on a terminal.
Prints each record that fails with what `anthroplan verify` said, then one summary line.

Exit status: 0 every solved record verified, 1 some did not, 2 bad input or a record that could not be
replayed (its problem not found, the replay's own error).
"""
import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "experiments"))
sys.path.insert(0, os.path.join(ROOT, "analysis"))
import run_sweep  # noqa: E402
import records  # noqa: E402
from records import local_problem  # noqa: E402


class VerifyError(Exception):
    pass


def read_records(path):
    """(where, record) for every line of a sweep's JSONL file (gzip when it ends in .gz), strictly: the
    analysis scripts' reader (analysis/records.py), so that what one replays the others count."""
    try:
        return records.load_records([path], unique=False)
    except records.RecordError as e:
        raise VerifyError(str(e))


MBM_LABEL = re.compile(r"^(?P<set>[A-Za-z0-9_]+)/(?P<n>\d{4})$")


def problem_args(record, build_dir):
    """The arguments of `anthroplan verify` that name the record's problem; None when it cannot be found."""
    label = (record.get("run") or {}).get("problem", "")
    named = str(record.get("problem", ""))
    m = MBM_LABEL.match(label)
    if m and os.path.basename(named) == f"request{m['n']}.yaml":
        args = run_sweep.mbm_problem_args(build_dir, m["set"], int(m["n"]))
        return args if all(os.path.isfile(a) for a in args[1::2]) else None
    path = local_problem(named)
    return [path] if path else None


def replay(binary, number, record, args, step, scratch):
    """(outcome, text): outcome 'verified', 'failed' or 'error'. The record is written to scratch/NUMBER.json."""
    path = os.path.join(scratch, f"{number}.json")
    with open(path, "w") as f:
        json.dump(record, f)
    try:
        p = subprocess.run([binary, "verify", path, *args, "--threads", "1", "--step", str(step)],
                           capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        return "error", "the replay took more than 600 s"
    finally:
        os.remove(path)
    outcome = {0: "verified", 1: "failed"}.get(p.returncode, "error")
    return outcome, (p.stdout + p.stderr).strip()


def describe(where, record):
    run = record.get("run") or {}
    who = " ".join(f"{k} {run[k]}" for k in ("problem", "planner", "setting", "seed") if k in run)
    return f"{where} ({who or record.get('problem')})"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("records", nargs="+")
    ap.add_argument("--anthroplan", default=os.path.join(ROOT, "build", "anthroplan"))
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    try:
        if a.jobs < 1:
            raise VerifyError("--jobs expects a count >= 1")
        if not 0 < a.step <= 0.1:
            raise VerifyError("--step expects a number in (0, 0.1] (rad)")
        if not os.access(a.anthroplan, os.X_OK):
            raise VerifyError(f"{a.anthroplan}: no anthroplan binary (build first, or give --anthroplan)")
        records = [wr for path in a.records for wr in read_records(path)]
    except VerifyError as e:
        print(f"verify_records.py: {e}", file=sys.stderr)
        return 2
    solved = [(w, r) for w, r in records if r.get("status") == "solved"]
    counts = {"verified": 0, "failed": 0, "error": 0}
    reports = []
    show = sys.stderr.isatty() and not a.quiet
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as scratch, concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = {}
        for number, (where, record) in enumerate(solved):
            args = problem_args(record, a.build_dir)
            if args is None:
                counts["error"] += 1
                reports.append((where, "error", f"{describe(where, record)}: its problem "
                                f"'{record.get('problem')}' is not to be found here"))
                continue
            futures[pool.submit(replay, a.anthroplan, number, record, args, a.step, scratch)] = (where, record)
        done = 0
        for future in concurrent.futures.as_completed(futures):
            where, record = futures[future]
            outcome, text = future.result()
            counts[outcome] += 1
            if outcome != "verified":
                reports.append((where, outcome, f"{describe(where, record)}:\n{text}"))
            done += 1
            if show:
                elapsed = time.monotonic() - t0
                print(f"\r  {done}/{len(futures)} replayed, {counts['failed']} failed, {elapsed:.0f} s, about "
                      f"{elapsed / done * (len(futures) - done):.0f} s to go   ", end="", file=sys.stderr, flush=True)
    if show:
        print(file=sys.stderr)
    for where, outcome, text in sorted(reports):
        print(("NOT VERIFIED " if outcome == "failed" else "COULD NOT REPLAY ") + text)
    print(f"{len(records)} records, {len(solved)} solved: {counts['verified']} verified by the exact replay at "
          f"{a.step} rad, {counts['failed']} not, {counts['error']} could not be replayed")
    if counts["error"]:
        return 2
    return 1 if counts["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())

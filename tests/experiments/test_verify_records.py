#!/usr/bin/python3
"""experiments/verify_records.py: a sweep's solved records replayed by `anthroplan verify`. Records that `anthroplan
plan` wrote verify (exit 0); one whose trajectory is cut straight through a shelf is reported with the pair that
collides (exit 1); unsolved records are counted, not replayed; a record whose problem is nowhere to be found, a
file that is not records, and bad options exit 2. Also the archived records (no trajectory points) exit 2, not 0.

Usage: test_verify_records.py ANTHROPLAN_BINARY
"""
import copy
import gzip
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "experiments", "verify_records.py")


def run(binary, *args):
    return subprocess.run([sys.executable, SCRIPT, "--anthroplan", binary, "--quiet", *args],
                          capture_output=True, text=True)


def plan(binary, problem, out):
    p = subprocess.run([binary, "plan", os.path.join(ROOT, "data", "problems", problem + ".yaml"), "-o", out,
                        "--quiet", "--search", "cells", "--evaluation", "lazy"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    with open(out) as f:
        record = json.load(f)
    record["run"] = {"problem": problem, "planner": "cgroups", "setting": "default", "seed": 1}
    return record


def write(path, records, compress=False):
    opener = gzip.open if compress else open
    with opener(path, "wt") as f:
        for r in records:
            f.write(json.dumps(r) + "\n")
    return path


def main(binary):
    with tempfile.TemporaryDirectory() as tmp:
        clutter = plan(binary, "human_clutter", os.path.join(tmp, "a.json"))
        simple = plan(binary, "human_simple", os.path.join(tmp, "b.json"))
        unsolved = dict(copy.deepcopy(simple), status="timeout")
        unsolved["joint_trajectory"]["points"] = []
        good = write(os.path.join(tmp, "good.jsonl.gz"), [clutter, simple, unsolved], compress=True)
        p = run(binary, good)
        assert p.returncode == 0, p.stdout + p.stderr
        assert "3 records, 2 solved: 2 verified" in p.stdout, p.stdout
        assert "0 not, 0 could not be replayed" in p.stdout, p.stdout

        # The trajectory cut straight from its first point to its last: through a shelf board.
        cut = copy.deepcopy(clutter)
        points = cut["joint_trajectory"]["points"]
        cut["joint_trajectory"]["points"] = [points[0], points[-1]]
        cut["run"]["seed"] = 2
        bad = write(os.path.join(tmp, "bad.jsonl"), [clutter, cut])
        p = run(binary, bad, "--jobs", "1")
        assert p.returncode == 1, p.stdout + p.stderr
        assert "2 records, 2 solved: 1 verified by the exact replay at 0.01 rad, 1 not" in p.stdout, p.stdout
        assert "NOT VERIFIED " + bad + ":2 (problem human_clutter planner cgroups setting default seed 2)" in p.stdout, \
            p.stdout
        assert "NOT collision-free" in p.stdout and "shelf" in p.stdout, p.stdout

        # A problem named in another checkout is found in this one's data/.
        moved = copy.deepcopy(simple)
        moved["problem"] = "/elsewhere/anthroplan/data/problems/human_simple.yaml"
        assert run(binary, write(os.path.join(tmp, "moved.jsonl"), [moved])).returncode == 0

        # Bad input.
        lost = dict(copy.deepcopy(simple), problem="/nowhere/problem.yaml")
        p = run(binary, write(os.path.join(tmp, "lost.jsonl"), [lost]))
        assert p.returncode == 2 and "is not to be found here" in p.stdout, p.stdout + p.stderr
        slim = copy.deepcopy(simple)
        del slim["joint_trajectory"]["points"]  # as archive_records.py keeps records
        p = run(binary, write(os.path.join(tmp, "slim.jsonl"), [slim]))
        assert p.returncode == 2 and "missing key 'points'" in p.stdout, p.stdout + p.stderr
        with open(os.path.join(tmp, "junk.jsonl"), "w") as f:
            f.write("{not json\n")
        p = run(binary, os.path.join(tmp, "junk.jsonl"))
        assert p.returncode == 2 and "junk.jsonl:1: not JSON" in p.stderr, p.stderr
        assert run(binary, os.path.join(tmp, "missing.jsonl")).returncode == 2
        assert run(binary, good, "--jobs", "0").returncode == 2
        assert run(binary, good, "--step", "0").returncode == 2
        assert run(os.path.join(tmp, "no-binary"), good).returncode == 2
    print("verify_records: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

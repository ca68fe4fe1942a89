#!/usr/bin/python3
"""The experiment runner end to end on a tiny sweep: records, resuming, a failing run recorded, the table.

Usage: test_sweep.py ANTHROPLAN_BINARY
"""
import gzip
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = """format: anthroplan-sweep/1
name: tiny
time_limit_s: 5
problems: [data/problems/human_simple.yaml]
planners: [cgroups, "ompl:RRTConnect"]
settings:
  - {label: default, args: [--smooth, shortcut]}
  - {label: broken, args: [--resolution, x]}
seeds: [1]
"""


def run(*args):
    return subprocess.run([sys.executable] + list(args), cwd=ROOT, capture_output=True, text=True)


def main():
    binary = sys.argv[1]
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        sweep = os.path.join(tmp, "tiny.yaml")
        with open(sweep, "w") as f:
            f.write(SWEEP)
        out = os.path.join(tmp, "out")
        first = run("experiments/run_sweep.py", sweep, "--out", out, "--anthroplan", binary, "--quiet")
        # The broken setting's runs are recorded as crashed, and the sweep says so in its exit status and a line.
        check(first.returncode == 2 and "2 runs had bad input" in first.stderr and "--resolution expects an integer"
              in first.stderr, f"first sweep exit {first.returncode}: {first.stderr}")
        with open(os.path.join(out, "records.jsonl")) as f:
            records = [json.loads(line) for line in f if line.strip()]
        check(len(records) == 4, f"4 records expected, got {len(records)}")
        by = {(r["run"]["planner"], r["run"]["setting"]): r for r in records}
        for planner in ("cgroups", "ompl:RRTConnect"):
            r = by.get((planner, "default"), {})
            check(r.get("status") == "solved" and r.get("metrics", {}).get("certified") is True,
                  f"{planner}: solved and certified expected, got {r.get('status')}")
            check(r.get("format") == "anthroplan-result/1", f"{planner}: a result record expected")
            bad = by.get((planner, "broken"), {})
            check(bad.get("status") == "crashed" and "exit 2" in bad.get("failure", {}).get("reason", ""),
                  f"{planner}: the broken setting should be recorded as crashed with exit 2, got {bad.get('status')}")
        # Resuming redoes the runs refused as bad input (a sweep file mended under the same labels), not the others.
        again = run("experiments/run_sweep.py", sweep, "--out", out, "--anthroplan", binary)
        check(again.returncode == 2 and "2 already recorded, 2 to go" in again.stderr, f"resume: {again.stderr}")
        with open(os.path.join(out, "records.jsonl")) as f:
            check(sum(1 for line in f if line.strip()) == 4, "resuming must not add records")
        # The runner itself killed mid-write leaves a cut line: the next call drops it and redoes that run.
        with open(os.path.join(out, "records.jsonl")) as f:
            lines = [line for line in f if line.strip()]
        with open(os.path.join(out, "records.jsonl"), "w") as f:
            f.writelines(lines[:3])
            f.write(lines[3][: len(lines[3]) // 2])
        repaired = run("experiments/run_sweep.py", sweep, "--out", out, "--anthroplan", binary, "--quiet")
        check(repaired.returncode in (0, 2), f"repair: {repaired.stderr}")
        with open(os.path.join(out, "records.jsonl")) as f:
            try:
                parsed = [json.loads(line) for line in f if line.strip()]
            except ValueError as e:
                parsed = []
                check(False, f"after a cut line the records must be valid JSONL again: {e}")
        check(len(parsed) == 4 and len({r["run"]["id"] for r in parsed}) == 4, f"4 distinct records after repair, got {len(parsed)}")
        # Relative --out and --anthroplan mean the caller's directory, not the repository root.
        rel = subprocess.run([sys.executable, os.path.join(ROOT, "experiments/run_sweep.py"), sweep, "--out", "rel",
                              "--anthroplan", os.path.relpath(binary, tmp), "--quiet"], cwd=tmp, capture_output=True, text=True)
        check(rel.returncode == 2 and "bad input" in rel.stderr, f"relative paths: {rel.stderr}")
        with open(os.path.join(tmp, "rel", "records.jsonl")) as f:
            statuses = sorted(json.loads(line)["status"] for line in f if line.strip())
        check(statuses == ["crashed", "crashed", "solved", "solved"], f"relative paths: statuses {statuses}")
        table = run("analysis/sweep_table.py", os.path.join(out, "records.jsonl"))
        check(table.returncode == 0 and "| human_simple | cgroups [default] | 1 | 1/1 |" in table.stdout, f"table: {table.stdout}{table.stderr}")
        latex = run("analysis/sweep_table.py", os.path.join(out, "records.jsonl"), "--latex")
        check("\\begin{tabular}" in latex.stdout, "LaTeX table expected")
        # Records kept gzipped (results/) give the same table.
        with open(os.path.join(out, "records.jsonl"), "rb") as f, gzip.open(os.path.join(tmp, "records.jsonl.gz"), "wb") as g:
            g.write(f.read())
        zipped = run("analysis/sweep_table.py", os.path.join(tmp, "records.jsonl.gz"))
        check(zipped.returncode == 0 and zipped.stdout == table.stdout, f"gzipped records: {zipped.stderr}")
        # Records the table cannot trust: exit 2 naming the line, not a table without the row.
        with open(os.path.join(out, "records.jsonl")) as f:
            lines = [line for line in f if line.strip()]
        for what, text, message in (("a cut line", lines[0] + lines[1][:40], ":2: not JSON"),
                                    ("an empty file", "", "no records"),
                                    ("a run twice", lines[0] + lines[0], "recorded twice")):
            bad = os.path.join(tmp, "bad.jsonl")
            with open(bad, "w") as f:
                f.write(text)
            r = run("analysis/sweep_table.py", bad)
            check(r.returncode == 2 and message in r.stderr, f"table of {what}: exit {r.returncode}: {r.stderr}")
        # A binary that cannot start stops the sweep (exit 2, nothing recorded for it), not every run.
        missing = run("experiments/run_sweep.py", sweep, "--out", os.path.join(tmp, "missing"), "--anthroplan",
                      os.path.join(tmp, "no-such-binary"), "--quiet")
        check(missing.returncode == 2 and "cannot start" in missing.stderr, f"missing binary: {missing.stderr}")
        check(not os.path.exists(os.path.join(tmp, "missing")), "a binary that cannot start: nothing written")
        # A planner variant under its own name, with arguments of its own.
        variant_sweep = os.path.join(tmp, "variant.yaml")
        with open(variant_sweep, "w") as f:
            f.write(SWEEP.replace('planners: [cgroups, "ompl:RRTConnect"]',
                                  'planners: [{name: cgroups-lazy, planner: cgroups, args: [--search, cells, --evaluation, lazy]}]')
                    .replace("  - {label: broken, args: [--resolution, x]}\n", ""))
        variant = run("experiments/run_sweep.py", variant_sweep, "--out", os.path.join(tmp, "variant"), "--anthroplan",
                      binary, "--quiet")
        check(variant.returncode == 0, f"planner variant: {variant.stderr}")
        with open(os.path.join(tmp, "variant", "records.jsonl")) as f:
            v = [json.loads(line) for line in f if line.strip()]
        check(len(v) == 1 and v[0]["run"]["planner"] == "cgroups-lazy" and v[0]["planner"] == "cgroups"
              and v[0]["settings"]["evaluation"] == "lazy" and v[0]["status"] == "solved",
              f"planner variant: {[(r['run'], r.get('status')) for r in v]}")
        with open(variant_sweep, "w") as f:
            f.write(SWEEP.replace('planners: [cgroups, "ompl:RRTConnect"]', 'planners: [{name: x, plnner: cgroups}]'))
        bad_variant = run("experiments/run_sweep.py", variant_sweep, "--out", os.path.join(tmp, "variant"), "--anthroplan", binary)
        check(bad_variant.returncode == 2 and "plnner" in bad_variant.stderr, f"a mistyped planner entry: {bad_variant.stderr}")
        bad_sweep = os.path.join(tmp, "bad.yaml")
        with open(bad_sweep, "w") as f:
            f.write(SWEEP.replace("seeds:", "seedz:"))
        bad = run("experiments/run_sweep.py", bad_sweep, "--out", out, "--anthroplan", binary)
        check(bad.returncode == 2 and "seedz" in bad.stderr, f"a mistyped key must exit 2 naming it: {bad.stderr}")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

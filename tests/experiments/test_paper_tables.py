#!/usr/bin/python3
"""The paper's tables are reproducible from their records: analysis/table_grouping.py (and the shared
analysis/ablation_common.py every table uses) on a small fixed set of synthetic records gives the medians and
interquartile ranges that an independent computation (numpy.percentile, from the values the records were
built from) gives; --check passes on the tables it just wrote, and fails (exit 1, naming the file) once a
record changes or a number in a checked-in table is edited. paper_numbers.py and paper_artifacts.py --check
likewise.

Usage: test_paper_tables.py
"""
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ANALYSIS = os.path.join(ROOT, "analysis")

# The fixed experiment: 3 problems x 3 settings (joints per group) x 4 seeds. time = BASE[problem] *
# FACTOR[setting] * (1 + seed / 20); a few runs fail. Everything below is computed from these, not from records.
PROBLEMS = {"p_open": 0.5, "p_narrow": 2.0, "fam-medium/0001": 1.1}
FACTORS = {"1": 1.7, "2": 1.0, "3": 1.3}
SEEDS = [1, 2, 3, 4]
FAILED = {("p_narrow", "3", 2): "timeout", ("p_narrow", "3", 4): "no_path", ("p_open", "1", 3): "crashed"}
UNCERTIFIED = {("fam-medium/0001", "1", 1)}  # solved but not certified: a failure


def time_of(problem, setting, seed):
    return PROBLEMS[problem] * FACTORS[setting] * (1 + seed / 20)


def length_of(problem, setting, seed):
    return 3.0 + len(problem) * 0.25 + int(setting) * 0.4 + seed * 0.01


def cells_of(problem, setting, seed):
    return int(10000 * PROBLEMS[problem] * int(setting) ** 2) + seed


def record(problem, setting, seed):
    run = {"problem": problem, "planner": "cgroups", "setting": setting, "seed": seed, "wall_s": 1.0,
           "id": hashlib.sha1(f"{problem}|{setting}|{seed}".encode()).hexdigest()[:16]}
    status = FAILED.get((problem, setting, seed), "solved")
    if status == "crashed":
        return {"format": "anthroplan-result/1", "planner": "cgroups", "status": "crashed",
                "failure": {"group": -1, "reason": "exit -9"}, "run": run}
    solved = status == "solved"
    certified = solved and (problem, setting, seed) not in UNCERTIFIED
    return {"format": "anthroplan-result/1", "planner": "cgroups", "status": status, "run": run, "seed": seed,
            "settings": {"joints_per_group": int(setting), "time_limit_s": 10},
            "times_s": {"total": time_of(problem, setting, seed) if solved else 10.0},
            "counts": {"cells": cells_of(problem, setting, seed), "collision_checks": 2 * cells_of(problem, setting, seed),
                       "backtracks": 1 if (problem, setting) == ("p_narrow", "1") else 0, "regions": 3},
            "metrics": {"certified": certified,
                        "length_rad": length_of(problem, setting, seed) if solved else None,
                        "min_clearance_m": 0.01 * seed if solved else None,
                        "smoothness": 0.001 * seed * int(setting) if solved else None}}


def succeeded(problem, setting, seed):
    return (problem, setting, seed) not in FAILED and (problem, setting, seed) not in UNCERTIFIED


def quartiles(values):
    return [float(v) for v in numpy.percentile(numpy.array(values, dtype=float), [25, 50, 75])]


CELL = re.compile(r"^(?P<m>[-0-9.e+]+)(?P<unit>[kM]?) \[(?P<a>[-0-9.e+]+)[kM]?, (?P<b>[-0-9.e+]+)[kM]?\]$")


def parse_stat(text):
    """'1.23 [0.5, 2.0]' -> (q1, median, q3) as floats (k and M suffixes applied)."""
    m = CELL.match(text.strip())
    if not m:
        raise ValueError(f"not a median [q1, q3] cell: {text!r}")
    scale = {"": 1, "k": 1e3, "M": 1e6}[m.group("unit")]
    suffix = re.findall(r"([kM]?)[,\]]", text)
    s = [{"": 1, "k": 1e3, "M": 1e6}[x] for x in suffix]
    return float(m.group("a")) * s[0], float(m.group("m")) * scale, float(m.group("b")) * s[1]


def markdown_rows(text):
    """The first table of a Markdown file as {first cell: {header: cell}}."""
    lines = [l for l in text.splitlines() if l.startswith("|")]
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    rows = {}
    for line in lines[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows[cells[0]] = dict(zip(header, cells))
    return rows


def close(a, b, rel=6e-3):
    """Equal to the 3 significant digits the tables print."""
    return abs(a - b) <= rel * max(abs(a), abs(b)) + 1e-12


def main():
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    def run(script, *args):
        return subprocess.run([sys.executable, os.path.join(ANALYSIS, script)] + list(args),
                              capture_output=True, text=True)

    with tempfile.TemporaryDirectory() as tmp:
        abl = os.path.join(tmp, "ablations", "synthetic")
        os.makedirs(os.path.join(abl, "grouping"))
        records = os.path.join(abl, "grouping", "records.jsonl")
        with open(records, "w") as f:
            for problem in PROBLEMS:
                for setting in FACTORS:
                    for seed in SEEDS:
                        f.write(json.dumps(record(problem, setting, seed), sort_keys=True) + "\n")
        md, tex = os.path.join(tmp, "tab_grouping.md"), os.path.join(tmp, "tab_grouping.tex")
        p = run("table_grouping.py", records, "--md", md, "--tex", tex)
        check(p.returncode == 0, f"table_grouping.py: exit {p.returncode}: {p.stderr}")
        with open(md) as f:
            text = f.read()
        rows = markdown_rows(text)
        check(set(rows) == {"1", "2", "3"}, f"one row per setting, in order: {list(rows)}")
        for setting in FACTORS:
            row = rows.get(setting, {})
            runs = [(pr, seed) for pr in PROBLEMS for seed in SEEDS]
            ok = [(pr, seed) for pr, seed in runs if succeeded(pr, setting, seed)]
            check(row.get("runs") == str(len(runs)), f"setting {setting}: runs {row.get('runs')} != {len(runs)}")
            check(row.get("solved") == f"{len(ok)}/{len(runs)}", f"setting {setting}: solved {row.get('solved')}, "
                                                                 f"expected {len(ok)}/{len(runs)}")
            expected = {
                "time (s)": quartiles([time_of(pr, setting, s) for pr, s in ok]),
                "length (rad)": quartiles([length_of(pr, setting, s) for pr, s in ok]),
                "min clearance (mm)": quartiles([10.0 * s for _, s in ok]),
                "smoothness": quartiles([0.001 * s * int(setting) for _, s in ok]),
                # work is counted over every run that reports it: all but the crashed one
                "cells": quartiles([cells_of(pr, setting, s) for pr, s in runs
                                    if FAILED.get((pr, setting, s)) != "crashed"]),
            }
            if setting != "2":  # paired with 2 joints per group, same problem and seed, both succeeded
                expected["time / baseline"] = quartiles(
                    [time_of(pr, setting, s) / time_of(pr, "2", s) for pr, s in ok if succeeded(pr, "2", s)])
            for column, (q1, q2, q3) in expected.items():
                try:
                    got = parse_stat(row.get(column, ""))
                except ValueError as e:
                    check(False, f"setting {setting}, {column}: {e}")
                    continue
                check(all(close(g, e) for g, e in zip(got, (q1, q2, q3))),
                      f"setting {setting}, {column}: table {got}, independent {q1, q2, q3}")
        check(rows.get("2", {}).get("time / baseline") == "1 (baseline)", "the baseline row says so")
        check(rows.get("1", {}).get("backtracks") == "4 (4)", f"backtracks: {rows.get('1', {}).get('backtracks')}")
        check("_Provenance: 36 runs (3 problems; seeds 1, 2, 3, 4; planner cgroups)" in text
              and "commit: unknown (not in the records)" in text, "the provenance line names the records")
        with open(tex) as f:
            latex = f.read()
        check(all(k in latex for k in ("\\toprule", "\\midrule", "\\bottomrule", "\\begin{tabular}")),
              "the LaTeX table is booktabs")
        q = quartiles([time_of(pr, "2", s) for pr in PROBLEMS for s in SEEDS])
        check(f"{q[1]:.3g}" in latex, f"the LaTeX table has the median time {q[1]:.3g}")

        # --check: the tables just written match; an edited table or a changed record does not.
        p = run("table_grouping.py", records, "--md", md, "--tex", tex, "--check")
        check(p.returncode == 0, f"--check on fresh tables: exit {p.returncode}: {p.stderr}")
        tampered = os.path.join(tmp, "tampered.md")
        shutil.copy(md, tampered)
        with open(tampered) as f:
            t = f.read()
        t2 = t.replace(f"| {len(ok)}/12 |", f"| {len(ok) - 1}/12 |", 1)  # a number edited by hand
        check(t2 != t, "the tamper changed something")
        with open(tampered, "w") as f:
            f.write(t2)
        p = run("table_grouping.py", records, "--md", tampered, "--check")
        check(p.returncode == 1 and "tampered.md does not match its records" in p.stderr,
              f"--check on an edited table: exit {p.returncode}: {p.stderr[:300]}")
        lines = open(records).read().splitlines()
        changed = json.loads(lines[0])
        changed["times_s"]["total"] *= 3  # the record changes after the table was made
        stale = os.path.join(tmp, "stale.jsonl")
        with open(stale, "w") as f:
            f.write("\n".join([json.dumps(changed)] + lines[1:]) + "\n")
        stale_md = os.path.join(tmp, "stale.md")
        run("table_grouping.py", stale, "--md", stale_md)  # the same provenance path, so only numbers differ
        with open(records, "w") as f:
            f.write("\n".join(lines) + "\n")
        shutil.copy(records, stale)
        p = run("table_grouping.py", stale, "--md", stale_md, "--check")
        check(p.returncode == 1 and "does not match its records" in p.stderr,
              f"--check on a table whose records changed: exit {p.returncode}: {p.stderr[:300]}")
        p = run("table_grouping.py", records, "--check")
        check(p.returncode == 2, f"--check without a file to compare: exit {p.returncode}")

        # A malformed record is named by file and line.
        bad = os.path.join(tmp, "bad.jsonl")
        with open(bad, "w") as f:
            f.write(lines[0] + "\n{\"status\": \"solved\"}\n")
        p = run("table_grouping.py", bad)
        check(p.returncode == 2 and "bad.jsonl:2" in p.stderr, f"malformed record: exit {p.returncode}: {p.stderr}")

        # One run: no spread is shown, the cell says so.
        single = os.path.join(tmp, "single.jsonl")
        with open(single, "w") as f:
            f.write(json.dumps(record("p_open", "2", 1)) + "\n")
        p = run("table_grouping.py", single)
        check(p.returncode == 0 and "(1 run)" in p.stdout, f"a single run is marked: {p.stdout[:400]}")

        # The text's numbers (paper_numbers.py) and the whole set (paper_artifacts.py --check).
        numbers = os.path.join(tmp, "numbers.tex")
        p = run("paper_numbers.py", abl, "--tex", numbers)
        check(p.returncode == 0, f"paper_numbers.py: exit {p.returncode}: {p.stderr}")
        with open(numbers) as f:
            n = f.read()
        solved2 = sum(1 for pr in PROBLEMS for s in SEEDS if succeeded(pr, "2", s))
        check("\\newcommand{\\GroupingRuns}{36}" in n and f"2: {solved2}/12 solved" in n,
              f"numbers.tex: GroupingRuns and GroupingSummary: {n[:600]}")
        check("\\newcommand{\\ClearanceSummary}{not run}" in n, "an ablation without records says not run")
        gen = os.path.join(tmp, "generated")
        p = run("paper_artifacts.py", "synthetic", "--records-root", os.path.join(tmp, "ablations"), "-o", gen)
        check(p.returncode == 0 and os.path.exists(os.path.join(gen, "fig_grouping.pdf"))
              and os.path.exists(os.path.join(gen, "tab_grouping.tex")),
              f"paper_artifacts.py: exit {p.returncode}: {p.stderr[-600:]}")
        p = run("paper_artifacts.py", "synthetic", "--records-root", os.path.join(tmp, "ablations"), "-o", gen,
                "--check")
        check(p.returncode == 0, f"paper_artifacts.py --check on fresh artefacts: exit {p.returncode}: {p.stderr}")
        with open(os.path.join(gen, "tab_grouping_by_problem.tex"), "a") as f:
            f.write("% edited\n")
        p = run("paper_artifacts.py", "synthetic", "--records-root", os.path.join(tmp, "ablations"), "-o", gen,
                "--check")
        check(p.returncode == 1 and "tab_grouping_by_problem.tex does not match" in p.stderr,
              f"paper_artifacts.py --check after an edit: exit {p.returncode}: {p.stderr[-400:]}")

    # The ablation sweeps: every profile has the same ablations, each with the same labelled settings (strings,
    # unique) in both sizes, and every problem file they name exists.
    sys.path.insert(0, os.path.join(ROOT, "experiments"))
    import run_sweep
    profiles = {}
    for profile in ("quick", "paper"):
        folder = os.path.join(ROOT, "experiments", "ablations", profile)
        for name in sorted(os.listdir(folder)):
            if not name.endswith(".yaml"):
                continue
            try:
                sweep = run_sweep.load_sweep(os.path.join(folder, name))
            except run_sweep.SweepError as e:
                check(False, f"{profile}/{name}: {e}")
                continue
            labels = [st.get("label") for st in sweep["settings"]]
            check(all(isinstance(l, str) for l in labels) and len(set(labels)) == len(labels),
                  f"{profile}/{name}: setting labels must be distinct strings: {labels}")
            for p in sweep["problems"]:
                if isinstance(p, str):
                    check(os.path.isfile(os.path.join(ROOT, p)), f"{profile}/{name}: no problem file {p}")
                elif "generated" in p:
                    check(os.path.isdir(os.path.join(ROOT, p["generated"])), f"{profile}/{name}: no {p['generated']}")
            profiles.setdefault(profile, {})[name] = labels
    check(set(profiles.get("quick", {})) == set(profiles.get("paper", {})) and len(profiles.get("quick", {})) >= 9,
          f"the quick and paper profiles have the same ablations: {profiles}")
    for name, labels in profiles.get("quick", {}).items():
        check(profiles.get("paper", {}).get(name) == labels, f"{name}: the same settings in both profiles")

    for f in failures:
        print("FAIL:", f)
    print(f"{len(failures)} failure(s)" if failures else "ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

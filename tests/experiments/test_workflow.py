#!/usr/bin/python3
"""workflow/Snakefile with Debian's snakemake: dry runs of the quick and full sweeps under both profiles plan
one shard per problem entry, planner and seed and the five rules after them; with the binary, a tiny sweep
runs end to end under the local profile and under the Slurm profile (through a stand-in sbatch that runs each
job script at once), and the merge keeps whole records only.

Usage: test_workflow.py [ANTHROPLAN_BINARY]     (without it: the dry runs and the merge only)
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SNAKEFILE = os.path.join(ROOT, "workflow", "Snakefile")
PROFILES = os.path.join(ROOT, "workflow", "profiles")
TINY = """format: anthroplan-sweep/1
name: tiny
time_limit_s: 5
problems: [data/problems/human_simple.yaml]
planners: [cgroups, "ompl:RRTConnect"]
settings:
  - {label: default, args: [--smooth, shortcut]}
seeds: [1]
"""
FAKE_SBATCH = """#!/bin/bash
# Stands in for Slurm's sbatch: starts the job script (the last argument) now, its output where --output says.
out=/dev/null
for a in "$@"; do case "$a" in --output=*) out="${a#--output=}";; esac; done
out="${out//%j/4242}"
mkdir -p "$(dirname "$out")"
echo "$*" >> "$(dirname "$out")/sbatch-calls.txt"
bash "${@: -1}" > "$out" 2>&1 &
echo 4242
"""


def snakemake(profile, workdir, *args):
    return subprocess.run(["snakemake", "--snakefile", SNAKEFILE, "--profile", profile, "--directory", workdir]
                          + list(args), capture_output=True, text=True)


def job_stats(output):
    """{rule: count} from the "Job stats:" table of snakemake's report."""
    lines = output.splitlines()
    if "Job stats:" not in lines:
        return {}
    stats = {}
    for line in lines[lines.index("Job stats:") + 3:]:
        fields = line.split()
        if len(fields) < 2 or not fields[1].isdigit():
            break
        stats[fields[0]] = int(fields[1])
    return stats


def expected_jobs(sweep_file):
    with open(sweep_file) as f:
        sweep = yaml.safe_load(f)
    shards = len(sweep["problems"]) * len(sweep["planners"]) * len(sweep["seeds"])
    return {"all": 1, "merge": 1, "table": 1, "success_plot": 1, "ompl_logs": 1, "shard_sweep": shards,
            "run_shard": shards, "total": 2 * shards + 5}


def main():
    binary = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else None
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        # The Slurm profile without its cluster settings: everything else it sets must be valid here too.
        with open(os.path.join(PROFILES, "slurm", "config.yaml")) as f:
            slurm = yaml.safe_load(f)
        check("sbatch" in slurm.get("cluster", "") and "{resources.runtime}" in slurm["cluster"]
              and "{resources.mem_mb}" in slurm["cluster"] and "{resources.partition}" in slurm["cluster"],
              "the Slurm profile submits with sbatch, its time, memory and partition from the rule's resources")
        local_slurm = os.path.join(tmp, "slurm-no-cluster")
        os.makedirs(local_slurm)
        with open(os.path.join(local_slurm, "config.yaml"), "w") as f:
            yaml.safe_dump({k: v for k, v in slurm.items() if not k.startswith("cluster")}, f)
        for profile in (os.path.join(PROFILES, "local"), local_slurm):
            for sweep in ("quick", "full"):
                work = os.path.join(tmp, "dry")
                p = snakemake(profile, work, "--dry-run", "--config", f"profile={sweep}")
                what = f"dry run, {os.path.basename(profile)} profile, {sweep} sweep"
                check(p.returncode == 0, f"{what}: exit {p.returncode}: {p.stderr[-2000:]}")
                want = expected_jobs(os.path.join(ROOT, "experiments", f"{sweep}.yaml"))
                got = job_stats(p.stdout + p.stderr)
                check(got == want, f"{what}: jobs {got}, expected {want}")
                check(not os.path.exists(os.path.join(work, "out")), f"{what}: a dry run must write no outputs")
        p = snakemake(os.path.join(PROFILES, "local"), os.path.join(tmp, "dry"), "-n", "--config", "profle=full")
        check(p.returncode != 0 and "profle" in p.stdout + p.stderr, "a mistyped config key must fail, naming it")

        # The merge: whole records in order, a line the runner cut short left out, a repeated run an error.
        shards = [os.path.join(tmp, f"shard{i}.jsonl") for i in range(2)]
        with open(shards[0], "w") as f:
            f.write(json.dumps({"run": {"id": "a"}}) + "\n" + '{"run": {"id": "b"' + "\n"
                    + json.dumps({"run": {"id": "b"}}) + "\n")
        with open(shards[1], "w") as f:
            f.write(json.dumps({"run": {"id": "c"}}) + "\n")
        merged = os.path.join(tmp, "merged.jsonl")
        merge = [sys.executable, os.path.join(ROOT, "workflow", "scripts", "merge_records.py")]
        p = subprocess.run(merge + shards + ["-o", merged], capture_output=True, text=True)
        with open(merged) as f:
            ids = [json.loads(line)["run"]["id"] for line in f]
        check(p.returncode == 0 and ids == ["a", "b", "c"] and f"{shards[0]}:2" in p.stderr,
              f"merge: {ids}, {p.stderr}")
        p = subprocess.run(merge + [shards[1], shards[1], "-o", merged], capture_output=True, text=True)
        check(p.returncode == 2 and "twice" in p.stderr, f"merge of a run twice: exit 2 expected: {p.stderr}")

        if binary:
            sweep = os.path.join(tmp, "tiny.yaml")
            with open(sweep, "w") as f:
                f.write(TINY)
            fake_bin = os.path.join(tmp, "bin")
            os.makedirs(fake_bin)
            with open(os.path.join(fake_bin, "sbatch"), "w") as f:
                f.write(FAKE_SBATCH)
            os.chmod(os.path.join(fake_bin, "sbatch"), 0o755)
            os.environ["PATH"] = fake_bin + os.pathsep + os.environ["PATH"]
            for profile in ("local", "slurm"):
                work = os.path.join(tmp, profile)
                config = ["--config", f"sweep={sweep}", "out=out", f"anthroplan={binary}"]
                p = snakemake(os.path.join(PROFILES, profile), work, *config)
                check(p.returncode == 0, f"{profile}: the tiny workflow: exit {p.returncode}: {p.stderr[-3000:]}")
                out = os.path.join(work, "out")
                try:
                    with open(os.path.join(out, "records.jsonl")) as f:
                        records = [json.loads(line) for line in f]
                    with open(os.path.join(out, "table.md")) as f:
                        table = f.read()
                    with open(os.path.join(out, "table.tex")) as f:
                        tex = f.read()
                    with open(os.path.join(out, "success.png"), "rb") as f:
                        png = f.read(8)
                    with open(os.path.join(out, "ompl_logs", "human_simple.default.log")) as f:
                        log = f.read()
                except OSError as e:
                    failures.append(f"{profile}: an output is missing: {e}")
                    continue
                runs = sorted((r["run"]["planner"], r["status"]) for r in records)
                check(runs == [("cgroups", "solved"), ("ompl:RRTConnect", "solved")], f"{profile}: records {runs}")
                check("| human_simple | cgroups | 1 | 1/1 |" in table and "\\begin{tabular}" in tex,
                      f"{profile}: tables {table}")
                check(png == b"\x89PNG\r\n\x1a\n" and os.path.getsize(os.path.join(out, "success.pdf")) > 0,
                      f"{profile}: the plot")
                check("\ngeometric_cgroups\n" in log and "\ngeometric_RRTConnect\n" in log
                      and "\n5 seconds per run\n" in log, f"{profile}: the OMPL log")
                again = snakemake(os.path.join(PROFILES, profile), work, "-n", *config)
                check("Nothing to be done" in again.stdout + again.stderr, f"{profile}: a second run has work left")
            calls = os.path.join(tmp, "slurm", "out", "workflow", "slurm", "sbatch-calls.txt")
            with open(calls) if os.path.exists(calls) else open(os.devnull) as f:
                calls = f.read().splitlines()
            check(len(calls) == 2 and all("--partition=main" in c and "--time=" in c and "--mem=" in c
                                          and "--cpus-per-task=1" in c for c in calls),
                  f"slurm: one sbatch per shard, with its partition, time, memory and cores: {calls}")
        shutil.rmtree(os.path.join(tmp, "dry"), ignore_errors=True)
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

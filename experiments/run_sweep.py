#!/usr/bin/python3
"""Runs an experiment sweep: problems x planners x settings x seeds, one `anthroplan plan` process per run.

Usage: run_sweep.py SWEEP.yaml [--out DIR] [--jobs N] [--anthroplan BIN] [--quiet]

The sweep file (format anthroplan-sweep/1):

    format: anthroplan-sweep/1
    name: quick
    time_limit_s: 10            # passed as --time-limit; the process is killed 30 s after it
    memory_limit_mb: 4000       # address-space limit of each run
    problems:                   # problem files (relative to the repository root), or published parts
      - data/problems/human_simple.yaml
      - {mbm: bookshelf_tall_both_arms_easy_baxter, first: 3}   # MotionBenchMaker problems 1..3
      - {generated: data/generated/human_shelves-medium}       # every NNNN.yaml there, sorted
    planners:                   # names, or variants under their own name: {name: N, planner: P, args: [...]}
      - cgroups
      - ompl:RRTConnect
      - {name: cgroups-lazy, planner: cgroups, args: [--search, cells, --evaluation, lazy]}
    settings:                   # optional: labelled extra arguments (ablations); default one empty set
      - {label: default, args: []}
    seeds: [1, 2]

A `generated` entry names a directory written by experiments/generate_problems.py: its problems are
labelled FAMILY-DIFFICULTY/NNNN (from its index.yaml). Any other key in a problem entry is an error.

Each run's result record (FORMATS.md) goes to DIR/runs/RUN.json and, with the run's identity (`run`:
problem, planner, setting, seed) and provenance (`run`: commit, dirty, machine, binary_sha256), as one line of
DIR/records.jsonl. Runs already in records.jsonl are
skipped, so an interrupted sweep resumes where it stopped. A run that crashes, exceeds its memory or hangs
is recorded with status "crashed" and its exit code: it costs that run only. Runs go to N parallel processes
(default: the number of cores), each planning on one thread.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import platform
import resource
import subprocess
import sys
import threading
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KNOWN_KEYS = {"format", "name", "time_limit_s", "memory_limit_mb", "problems", "planners", "settings", "seeds"}


class SweepError(Exception):
    pass


def load_sweep(path):
    try:
        with open(path) as f:
            sweep = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise SweepError(f"{path}: {e}")
    if not isinstance(sweep, dict):
        raise SweepError(f"{path}: expected a mapping with format: anthroplan-sweep/1")
    unknown = set(sweep) - KNOWN_KEYS
    if unknown:
        raise SweepError(f"{path}: unknown key(s) {', '.join(sorted(unknown))} (expected {', '.join(sorted(KNOWN_KEYS))})")
    if sweep.get("format") != "anthroplan-sweep/1":
        raise SweepError(f"{path}: format: expected anthroplan-sweep/1, got {sweep.get('format')!r}")
    for key in ("name", "problems", "planners", "seeds"):
        if key not in sweep:
            raise SweepError(f"{path}: missing key '{key}'")
    if not isinstance(sweep["seeds"], list) or not all(isinstance(s, int) and s >= 0 for s in sweep["seeds"]):
        raise SweepError(f"{path}: seeds: expected a list of non-negative integers")
    sweep.setdefault("time_limit_s", 10)
    sweep.setdefault("memory_limit_mb", 4000)
    sweep.setdefault("settings", [{"label": "default", "args": []}])
    return sweep


def mbm_problem_args(build_dir, problem_set, n):
    """The arguments of `anthroplan plan` that name MotionBenchMaker problem n of a set (Baxter, both arms)."""
    directory = os.path.join(build_dir, "mbm", "problems", problem_set)
    baxter = os.path.join(ROOT, "data", "external", "baxter")
    return ["--urdf", os.path.join(baxter, "baxter_mbm.urdf"), "--srdf", os.path.join(baxter, "baxter.srdf"),
            "--scene", os.path.join(directory, f"scene{n:04d}.yaml"),
            "--request", os.path.join(directory, f"request{n:04d}.yaml")]


def expand_problems(sweep, build_dir):
    """Each problem as (label, arguments of `anthroplan plan` that name it).

    An entry is a problem file (label: its name), {mbm: SET, first: N} (labels SET/NNNN), or
    {generated: DIR}: every NNNN.yaml in a directory that experiments/generate_problems.py wrote, sorted
    (labels FAMILY-DIFFICULTY/NNNN, from the directory's index.yaml).
    """
    out = []
    for p in sweep["problems"]:
        if isinstance(p, dict) and set(p) - {"mbm", "first", "generated"}:
            unknown = ", ".join(sorted(str(k) for k in set(p) - {"mbm", "first", "generated"}))
            raise SweepError(f"problem {p!r}: unknown key(s) {unknown} (expected {{mbm: SET, first: N}} or "
                             f"{{generated: DIR}})")
        if isinstance(p, str):
            path = os.path.join(ROOT, p)
            if not os.path.isfile(path):
                raise SweepError(f"problem {p}: no such file")
            out.append((os.path.splitext(os.path.basename(p))[0], [path]))
        elif isinstance(p, dict) and set(p) == {"generated"}:
            directory = os.path.join(ROOT, str(p["generated"]))
            index_path = os.path.join(directory, "index.yaml")
            if not os.path.isdir(directory):
                raise SweepError(f"generated problems {p['generated']}: no directory {directory}")
            try:
                with open(index_path) as f:
                    index = yaml.safe_load(f)
                set_name = f"{index['family']}-{index['difficulty']}"
            except (OSError, yaml.YAMLError, TypeError, KeyError) as e:
                raise SweepError(f"generated problems {p['generated']}: no readable index.yaml with family and "
                                 f"difficulty ({e}); is it a directory written by generate_problems.py?")
            files = sorted(f for f in os.listdir(directory)
                           if len(f) == 9 and f[:4].isdigit() and f.endswith(".yaml"))
            if not files:
                raise SweepError(f"generated problems {p['generated']}: no NNNN.yaml in {directory}")
            for f in files:
                out.append((f"{set_name}/{f[:4]}", [os.path.join(directory, f)]))
        elif isinstance(p, dict) and "generated" in p:
            raise SweepError(f"problem {p!r}: {{generated: DIR}} takes no other key")
        elif isinstance(p, dict) and set(p) <= {"mbm", "first"} and "mbm" in p:
            directory = os.path.join(build_dir, "mbm", "problems", p["mbm"])
            if not os.path.isdir(directory):
                raise SweepError(f"problem set {p['mbm']}: no directory {directory} (build first)")
            for n in range(1, int(p.get("first", 1)) + 1):
                out.append((f"{p['mbm']}/{n:04d}", mbm_problem_args(build_dir, p["mbm"], n)))
        else:
            raise SweepError(f"problem {p!r}: expected a path, {{mbm: SET, first: N}} or {{generated: DIR}}")
    return out


def expand_runs(sweep, build_dir):
    runs = []
    for problem, problem_args in expand_problems(sweep, build_dir):
        for entry in sweep["planners"]:
            # A planner: its name (cgroups, ompl:NAME), or {name: LABEL, planner: P, args: [...]}, a variant of
            # P under its own name (its identity), with arguments of its own before the setting's.
            if isinstance(entry, str):
                planner, name, planner_args = entry, entry, []
            elif (isinstance(entry, dict) and {"name", "planner"} <= set(entry) <= {"name", "planner", "args"}
                  and isinstance(entry["name"], str) and isinstance(entry["planner"], str)
                  and isinstance(entry.get("args", []), list)):
                planner, name, planner_args = entry["planner"], entry["name"], [str(a) for a in entry.get("args", [])]
            else:
                raise SweepError(f"planner {entry!r}: expected a name or {{name: LABEL, planner: P, args: [...]}}")
            for setting in sweep["settings"]:
                if not isinstance(setting, dict) or set(setting) - {"label", "args"} or "label" not in setting:
                    raise SweepError(f"setting {setting!r}: expected {{label: L, args: [...]}}")
                for seed in sweep["seeds"]:
                    identity = {"problem": problem, "planner": name, "setting": setting["label"], "seed": seed}
                    key = hashlib.sha1(json.dumps(identity, sort_keys=True).encode()).hexdigest()[:16]
                    args = (problem_args + ["--planner", planner, "--seed", str(seed), "--threads", "1",
                                            "--time-limit", str(sweep["time_limit_s"]), "--quiet"]
                            + planner_args + [str(a) for a in setting.get("args", [])])
                    runs.append({"id": key, "identity": identity, "args": args})
    return runs


def git(*args):
    try:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def machine():
    """The machine in words: OS and architecture, CPU model, cores, memory."""
    cpu = memory = ""
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), "")
        with open("/proc/meminfo") as f:
            kb = next((int(line.split()[1]) for line in f if line.startswith("MemTotal:")), 0)
            memory = f"{kb / 1024 / 1024:.0f} GiB" if kb else ""
    except (OSError, ValueError):
        pass
    parts = [f"{platform.system()} {platform.machine()}", cpu, f"{os.cpu_count()} cores", memory]
    return ", ".join(p for p in parts if p)


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def provenance(binary):
    """Where a record comes from: the commit (git rev-parse HEAD, `dirty` when tracked files differ from it),
    the machine and the binary's SHA-256. Added to every record's `run`."""
    commit = git("rev-parse", "HEAD")
    return {"commit": commit or None,
            "dirty": bool(git("status", "--porcelain", "--untracked-files=no")) if commit else None,
            "machine": machine(),
            "binary_sha256": sha256(binary) if os.path.isfile(binary) else None}


def done_ids(records_path):
    """Ids of the runs recorded in records_path. A line cut short by a crash of the runner itself is dropped
    from the file (rewritten atomically), so that the records stay valid JSONL; that run is redone."""
    ids, kept, cut = set(), [], False
    if os.path.exists(records_path):
        with open(records_path) as f:
            for line in f:
                if not line.strip():
                    continue
                try:
                    ids.add(json.loads(line)["run"]["id"])
                    kept.append(line if line.endswith("\n") else line + "\n")
                except (ValueError, KeyError, TypeError):
                    cut = True
    if cut:
        tmp = records_path + ".tmp"
        with open(tmp, "w") as f:
            f.writelines(kept)
        os.replace(tmp, records_path)
    return ids


def execute(run, binary, out_dir, time_limit_s, memory_limit_mb, origin):
    record_path = os.path.join(out_dir, "runs", run["id"] + ".json")
    limit = memory_limit_mb * 1024 * 1024

    def limits():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    started = time.monotonic()
    try:
        proc = subprocess.run([binary, "plan"] + run["args"] + ["-o", record_path], cwd=ROOT, preexec_fn=limits,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=time_limit_s + 30)
        code, err = proc.returncode, proc.stderr.decode(errors="replace")[-2000:]
    except subprocess.TimeoutExpired:
        code, err = "killed", f"killed after {time_limit_s + 30} s"
    except OSError as e:  # the binary itself cannot start (missing, or being rebuilt): not this run's fault
        raise SweepError(f"cannot start {binary}: {e}")
    wall = time.monotonic() - started
    record = None
    if code in (0, 1) and os.path.exists(record_path):
        with open(record_path) as f:
            record = json.load(f)
    if record is None:  # crashed, out of memory, hung, or bad input: the run is recorded, the sweep goes on
        record = {"format": "anthroplan-result/1", "planner": run["identity"]["planner"], "status": "crashed",
                  "failure": {"group": -1, "reason": f"exit {code}: {err.strip()}"}}
    record["run"] = dict(run["identity"], id=run["id"], wall_s=wall, **origin)
    return record


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sweep")
    ap.add_argument("--out", help="output directory (default out/experiments/NAME)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--anthroplan", default=os.path.join(ROOT, "build", "anthroplan"))
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args()
    # Runs start in the repository root: paths given relative to here must not change meaning there.
    a.anthroplan = os.path.abspath(a.anthroplan)
    if a.out:
        a.out = os.path.abspath(a.out)
    try:
        sweep = load_sweep(a.sweep)
        runs = expand_runs(sweep, os.path.dirname(a.anthroplan))
    except SweepError as e:
        print(f"run_sweep: {e}", file=sys.stderr)
        return 2
    out_dir = a.out or os.path.join(ROOT, "out", "experiments", sweep["name"])
    os.makedirs(os.path.join(out_dir, "runs"), exist_ok=True)
    records_path = os.path.join(out_dir, "records.jsonl")
    finished = done_ids(records_path)
    todo = [r for r in runs if r["id"] not in finished]
    show = sys.stderr.isatty() and not a.quiet
    lock = threading.Lock()
    started = time.monotonic()
    count = 0
    if not a.quiet:
        print(f"{sweep['name']}: {len(runs)} runs, {len(runs) - len(todo)} already recorded, {len(todo)} to go "
              f"on {a.jobs} processes", file=sys.stderr)
    with open(records_path, "a") as records, concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        origin = provenance(a.anthroplan)
        futures = [pool.submit(execute, r, a.anthroplan, out_dir, sweep["time_limit_s"], sweep["memory_limit_mb"], origin)
                   for r in todo]
        try:
            for f in concurrent.futures.as_completed(futures):
                try:
                    record = f.result()
                except SweepError as e:
                    for g in futures:
                        g.cancel()
                    print(f"\nrun_sweep: {e}; the runs recorded so far are kept: rerun to resume", file=sys.stderr)
                    return 2
                with lock:
                    records.write(json.dumps(record, sort_keys=True) + "\n")
                    records.flush()
                    count += 1
                    if show:
                        elapsed = time.monotonic() - started
                        eta = elapsed / count * (len(todo) - count)
                        print(f"\r  {count}/{len(todo)} runs, {elapsed:.0f} s, about {eta:.0f} s to go   ",
                              end="", file=sys.stderr, flush=True)
        except KeyboardInterrupt:
            for f in futures:
                f.cancel()
            print("\ninterrupted: rerun the same command to resume", file=sys.stderr)
            return 130
    if show:
        print(file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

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
import math
import os
import platform
import resource
import subprocess
import sys
import threading
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The OMPL planners `anthroplan plan --planner ompl:NAME` takes (its --help lists them; the sweep test checks).
OMPL_PLANNERS = ("RRTConnect", "PRM", "LazyPRM", "KPIECE1", "BiTRRT", "RRTstar", "QRRT")
KNOWN_KEYS = {"format", "name", "time_limit_s", "memory_limit_mb", "problems", "planners", "settings", "seeds"}


class SweepError(Exception):
    pass


class UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader, but a key given twice in a mapping is an error (PyYAML keeps the last)."""


def _unique_mapping(loader, node, deep=False):
    seen = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if isinstance(key, (str, int, float, bool)) and key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r} (the first at line {seen[key] + 1})", key_node.start_mark)
        if isinstance(key, (str, int, float, bool)):
            seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _unique_mapping)


def _number(value, positive=True):
    """Whether `value` is a real number (not a bool, not NaN or infinite), and positive if asked."""
    return (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
            and (value > 0 or not positive))


def load_sweep(path):
    try:
        with open(path, encoding="utf-8") as f:
            sweep = yaml.load(f, Loader=UniqueKeyLoader)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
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
    if not isinstance(sweep["name"], str) or not sweep["name"].strip():
        raise SweepError(f"{path}: name: expected a string")
    for key in ("problems", "planners"):
        if not isinstance(sweep[key], list) or not sweep[key]:
            raise SweepError(f"{path}: {key}: expected a non-empty list")
    if (not isinstance(sweep["seeds"], list) or not sweep["seeds"]
            or not all(isinstance(s, int) and not isinstance(s, bool) and 0 <= s < 2**63 for s in sweep["seeds"])):
        raise SweepError(f"{path}: seeds: expected a non-empty list of non-negative integers")
    if len(set(sweep["seeds"])) != len(sweep["seeds"]):
        raise SweepError(f"{path}: seeds: a seed listed twice")
    sweep.setdefault("time_limit_s", 10)
    sweep.setdefault("memory_limit_mb", 4000)
    sweep.setdefault("settings", [{"label": "default", "args": []}])
    if not _number(sweep["time_limit_s"]) or sweep["time_limit_s"] > 86400:
        raise SweepError(f"{path}: time_limit_s: expected a number of seconds in (0, 86400], got {sweep['time_limit_s']!r}")
    if (not isinstance(sweep["memory_limit_mb"], int) or isinstance(sweep["memory_limit_mb"], bool)
            or not 256 <= sweep["memory_limit_mb"] <= 1 << 22):
        raise SweepError(f"{path}: memory_limit_mb: expected a whole number of MB in 256..4194304, got "
                         f"{sweep['memory_limit_mb']!r}")
    if not isinstance(sweep["settings"], list) or not sweep["settings"]:
        raise SweepError(f"{path}: settings: expected a non-empty list of {{label: L, args: [...]}}")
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
        if isinstance(p, dict) and "generated" in p and not isinstance(p["generated"], str):
            raise SweepError(f"problem {p!r}: {{generated: DIR}}, DIR a path")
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
            first = p.get("first", 1)
            if not isinstance(p["mbm"], str) or not isinstance(first, int) or isinstance(first, bool) or first < 1:
                raise SweepError(f"problem {p!r}: expected {{mbm: SET, first: N}}, SET a name and N at least 1")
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
            if isinstance(entry, str) and entry:
                planner, name, planner_args = entry, entry, []
            elif (isinstance(entry, dict) and {"name", "planner"} <= set(entry) <= {"name", "planner", "args"}
                  and isinstance(entry["name"], str) and isinstance(entry["planner"], str)
                  and isinstance(entry.get("args", []), list)):
                planner, name, planner_args = entry["planner"], entry["name"], [str(a) for a in entry.get("args", [])]
            else:
                raise SweepError(f"planner {entry!r}: expected a name or {{name: LABEL, planner: P, args: [...]}}")
            if planner != "cgroups" and not (planner.startswith("ompl:") and planner[5:] in OMPL_PLANNERS):
                raise SweepError(f"planner {entry!r}: unknown planner {planner!r} (expected cgroups or ompl:NAME, "
                                 f"NAME one of {', '.join(OMPL_PLANNERS)})")
            for setting in sweep["settings"]:
                if (not isinstance(setting, dict) or set(setting) - {"label", "args"} or "label" not in setting
                        or not isinstance(setting["label"], str) or not setting["label"]
                        or not isinstance(setting.get("args", []), list)
                        or not all(isinstance(a, (str, int, float)) and not isinstance(a, bool)
                                   for a in setting.get("args", []))):
                    raise SweepError(f"setting {setting!r}: expected {{label: L, args: [...]}} (args a list of "
                                     f"strings and numbers)")
                for seed in sweep["seeds"]:
                    identity = {"problem": problem, "planner": name, "setting": setting["label"], "seed": seed}
                    key = hashlib.sha1(json.dumps(identity, sort_keys=True).encode()).hexdigest()[:16]
                    args = (problem_args + ["--planner", planner, "--seed", str(seed), "--threads", "1",
                                            "--time-limit", str(sweep["time_limit_s"]), "--quiet"]
                            + planner_args + [str(a) for a in setting.get("args", [])])
                    runs.append({"id": key, "identity": identity, "args": args})
    # Each run one identity: two alike would write the same record (a planner, a problem or a setting label
    # listed twice).
    seen = {}
    for r in runs:
        if r["id"] in seen:
            raise SweepError(f"run {r['identity']} listed twice (a problem, planner name or setting label repeats)")
        seen[r["id"]] = r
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


def refused(record):
    """Whether anthroplan refused the run as bad input (exit 2): recorded as crashed, redone when resumed."""
    return (record.get("status") == "crashed" and isinstance(record.get("failure"), dict)
            and str(record["failure"].get("reason", "")).startswith("exit 2:"))


def done_ids(records_path):
    """Ids of the runs recorded in records_path. A line cut short by a crash of the runner itself is dropped
    from the file (rewritten atomically), so that the records stay valid JSONL; that run is redone. So is a
    run anthroplan refused as bad input: a sweep file mended under the same labels runs it anew."""
    ids, kept, cut = set(), [], False
    if os.path.exists(records_path):
        with open(records_path) as f:
            for line in f:
                if not line.strip():
                    continue
                try:
                    record = json.loads(line)
                    if refused(record):
                        cut = True
                        continue
                    ids.add(record["run"]["id"])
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
        # Its first lines: anthroplan's message comes first (a usage text may follow it).
        code, err = proc.returncode, proc.stderr.decode(errors="replace")[:2000]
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
        if a.jobs < 1:
            raise SweepError(f"--jobs: expected at least 1, not {a.jobs}")
        if a.out and os.path.exists(a.out) and not os.path.isdir(a.out):
            raise SweepError(f"--out {a.out}: exists and is not a directory")
        if not (os.path.isfile(a.anthroplan) and os.access(a.anthroplan, os.X_OK)):
            raise SweepError(f"--anthroplan: cannot start {a.anthroplan}: no such executable (build first, or name the binary)")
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
    bad_input = []  # runs whose arguments or inputs anthroplan refused (exit 2): recorded as crashed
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
                if refused(record):
                    bad_input.append(record)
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
    if bad_input:
        first = bad_input[0]
        message = first["failure"]["reason"][len("exit 2:"):].strip().splitlines()
        print(f"run_sweep: {len(bad_input)} runs had bad input (anthroplan plan exit 2), recorded as crashed (and "
              f"run again when the sweep resumes); the first, {first['run']['problem']} {first['run']['planner']} "
              f"[{first['run']['setting']}]: {message[0] if message else 'no message'}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

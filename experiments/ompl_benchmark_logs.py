#!/usr/bin/python3
"""Writes a sweep's records as OMPL benchmark logs, one per problem and setting, for Planner Arena.

Usage: ompl_benchmark_logs.py RECORDS.jsonl [RECORDS.jsonl ...] -o DIR [--sweep SWEEP.yaml]
                              [--time-limit S] [--memory-limit-mb MB] [--hostname H] [--date "YYYY-MM-DD HH:MM:SS"]

Each log is in the text format that OMPL 1.5's Benchmark::saveResultsToStream writes and its
scripts/ompl_benchmark_statistics.py reads into a Planner Arena database (`ompl_benchmark_statistics.py
DIR/*.log -d results.db`): the "OMPL version" line, "Experiment NAME", two experiment properties (problem,
setting), the host, the date, the setup text and the CPU information between <<<| and |>>>, the random seed,
the time and memory limits, the runs per planner, the total time, the `status` enum with OMPL 1.5.2's own
descriptions (PlannerStatus::asString, values 0-8), and then every planner -- ours (`cgroups` as
geometric_cgroups) and OMPL's (`ompl:RRTConnect` as geometric_RRTConnect) alike -- with its common properties
(the settings its runs share), its run properties ("NAME TYPE" lines, sorted), one line per run (sorted by
seed) of values each followed by "; " (empty where a run lacks the value), and "." (no progress properties).

Run properties, from the result record (FORMATS.md):
    time REAL                  times_s.total, the whole time (s): planning, smoothing, certifying, as in the
                               table (a crashed run: the runner's wall time)
    status ENUM                solved 6 (Exact solution), timeout 4, start_in_collision 1 (Invalid start),
                               goal_in_collision 2 (Invalid goal), no_path 8 (ABORT, which OMPL 1.5.2
                               describes as "Unknown status"), crashed 7 (Crash)
    solved BOOLEAN             1 iff solved and certified (as the table and the success plot count it)
    correct solution BOOLEAN   metrics.certified; solution length REAL (length_rad), solution clearance REAL
                               (min_clearance_m), solution smoothness REAL (metrics.smoothness, ours: squared
                               second differences), solution segments INTEGER: for solved runs only
    cspace time, search time, simplification time (smoothing), certification time REAL; collision checks
    INTEGER; seed INTEGER; wall time REAL (the process, s)
Numbers are written with 15 significant digits (OMPL writes 6; the reader takes either).

The time limit is --time-limit, else the sweep's time_limit_s (--sweep), else the records' largest
settings.time_limit_s; the memory limit --memory-limit-mb, else the sweep's memory_limit_mb, else 0 (not
known). The records do not say where or when the runs ran: the host (--hostname) and the CPU information are
those of the machine that writes the logs, the date (--date) is the newest records file's modification time.

DIR is replaced as a whole (it may hold only *.log files): the logs are written to a new folder beside it that
then takes its place. Exit 0 written, 2 bad input (a malformed record is named by file and line).
"""
import argparse
import collections
import math
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "analysis"))
from records import RecordError, is_number, load_records, succeeded, time_limit  # noqa: E402

OMPL_VERSION = "1.5.2"  # the Benchmark format written here is that of OMPL 1.5 (Debian bookworm: 1.5.2)
# PlannerStatus::StatusType 0..TYPE_COUNT-1 as OMPL 1.5.2's asString describes them (ABORT, 8, has no case of
# its own there). Kept verbatim so that our logs and OMPL's own agree in one database.
STATUS_DESCRIPTIONS = ["Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout",
                       "Approximate solution", "Exact solution", "Crash", "Unknown status"]
STATUS_VALUE = {"start_in_collision": 1, "goal_in_collision": 2, "timeout": 4, "solved": 6, "crashed": 7,
                "no_path": 8}


def real(value, where, key):
    """A REAL value as text: "" for a missing or non-finite value (the reader stores NULL)."""
    if value is None:
        return ""
    if not is_number(value):
        raise RecordError(f"{where}: {key}: expected a number, got {value!r}")
    return format(float(value), ".15g") if math.isfinite(value) else ""


def integer(value, where, key):
    if value is None:
        return ""
    if not isinstance(value, int) or isinstance(value, bool):
        raise RecordError(f"{where}: {key}: expected an integer, got {value!r}")
    return str(value)


def run_properties(where, r):
    """The OMPL run properties ("NAME TYPE" -> value text) of one record; absent values are left out."""
    times = r.get("times_s") or {}
    metrics = r.get("metrics") or {}
    counts = r.get("counts") or {}
    run = r["run"]
    props = {
        "time REAL": real(times["total"] if "total" in times else run.get("wall_s"), where, "times_s.total"),
        "status ENUM": str(STATUS_VALUE[r["status"]]),
        "solved BOOLEAN": "1" if succeeded(r) else "0",
        "seed INTEGER": str(run["seed"]),
        "wall time REAL": real(run.get("wall_s"), where, "run.wall_s"),
        "cspace time REAL": real(times.get("cspace"), where, "times_s.cspace"),
        "search time REAL": real(times.get("search"), where, "times_s.search"),
        "simplification time REAL": real(times.get("smoothing"), where, "times_s.smoothing"),
        "certification time REAL": real(times.get("certify"), where, "times_s.certify"),
        "collision checks INTEGER": integer(counts.get("collision_checks"), where, "counts.collision_checks"),
    }
    if r["status"] == "solved":
        points = (r.get("joint_trajectory") or {}).get("points")
        props.update({
            "correct solution BOOLEAN": "1" if metrics["certified"] else "0",
            "solution length REAL": real(metrics.get("length_rad"), where, "metrics.length_rad"),
            "solution clearance REAL": real(metrics.get("min_clearance_m"), where, "metrics.min_clearance_m"),
            "solution smoothness REAL": real(metrics.get("smoothness"), where, "metrics.smoothness"),
            "solution segments INTEGER": str(len(points) - 1) if isinstance(points, list) and points else "",
        })
    return {k: v for k, v in props.items() if v != ""}


def setting_text(value):
    """A settings value on one line: lists comma-separated, booleans 0/1 as OMPL prints its parameters."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, list):
        return ",".join(setting_text(v) for v in value)
    return " ".join(str(value).split())


def flatten(settings, prefix=""):
    out = {}
    for key, value in settings.items():
        if isinstance(value, dict):
            out.update(flatten(value, f"{prefix}{key}."))
        else:
            out[prefix + key] = setting_text(value)
    return out


def common_properties(records, label):
    """The settings every (non-crashed) run of one planner shares, as "name = value" entries, and the label."""
    flat = [flatten(r["settings"]) for _, r in records if isinstance(r.get("settings"), dict)]
    common = dict(flat[0]) if flat else {}
    for f in flat[1:]:
        common = {k: v for k, v in common.items() if f.get(k) == v}
    common["sweep_setting"] = label
    return common


def planner_name(planner):
    """OMPL's Benchmark names a planner geometric_NAME: ompl:RRTConnect -> geometric_RRTConnect."""
    return "geometric_" + re.sub(r"\s+", "_", planner[len("ompl:"):] if planner.startswith("ompl:") else planner)


def one_word(text):
    return re.sub(r"\s+", "_", text.strip()) or "NO_NAME"


def cpu_info():
    """lscpu's report (what OMPL's machine::getCPUInfo gives) and the memory, of the machine writing the logs."""
    lines = ["(the machine that wrote these logs; the records do not say where the runs ran)"]
    try:
        lines.append(subprocess.run(["lscpu"], capture_output=True, text=True, timeout=10).stdout.rstrip())
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        with open("/proc/meminfo") as f:
            lines += [line.rstrip() for line in f if line.startswith("MemTotal")]
    except OSError:
        pass
    return "\n".join(lines)


def log_text(experiment, problem, setting, by_planner, header):
    """One log: header (dict of the experiment-wide values) and {planner: [(where, record)]}."""
    rs = [r for recs in by_planner.values() for _, r in recs]
    seeds = sorted({r["run"]["seed"] for r in rs})
    problem_files = sorted({r["problem"] for r in rs if isinstance(r.get("problem"), str)})
    setup = ["anthroplan sweep records, written as an OMPL benchmark log by experiments/ompl_benchmark_logs.py",
             f"records: {', '.join(header['records'])}"]
    if header["sweep"]:
        setup.append(f"sweep: {header['sweep']}")
    setup += [f"problem: {problem}" + (f" ({', '.join(problem_files)})" if problem_files else ""),
              f"setting: {setting}",
              f"planners: {', '.join(by_planner)}",
              f"seeds: {', '.join(map(str, seeds))}",
              "Each run is one `anthroplan plan` process on one thread with its own seed (run property seed); every",
              "planner uses the same figure, collision world and certificate. time is the whole time (planning,",
              "smoothing, certifying); solved means solved and certified."]
    # A line of the setup or CPU text that began with |>>> would end the block early for the reader.
    setup_text = "".join(line.replace("|>>>", "| >>>") + "\n" for line in setup)
    cpu_text = "".join(line.replace("|>>>", "| >>>") + "\n" for line in header["cpuinfo"].split("\n"))
    runs_per_planner = max(len(recs) for recs in by_planner.values())
    total = sum(r["run"]["wall_s"] for r in rs if is_number(r["run"].get("wall_s")))
    out = [f"OMPL version {OMPL_VERSION}",
           f"Experiment {one_word(experiment)}",
           "2 experiment properties",
           f"problem VARCHAR(512) = {' '.join(problem.split())}",
           f"setting VARCHAR(512) = {' '.join(setting.split())}",
           f"Running on {one_word(header['hostname'])}",
           f"Starting at {header['date']}",
           "<<<|", setup_text + "|>>>",
           "<<<|", cpu_text + "|>>>",
           f"{seeds[0]} is the random seed",
           f"{header['time_limit']:g} seconds per run",
           f"{header['memory_limit']:g} MB per run",
           f"{runs_per_planner} runs per planner",
           f"{total:g} seconds spent to collect the data",
           "1 enum type",
           "|".join(["status"] + STATUS_DESCRIPTIONS),
           f"{len(by_planner)} planners"]
    for planner, recs in by_planner.items():
        recs = sorted(recs, key=lambda wr: wr[1]["run"]["seed"])
        runs = [run_properties(where, r) for where, r in recs]
        common = common_properties(recs, setting)
        names = sorted({name for run in runs for name in run})
        out.append(planner_name(planner))
        out.append(f"{len(common)} common properties")
        out += [f"{k} = {common[k]}" for k in sorted(common)]
        out.append(f"{len(names)} properties for each run")
        out += names
        out.append(f"{len(runs)} runs")
        out += ["".join(run.get(name, "") + "; " for name in names) for run in runs]
        out.append(".")
    return "\n".join(out) + "\n"


def file_name(problem, setting):
    safe = lambda s: re.sub(r"[^A-Za-z0-9_.-]", "_", s)  # noqa: E731
    return f"{safe(problem)}.{safe(setting)}.log"


def build_logs(records, header):
    """{file name: log text}, one per (problem, setting) of the records."""
    groups = collections.defaultdict(lambda: collections.defaultdict(list))
    for where, r in records:
        run = r["run"]
        groups[(run["problem"], run["setting"])][run["planner"]].append((where, r))
    logs, sources = {}, {}
    for (problem, setting), by_planner in sorted(groups.items()):
        planners = sorted(by_planner, key=lambda p: (p.startswith("ompl:"), p))
        names = {}
        for p in planners:
            if planner_name(p) in names:
                raise RecordError(f"planners {names[planner_name(p)]!r} and {p!r} would both be {planner_name(p)}")
            names[planner_name(p)] = p
        name = file_name(problem, setting)
        if name in logs:
            raise RecordError(f"problems/settings {sources[name]} and {(problem, setting)} would both go to {name}")
        sources[name] = (problem, setting)
        experiment = ":".join(([header["sweep_name"]] if header["sweep_name"] else []) + [problem, setting])
        logs[name] = log_text(experiment, problem, setting, {p: by_planner[p] for p in planners}, header)
    return logs


def replace_dir(out_dir, files):
    """Writes {name: text} into a new folder beside out_dir, then puts it in out_dir's place."""
    out_dir = os.path.abspath(out_dir)
    if os.path.lexists(out_dir):
        if not os.path.isdir(out_dir) or os.path.islink(out_dir):
            raise RecordError(f"{out_dir}: exists and is not a folder")
        others = sorted(f for f in os.listdir(out_dir) if not f.endswith(".log"))
        if others:
            raise RecordError(f"{out_dir}: holds {', '.join(others[:3])}, not only *.log: not replacing it")
    parent = os.path.dirname(out_dir)
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(dir=parent, prefix=f".{os.path.basename(out_dir)}.")
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)
        for name, text in files.items():
            with open(os.path.join(tmp, name), "w") as f:
                f.write(text)
        if os.path.exists(out_dir):
            old = tmp + ".old"
            os.rename(out_dir, old)
            os.rename(tmp, out_dir)
            shutil.rmtree(old)
        else:
            os.rename(tmp, out_dir)
    finally:
        if os.path.exists(tmp):
            shutil.rmtree(tmp)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("records", nargs="+", help="records.jsonl of a sweep (run_sweep.py)")
    ap.add_argument("-o", "--out", required=True, help="folder for the logs (replaced)")
    ap.add_argument("--sweep", help="the sweep file: its name, time and memory limits")
    ap.add_argument("--time-limit", type=float, help="seconds per run (default: the sweep's, else the records')")
    ap.add_argument("--memory-limit-mb", type=float, help="MB per run (default: the sweep's, else 0)")
    ap.add_argument("--hostname", default=socket.gethostname())
    ap.add_argument("--date", help='"YYYY-MM-DD HH:MM:SS" (default: the newest records file\'s modification time)')
    a = ap.parse_args(argv)
    try:
        sweep = None
        if a.sweep:
            from run_sweep import SweepError, load_sweep
            try:
                sweep = load_sweep(a.sweep)
            except SweepError as e:
                raise RecordError(str(e))
        records = load_records(a.records)
        if not records:
            raise RecordError(f"no records in {', '.join(a.records)}")
        limit = a.time_limit if a.time_limit is not None else \
            (sweep["time_limit_s"] if sweep else time_limit(records))
        if limit is None:
            raise RecordError("no time limit in the records: give --time-limit or --sweep")
        memory = a.memory_limit_mb if a.memory_limit_mb is not None else (sweep["memory_limit_mb"] if sweep else 0)
        if a.date:
            try:
                time.strptime(a.date, "%Y-%m-%d %H:%M:%S")
            except ValueError:
                raise RecordError(f"--date: expected YYYY-MM-DD HH:MM:SS, got {a.date!r}")
        date = a.date or time.strftime("%Y-%m-%d %H:%M:%S",
                                       time.localtime(max(os.path.getmtime(p) for p in a.records)))
        header = {"records": [os.path.abspath(p) for p in a.records], "sweep": a.sweep,
                  "sweep_name": sweep["name"] if sweep else None, "hostname": a.hostname, "date": date,
                  "cpuinfo": cpu_info(), "time_limit": float(limit), "memory_limit": float(memory)}
        replace_dir(a.out, build_logs(records, header))
    except RecordError as e:
        print(f"ompl_benchmark_logs: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"ompl_benchmark_logs: {e.filename or a.out}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

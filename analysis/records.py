"""Reads the sweep runner's result records (experiments/run_sweep.py: records.jsonl), strictly.

Shared by the analysis and export scripts so that they agree on what a record is and what counts as a success.
A line of records.jsonl is one result record (FORMATS.md) with the run's identity under `run`
({problem, planner, setting, seed, ...}). A run the runner recorded as crashed has no times, metrics or settings.

    load_records(paths) -> [(where, record)], where = "FILE:LINE"; raises RecordError("FILE:LINE: what") on a
                           line that is not a JSON object, lacks the identity or a field the scripts rely on,
                           has an unknown status or format, a time or metric that is not a finite number, or
                           repeats a run (same problem, planner, setting, seed); on a file that is empty, not
                           UTF-8 or not readable. Files ending in .gz are read through gzip.
    succeeded(record)   -> True iff status is "solved" and metrics.certified is true
    time_to_solution(record) -> times_s.total (s, the whole time: planning, smoothing, certifying)
    time_limit(records) -> the largest settings.time_limit_s (s) of the records, or None
    local_problem(named) -> the problem file a record names, in this checkout (None when not found)
"""
import gzip
import json
import math
import numbers
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# FORMATS.md's statuses, and the runner's "crashed" (a process that crashed, ran out of memory or hung).
STATUSES = ("solved", "no_path", "start_in_collision", "goal_in_collision", "timeout", "crashed")


class RecordError(Exception):
    """A malformed record or an unreadable file; the message starts with FILE:LINE (or FILE)."""


def is_number(v):
    """A real, finite number (not a bool, not NaN or infinite)."""
    return isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)


def _check(record, where):
    if not isinstance(record, dict):
        raise RecordError(f"{where}: expected a JSON object (a result record), got {type(record).__name__}")
    run = record.get("run")
    if not isinstance(run, dict):
        raise RecordError(f"{where}: missing key 'run' (the run's identity: problem, planner, setting, seed)")
    for key, kind in (("problem", str), ("planner", str), ("setting", str), ("seed", int)):
        if key not in run:
            raise RecordError(f"{where}: missing key 'run.{key}'")
        if not isinstance(run[key], kind) or isinstance(run[key], bool):
            raise RecordError(f"{where}: run.{key}: expected {kind.__name__}, got {run[key]!r}")
    if record.get("format") != "anthroplan-result/1":
        raise RecordError(f"{where}: format: expected anthroplan-result/1, got {record.get('format')!r}")
    status = record.get("status")
    if status not in STATUSES:
        raise RecordError(f"{where}: status: expected one of {', '.join(STATUSES)}, got {status!r}")
    times = record.get("times_s")
    if times is not None and (not isinstance(times, dict) or not is_number(times.get("total")) or times["total"] < 0):
        raise RecordError(f"{where}: times_s.total: expected a number of seconds >= 0, got {times!r}")
    metrics = record.get("metrics")
    if metrics is not None and not isinstance(metrics, dict):
        raise RecordError(f"{where}: metrics: expected an object, got {metrics!r}")
    if status == "solved":
        if metrics is None or not isinstance(metrics.get("certified"), bool):
            raise RecordError(f"{where}: metrics.certified: expected true or false for a solved run")
        if times is None:
            raise RecordError(f"{where}: missing key 'times_s' for a solved run")
        for key in ("length_rad", "min_clearance_m", "smoothness"):  # absent or null: not measured (slim archives)
            if metrics.get(key) is not None and not is_number(metrics[key]):
                raise RecordError(f"{where}: metrics.{key}: expected a number, got {metrics[key]!r}")


def load_records(paths, unique=True):
    """All records of the files, in order, as (where, record). Blank lines are skipped. With `unique`, a run
    recorded twice is an error (a table or a plot would count it twice)."""
    out, seen = [], {}
    for path in paths:
        try:
            f = gzip.open(path, "rt", encoding="utf-8") if path.endswith(".gz") else open(path, encoding="utf-8")
            lines = f.read().splitlines()
            f.close()
        except (OSError, EOFError, UnicodeDecodeError) as e:
            raise RecordError(f"{path}: {getattr(e, 'strerror', None) or e}")
        if not any(line.strip() for line in lines):
            raise RecordError(f"{path}: no records (an empty file)")
        for n, line in enumerate(lines, 1):
            if not line.strip():
                continue
            where = f"{path}:{n}"
            try:
                record = json.loads(line)
            except ValueError as e:
                raise RecordError(f"{where}: not JSON ({e})")
            _check(record, where)
            run = record["run"]
            identity = (run["problem"], run["planner"], run["setting"], run["seed"])
            if unique and identity in seen:
                raise RecordError(f"{where}: run {identity} is recorded twice (first at {seen[identity]})")
            seen[identity] = where
            out.append((where, record))
    return out


def succeeded(record):
    return record["status"] == "solved" and record["metrics"]["certified"] is True


def time_to_solution(record):
    return record["times_s"]["total"]


def time_limit(records):
    """The largest settings.time_limit_s (s) of the records, or None where no record states one."""
    limits = [r["settings"]["time_limit_s"] for _, r in records
              if isinstance(r.get("settings"), dict) and is_number(r["settings"].get("time_limit_s"))]
    return max(limits) if limits else None


def local_problem(named):
    """The file a record's `problem` names, looked up as given, then from the repository root, then, for a path
    into another checkout's data/ (records made elsewhere), in this checkout's data/. None when none exists."""
    candidates = [named, os.path.join(ROOT, named)]
    if "/data/" in named:
        candidates.append(os.path.join(ROOT, "data", named.split("/data/", 1)[1]))
    return next((c for c in candidates if os.path.isfile(c)), None)

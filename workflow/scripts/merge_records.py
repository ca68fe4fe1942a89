#!/usr/bin/python3
"""Concatenates the records of a sweep's shards (each a run_sweep.py records.jsonl) into one records.jsonl.

Usage: merge_records.py SHARD_RECORDS.jsonl [...] -o RECORDS.jsonl

Keeps, in order, every line that is a record with a run id. A line that is not -- cut short when the runner
itself was killed while writing it -- is left out with a warning naming file and line: the runner does not
count such a line as done and ran that run again, so its record is further on. A run id twice is an error.
Writes to a temporary file beside RECORDS.jsonl, then renames it. Exit 0 written, 2 bad input.
"""
import argparse
import json
import os
import sys
import tempfile


def merge(paths):
    """The kept lines, in order; raises ValueError naming file:line on a repeated run id."""
    lines, seen = [], {}
    for path in paths:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    run_id = json.loads(line)["run"]["id"]
                except (ValueError, KeyError, TypeError):
                    print(f"merge_records: {path}:{n}: left out, not a whole record (the runner redid that run)",
                          file=sys.stderr)
                    continue
                if run_id in seen:
                    raise ValueError(f"{path}:{n}: run {run_id} is recorded twice (first at {seen[run_id]})")
                seen[run_id] = f"{path}:{n}"
                lines.append(line.rstrip("\n") + "\n")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("records", nargs="+")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    try:
        lines = merge(a.records)
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(a.output)), prefix=".merge_records.")
        try:
            with os.fdopen(fd, "w") as f:
                f.writelines(lines)
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
            os.replace(tmp, a.output)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
    except ValueError as e:
        print(f"merge_records: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"merge_records: {e.filename}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

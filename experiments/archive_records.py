#!/usr/bin/python3
"""Keeps a profile's ablation records in the repository, and puts them back where the paper is built from.

Usage: archive_records.py archive PROFILE [--records-root out/ablations] [--archive-root results/ablations]
       archive_records.py restore PROFILE [--records-root out/ablations] [--archive-root results/ablations]
                                  [--if-missing]

archive: out/ablations/PROFILE/NAME/{records.jsonl, provenance.jsonl} -> results/ablations/PROFILE/NAME/
{records.jsonl.gz, provenance.jsonl}, for every NAME with records. An archived record is the record less its
trajectories, which are 97% of it and which no table or figure reads: the points of `joint_trajectory` (its
joint names stay) and the groups' `path`s go, except the base group's path (the linkage table compares base
paths) and the whole records of the baselines sweep's runs on the filmstrip problems (the paper draws those:
analysis/paper_artifacts.py FILMSTRIPS). Records keep their order; the gzip stream has no time stamp, so the
same records give the same bytes.

restore: the reverse, into out/ablations/PROFILE/NAME/ (records.jsonl and provenance.jsonl, and runs/ID.json,
the result record the run wrote, for each record archived whole: the record less its `run`); the runner then
finds every archived run recorded and runs none of them again. With --if-missing, a sweep that already has
records.jsonl is left alone, and a profile without an archive is not an error (what `make paper` runs);
without it, existing records are an error (exit 2), so that nothing is overwritten.
Exit 0, or 2 with a message naming the file.
"""
import argparse
import gzip
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "analysis"))
from paper_artifacts import FILMSTRIPS  # noqa: E402

FILMSTRIP_PROBLEMS = {problem for problem, _ in FILMSTRIPS}


def slim(record, sweep):
    """The record as archived (a copy)."""
    if sweep == "baselines" and record.get("run", {}).get("problem") in FILMSTRIP_PROBLEMS:
        return record
    out = dict(record)
    if isinstance(record.get("joint_trajectory"), dict):
        out["joint_trajectory"] = {k: v for k, v in record["joint_trajectory"].items() if k != "points"}
    groups = []
    for i, g in enumerate(record.get("groups") or []):
        g = dict(g)
        if not (i == 0 and g.get("branch") == "base"):
            g.pop("path", None)
        groups.append(g)
    if "groups" in record:
        out["groups"] = groups
    return out


def archive(profile, records_root, archive_root):
    base = os.path.join(records_root, profile)
    names = sorted(n for n in os.listdir(base) if os.path.isfile(os.path.join(base, n, "records.jsonl"))) \
        if os.path.isdir(base) else []
    if not names:
        print(f"archive_records: no records under {base}", file=sys.stderr)
        return 2
    for name in names:
        src = os.path.join(base, name)
        dst = os.path.join(archive_root, profile, name)
        os.makedirs(dst, exist_ok=True)
        lines = []
        with open(os.path.join(src, "records.jsonl")) as f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    record = json.loads(line)
                except ValueError as e:
                    print(f"archive_records: {src}/records.jsonl:{n}: not JSON ({e})", file=sys.stderr)
                    return 2
                lines.append(json.dumps(slim(record, name), sort_keys=True))
        tmp = os.path.join(dst, "records.jsonl.gz.tmp")
        with open(tmp, "wb") as raw, gzip.GzipFile(filename="records.jsonl", mode="wb", fileobj=raw, mtime=0) as z:
            z.write(("\n".join(lines) + "\n").encode())
        os.replace(tmp, os.path.join(dst, "records.jsonl.gz"))
        provenance = os.path.join(src, "provenance.jsonl")
        if os.path.exists(provenance):
            with open(provenance) as f, open(os.path.join(dst, "provenance.jsonl"), "w") as g:
                g.write(f.read())
        print(f"{name}: {len(lines)} records -> {os.path.relpath(dst, ROOT) if dst.startswith(ROOT) else dst}")
    return 0


def restore(profile, records_root, archive_root, if_missing):
    base = os.path.join(archive_root, profile)
    names = sorted(n for n in os.listdir(base) if os.path.isfile(os.path.join(base, n, "records.jsonl.gz"))) \
        if os.path.isdir(base) else []
    if not names:
        if if_missing:
            return 0
        print(f"archive_records: no archived records under {base}", file=sys.stderr)
        return 2
    for name in names:
        dst = os.path.join(records_root, profile, name)
        target = os.path.join(dst, "records.jsonl")
        if os.path.exists(target):
            if if_missing:
                continue
            print(f"archive_records: {target} exists (move it away, or use --if-missing)", file=sys.stderr)
            return 2
        os.makedirs(dst, exist_ok=True)
        with gzip.open(os.path.join(base, name, "records.jsonl.gz"), "rb") as z:
            data = z.read()
        os.makedirs(os.path.join(dst, "runs"), exist_ok=True)
        for line in data.decode().splitlines():
            record = json.loads(line) if line.strip() else None
            if record and isinstance(record.get("joint_trajectory"), dict) and "points" in record["joint_trajectory"]:
                result = {k: v for k, v in record.items() if k != "run"}
                with open(os.path.join(dst, "runs", record["run"]["id"] + ".json"), "w") as f:
                    json.dump(result, f)
        with open(target + ".tmp", "wb") as f:
            f.write(data)
        os.replace(target + ".tmp", target)
        provenance = os.path.join(base, name, "provenance.jsonl")
        if os.path.exists(provenance):
            with open(provenance) as f, open(os.path.join(dst, "provenance.jsonl"), "w") as g:
                g.write(f.read())
        print(f"{name}: restored {os.path.relpath(target, ROOT) if target.startswith(ROOT) else target}")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("action", choices=["archive", "restore"])
    ap.add_argument("profile")
    ap.add_argument("--records-root", default=os.path.join(ROOT, "out", "ablations"))
    ap.add_argument("--archive-root", default=os.path.join(ROOT, "results", "ablations"))
    ap.add_argument("--if-missing", action="store_true")
    a = ap.parse_args(argv)
    if a.action == "archive":
        return archive(a.profile, a.records_root, a.archive_root)
    return restore(a.profile, a.records_root, a.archive_root, a.if_missing)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""experiments/archive_records.py: an archive keeps every field the analysis reads and drops the trajectories
(but the base group's path, and the filmstrip runs of the baselines sweep whole); the same records give the same
bytes; restore gives the archived records back, writes the result files of the whole records, refuses to
overwrite records unless --if-missing (which then leaves them alone); the archive kept in results/ablations/paper/
restores and reads as records. Exit 0 or an assertion.

Usage: test_archive_records.py
"""
import gzip
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "experiments", "archive_records.py")
sys.path.insert(0, os.path.join(ROOT, "analysis"))
from records import load_records, succeeded  # noqa: E402


def record(problem, planner, seed):
    return {"format": "anthroplan-result/1", "status": "solved", "problem": problem, "planner": planner,
            "metrics": {"certified": True, "length_rad": 1.5}, "times_s": {"total": 0.25},
            "joint_trajectory": {"joint_names": ["a", "b"], "points": [[0, 0], [0.5, 0.5], [1, 1]]},
            "groups": [{"branch": "base", "path": [[0, 0, 0], [1, 0, 0]], "cells_classified": 10},
                       {"branch": "spine", "path": [[0, 0], [1, 1]], "cells_classified": 20}],
            "run": {"problem": problem, "planner": planner, "setting": "default", "seed": seed,
                    "id": f"{problem}-{planner}-{seed}", "commit": "abc", "machine": "m"}}


def run(*args):
    return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True)


def write_sweep(root, name, records):
    os.makedirs(os.path.join(root, "paper", name), exist_ok=True)
    with open(os.path.join(root, "paper", name, "records.jsonl"), "w") as f:
        for r in records:
            f.write(json.dumps(r) + "\n")
    with open(os.path.join(root, "paper", name, "provenance.jsonl"), "w") as f:
        f.write('{"commit": "abc"}\n')


def main():
    with tempfile.TemporaryDirectory() as tmp:
        recs, arch, back = (os.path.join(tmp, d) for d in ("records", "archive", "restored"))
        baselines = [record("two_apertures", "cgroups", 1), record("human_simple", "cgroups", 1)]
        grouping = [record("two_apertures", "cgroups", 1), record("box_reach", "cgroups", 2)]
        write_sweep(recs, "baselines", baselines)
        write_sweep(recs, "grouping", grouping)
        p = run("archive", "paper", "--records-root", recs, "--archive-root", arch)
        assert p.returncode == 0, p.stderr
        first = open(os.path.join(arch, "paper", "grouping", "records.jsonl.gz"), "rb").read()
        assert run("archive", "paper", "--records-root", recs, "--archive-root", arch).returncode == 0
        assert open(os.path.join(arch, "paper", "grouping", "records.jsonl.gz"), "rb").read() == first, \
            "the same records must give the same bytes"
        with gzip.open(os.path.join(arch, "paper", "grouping", "records.jsonl.gz"), "rt") as f:
            slim = [json.loads(line) for line in f]
        assert [r["run"]["id"] for r in slim] == [r["run"]["id"] for r in grouping]
        for r in slim:
            assert "points" not in r["joint_trajectory"] and r["joint_trajectory"]["joint_names"] == ["a", "b"]
            assert r["groups"][0]["path"] == [[0, 0, 0], [1, 0, 0]], "the base group's path stays"
            assert "path" not in r["groups"][1] and r["groups"][1]["cells_classified"] == 20
            assert r["metrics"] == grouping[0]["metrics"] and r["times_s"] == grouping[0]["times_s"]
        with gzip.open(os.path.join(arch, "paper", "baselines", "records.jsonl.gz"), "rt") as f:
            kept = [json.loads(line) for line in f]
        assert kept[0] == baselines[0], "a filmstrip run of the baselines sweep stays whole"
        assert "points" not in kept[1]["joint_trajectory"]

        p = run("restore", "paper", "--records-root", back, "--archive-root", arch)
        assert p.returncode == 0, p.stderr
        loaded = load_records([os.path.join(back, "paper", "grouping", "records.jsonl")])
        assert len(loaded) == 2 and all(succeeded(r) for _, r in loaded)
        result = json.load(open(os.path.join(back, "paper", "baselines", "runs", "two_apertures-cgroups-1.json")))
        assert result == {k: v for k, v in baselines[0].items() if k != "run"}, "the run's own result file"
        assert not os.path.exists(os.path.join(back, "paper", "grouping", "runs", "box_reach-cgroups-2.json"))
        assert open(os.path.join(back, "paper", "grouping", "provenance.jsonl")).read() == '{"commit": "abc"}\n'
        # Existing records: an error without --if-missing, left alone with it.
        p = run("restore", "paper", "--records-root", back, "--archive-root", arch)
        assert p.returncode == 2 and "exists" in p.stderr, p.stderr
        path = os.path.join(back, "paper", "grouping", "records.jsonl")
        with open(path, "a") as f:
            f.write("\n")
        before = open(path).read()
        assert run("restore", "paper", "--records-root", back, "--archive-root", arch, "--if-missing").returncode == 0
        assert open(path).read() == before
        # No archive: an error, but not with --if-missing (what make paper runs for the quick profile).
        assert run("restore", "quick", "--records-root", back, "--archive-root", arch).returncode == 2
        assert run("restore", "quick", "--records-root", back, "--archive-root", arch, "--if-missing").returncode == 0
        assert run("archive", "quick", "--records-root", recs, "--archive-root", arch).returncode == 2

        # The archive kept in the repository restores and reads as records, every sweep of the paper profile.
        kept_root = os.path.join(tmp, "kept")
        p = run("restore", "paper", "--records-root", kept_root)
        assert p.returncode == 0, p.stderr
        names = sorted(os.listdir(os.path.join(kept_root, "paper")))
        sweeps = sorted(os.path.splitext(n)[0] for n in os.listdir(os.path.join(ROOT, "experiments", "ablations", "paper")))
        assert names == sweeps, (names, sweeps)
        total = sum(len(load_records([os.path.join(kept_root, "paper", n, "records.jsonl")])) for n in names)
        assert total > 2000, total
    print("archive_records: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())

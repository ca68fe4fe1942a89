#!/usr/bin/python3
"""`anthroplan plan --dump-cspace DIR` and analysis/cspace_pictures.py end to end.

The dump must describe what the planner searched (cells consistent with the axes, regions made of free
cells, a region graph over existing regions, the path inside the grid from the group's start to its goal),
must not change the plan, and must draw. Usage: test_cspace_dump.py ANTHROPLAN_BINARY
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = sys.argv[1]
PICTURES = os.path.join(ROOT, "analysis", "cspace_pictures.py")


def run(args, expect=0):
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == expect, f"{args}: exit {r.returncode}, expected {expect}\n{r.stderr}"
    return r


def main():
    with tempfile.TemporaryDirectory() as tmp:
        dump = os.path.join(tmp, "dump")
        plain, dumped = os.path.join(tmp, "a.json"), os.path.join(tmp, "b.json")
        problem = "data/problems/bomb_robot_clutter.yaml"
        run([BIN, "plan", problem, "-o", plain, "--smooth", "none", "--quiet"])
        run([BIN, "plan", problem, "-o", dumped, "--smooth", "none", "--quiet", "--dump-cspace", dump])
        a, b = json.load(open(plain)), json.load(open(dumped))
        assert a["joint_trajectory"] == b["joint_trajectory"], "dumping changed the plan"
        files = sorted(glob.glob(os.path.join(dump, "group_*.json")))
        assert len(files) == len(b["groups"]), (len(files), len(b["groups"]))
        searched_by_regions = 0
        for f, group in zip(files, b["groups"]):
            d = json.load(open(f))
            assert d["format"] == "anthroplan-cspace/1"
            names = [x["name"] for x in d["axes"]]
            expected = group["joints"]  # the record names the axes too, "t" first where there is one
            assert names == expected, (f, names, expected)
            n = 1
            for x in d["axes"]:
                n *= x["cells"]
            assert len(d["cells"]) == n and set(d["cells"]) <= set("012"), f
            assert d["found"] and d["path"] == group["path"], f
            for p in d["path"]:
                for v, x in zip(p, d["axes"]):
                    assert x["lo"] - 1e-9 <= v <= x["hi"] + 1e-9, (f, p)
            if d["method"] == "regions":
                searched_by_regions += 1
                regions = d["region_of_cell"]
                assert len(regions) == n and max(regions) == d["regions"] - 1, f
                assert all(d["cells"][c] == "1" for c, r in enumerate(regions) if r >= 0), f"{f}: a region holds a forbidden cell"
                assert all(0 <= x < y < d["regions"] for x, y in d["region_graph"]), f
                assert all(0 <= r < d["regions"] for r in d["region_sequence"]) and d["region_sequence"], f
            else:
                assert d["method"] == "straight_line" and not d["region_of_cell"], f
        assert searched_by_regions >= 2, searched_by_regions

        pictures = os.path.join(tmp, "pictures")
        out = run(["/usr/bin/python3", PICTURES, dump, "-o", pictures]).stdout.split()
        assert len(out) == len(files) and all(open(p, "rb").read(8) == b"\x89PNG\r\n\x1a\n" for p in out)

        # Bad input.
        r = run([BIN, "plan", problem, "-o", os.path.join(tmp, "c.json"), "--planner", "ompl:RRTConnect",
                 "--dump-cspace", dump], expect=2)
        assert "--dump-cspace is for the Cspace-group planner" in r.stderr
        assert not os.path.exists(os.path.join(tmp, "c.json"))
        broken = os.path.join(tmp, "broken")
        os.makedirs(broken)
        with open(os.path.join(broken, "group_00.json"), "w") as f:
            json.dump({"format": "anthroplan-cspace/1", "group": 0, "axes": [{"name": "t", "lo": 0, "hi": 1, "cells": 4}],
                       "cells": "11", "region_of_cell": [], "region_graph": [], "path": []}, f)
        r = run(["/usr/bin/python3", PICTURES, broken, "-o", pictures], expect=2)
        assert "'cells' has 2 entries, the axes make 4" in r.stderr, r.stderr
        r = run(["/usr/bin/python3", PICTURES, tmp, "-o", pictures], expect=2)
        assert "no group_*.json" in r.stderr
    print("ok")


if __name__ == "__main__":
    main()

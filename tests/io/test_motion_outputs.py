#!/usr/bin/python3
"""`anthroplan export` and `anthroplan render` end to end, the .glb read back by an independent reader.

The reader here follows the glTF 2.0 specification (GLB container: 12-byte header, a JSON chunk, a BIN
chunk; accessors over buffer views), not tinygltf, which wrote the file. Usage: test_motion_outputs.py BIN
"""
import json
import os
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = sys.argv[1]
FLOAT = 5126
COMPONENTS = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}


def run(*args, expect=0):
    r = subprocess.run([BIN, *args], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == expect, f"{args}: exit {r.returncode}, expected {expect}\n{r.stderr}"
    return r


def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2 and length == len(data), (magic, version, length, len(data))
    json_len, json_type = struct.unpack_from("<II", data, 12)
    assert json_type == 0x4E4F534A  # "JSON"
    doc = json.loads(data[20:20 + json_len])
    offset = 20 + json_len
    bin_len, bin_type = struct.unpack_from("<II", data, offset)
    assert bin_type == 0x004E4942  # "BIN\0"
    blob = data[offset + 8:offset + 8 + bin_len]
    assert doc["buffers"][0]["byteLength"] <= len(blob)
    return doc, blob


def accessor(doc, blob, index):
    a = doc["accessors"][index]
    assert a["componentType"] == FLOAT
    view = doc["bufferViews"][a["bufferView"]]
    n = COMPONENTS[a["type"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    assert start + a["count"] * n * 4 <= view.get("byteOffset", 0) + view["byteLength"] <= len(blob)
    flat = struct.unpack_from(f"<{a['count'] * n}f", blob, start)
    return [flat[i:i + n] for i in range(0, len(flat), n)]


def main():
    with tempfile.TemporaryDirectory() as tmp:
        record = os.path.join(tmp, "r.json")
        run("plan", "data/problems/human_clutter.yaml", "-o", record, "--smooth", "none", "--quiet")
        rec = json.load(open(record))
        points = rec["joint_trajectory"]["points"]
        times = [p["time_from_start"] for p in points]
        assert times[0] == 0 and all(b >= a for a, b in zip(times, times[1:])) and times[-1] > 0, times[:5]

        glb = os.path.join(tmp, "m.glb")
        out = run("export", record, "--gltf", glb).stdout
        doc, blob = read_glb(glb)
        animation = doc["animations"][0]
        animated = {c["target"]["node"] for c in animation["channels"]}
        static = [i for i in range(len(doc["nodes"])) if i not in animated]
        keyframes = int(out.split(" keyframes")[0].split(", ")[-1])
        n_links = int(out.split(": ")[1].split(" link nodes")[0])
        n_obstacles = int(out.split("link nodes, ")[1].split(" obstacle")[0])
        assert len(doc["nodes"]) == n_links + n_obstacles, (len(doc["nodes"]), n_links, n_obstacles)
        assert len(animated) == n_links and len(static) == n_obstacles
        assert len(animation["channels"]) == 2 * n_links
        assert sorted(doc["scenes"][0]["nodes"]) == list(range(len(doc["nodes"])))
        # Keyframe times: the record's times where they advance.
        kept = [times[0]] + [t for a, t in zip(times, times[1:]) if t > a]
        moved = 0
        for channel in animation["channels"]:
            sampler = animation["samplers"][channel["sampler"]]
            t = [v[0] for v in accessor(doc, blob, sampler["input"])]
            assert len(t) == keyframes == len(kept), (len(t), keyframes, len(kept))
            assert all(abs(a - b) < 1e-4 for a, b in zip(t, kept))
            values = accessor(doc, blob, sampler["output"])
            assert len(values) == keyframes
            node = doc["nodes"][channel["target"]["node"]]
            first = node[channel["target"]["path"]]
            assert all(abs(a - b) < 1e-5 for a, b in zip(values[0], first)), (values[0], first)
            if channel["target"]["path"] == "rotation":
                assert all(abs(sum(c * c for c in q) - 1) < 1e-4 for q in values)
            if max(abs(a - b) for a, b in zip(values[0], values[-1])) > 0.05:
                moved += 1
        assert moved >= 4, moved  # both forearms and upper arms rise
        # Meshes: positions inside their accessor bounds; the figure has geometry.
        meshes = 0
        for node in doc["nodes"]:
            if "mesh" not in node:
                continue
            meshes += 1
            prim = doc["meshes"][node["mesh"]]["primitives"][0]
            pos = doc["accessors"][prim["attributes"]["POSITION"]]
            assert len(pos["min"]) == 3 and all(lo <= hi for lo, hi in zip(pos["min"], pos["max"]))
            assert pos["count"] % 3 == 0 and pos["count"] == doc["accessors"][prim["attributes"]["NORMAL"]]["count"]
        assert meshes > n_obstacles

        film = os.path.join(tmp, "film.png")
        run("render", record, "-o", film, "--frames", "3", "--size", "64x48")
        data = open(film, "rb").read()
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
        width, height = struct.unpack(">II", data[16:24])
        assert (width, height) == (3 * 64 + 2 * 4, 48), (width, height)
        run("render", record, "-o", film, "--at", "0.5", "--size", "40x30")
        assert struct.unpack(">II", open(film, "rb").read()[16:24]) == (40, 30)

        # Bad input: a clear message, exit 2, nothing written.
        bad = os.path.join(tmp, "bad.png")
        broken = os.path.join(tmp, "broken.json")
        open(broken, "w").write('{"format": "anthroplan-result/1", "problem": "x", "status": "solved",\n "joint_trajectory": {"joint_names": ["a"], "points": [{"positions": [1, 2]}]}}')
        for args, message in [
            (["render", record], "-o FILM.png is required"),
            (["render", record, "-o", bad, "--size", "64"], "--size expects WxH"),
            (["render", record, "-o", bad, "--frames", "0"], "frames must be 1 to 64"),
            (["render", record, "-o", bad, "--at", "2"], "--at expects a number in [0, 1]"),
            (["render", record, "-o", bad, "--bogus"], "unknown option '--bogus'"),
            (["render", os.path.join(tmp, "missing.json"), "-o", bad], "cannot open file"),
            (["render", broken, "-o", bad], "broken.json:2"),
            (["export", record], "--gltf OUT.glb is required"),
            (["export", record, "--gltf", bad, "data/problems/bomb_robot_simple.yaml"], "which the figure does not have"),
        ]:
            r = run(*args, expect=2)
            assert message in r.stderr, (args, r.stderr)
            assert not os.path.exists(bad), args
    print("ok")


if __name__ == "__main__":
    main()

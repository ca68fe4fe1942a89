#!/usr/bin/python3
"""The problem generator end to end: the same arguments give the same bytes, every problem passes
`anthroplan check`, different seeds give different scenes, bad arguments exit 2 leaving nothing behind,
run_sweep.py expands a generated set, and the shipped sets in data/generated/ are what the generator
writes now (regenerated into a temporary directory and compared; data/generated/README.md says how to
refresh them).

Usage: test_generate_problems.py ANTHROPLAN_BINARY
"""
import os
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GENERATOR = os.path.join(ROOT, "experiments", "generate_problems.py")
SHIPPED = os.path.join(ROOT, "data", "generated")


def generate(binary, *args):
    return subprocess.run([sys.executable, GENERATOR, "--anthroplan", binary] + list(args), cwd=ROOT,
                          capture_output=True, text=True)


def problem_files(directory):
    return sorted(f for f in os.listdir(directory) if len(f) == 9 and f[:4].isdigit() and f.endswith(".yaml"))


def normalized(path):
    """The file's bytes, with a problem's figure and srdf paths resolved (they are relative to its directory)."""
    with open(path, "rb") as f:
        data = f.read()
    if not path.endswith(".scene.yaml") and not path.endswith("index.yaml"):
        lines = []
        for line in data.split(b"\n"):
            for key in (b"figure: ", b"srdf: "):
                if line.startswith(key):
                    target = os.path.normpath(os.path.join(os.path.dirname(path), line[len(key):].decode()))
                    line = key + target.encode()
            lines.append(line)
        data = b"\n".join(lines)
    return data


def differences(a, b, normalize=False):
    """What differs between two generated directories (file names, then contents)."""
    fa, fb = sorted(os.listdir(a)), sorted(os.listdir(b))
    if fa != fb:
        return [f"files differ: {sorted(set(fa) ^ set(fb))}"]
    read = normalized if normalize else (lambda p: open(p, "rb").read())
    return [f for f in fa if read(os.path.join(a, f)) != read(os.path.join(b, f))]


def main():
    binary = os.path.abspath(sys.argv[1])
    if not os.access(binary, os.X_OK):
        print(f"FAILED: no executable anthroplan binary {binary}")
        return 1
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)
        return cond

    with tempfile.TemporaryDirectory() as tmp:
        a, b, c, d = (os.path.join(tmp, n) for n in ("a", "b", "c", "d"))
        base = ["--family", "human_clutter", "--difficulty", "medium", "--count", "3", "--seed", "7"]
        first = generate(binary, *base, "-o", a)
        check(first.returncode == 0, f"generating: exit {first.returncode}: {first.stderr}")
        again = generate(binary, *base, "-o", b, "--jobs", "1")
        check(again.returncode == 0, f"generating again: exit {again.returncode}: {again.stderr}")
        if first.returncode == 0 and again.returncode == 0:
            check(problem_files(a) == ["0000.yaml", "0001.yaml", "0002.yaml"], f"3 problems expected: {os.listdir(a)}")
            diff = differences(a, b)
            check(not diff, f"the same arguments must give the same bytes (any --jobs); differ: {diff}")
            with open(os.path.join(a, "index.yaml")) as f:
                index = yaml.safe_load(f)
            check(index.get("format") == "anthroplan-generated/1" and index.get("family") == "human_clutter"
                  and index.get("difficulty") == "medium" and index.get("seed") == 7
                  and isinstance(index.get("generator_version"), int), f"index.yaml header: {index}")
            entries = index.get("problems") or []
            check(len(entries) == 3 and all(isinstance(e.get("sub_seed"), int) and e.get("parameters")
                                            for e in entries), f"index.yaml problems: {entries}")
            check(all(str(e.get("straight_line", "")).startswith("blocked") for e in entries),
                  "medium problems must have a blocked straight line")
            forced = generate(binary, *base, "-o", b, "--force")
            check(forced.returncode == 0 and not differences(a, b), f"--force must replace the set: {forced.stderr}")
        other = generate(binary, *base[:-1], "8", "-o", d)
        check(other.returncode == 0, f"seed 8: exit {other.returncode}: {other.stderr}")
        if first.returncode == 0 and other.returncode == 0:
            same = [f for f in problem_files(a) if open(os.path.join(a, f[:4] + ".scene.yaml"), "rb").read()
                    == open(os.path.join(d, f[:4] + ".scene.yaml"), "rb").read()]
            check(not same, f"seeds 7 and 8 must give different scenes; the same: {same}")
        bomb = generate(binary, "--family", "bomb_aperture", "--difficulty", "easy", "--count", "2", "--seed", "3",
                        "-o", c)
        check(bomb.returncode == 0, f"bomb_aperture easy: exit {bomb.returncode}: {bomb.stderr}")

        # every problem, generated here and shipped, passes anthroplan check
        dirs = [x for x in (a, c, d) if os.path.isdir(x)]
        shipped = sorted(os.path.join(SHIPPED, n) for n in os.listdir(SHIPPED)
                         if os.path.isfile(os.path.join(SHIPPED, n, "index.yaml")))
        check(len(shipped) >= 7, f"data/generated: at least 7 shipped sets expected, found {len(shipped)}")
        for directory in dirs + shipped:
            for f in problem_files(directory):
                path = os.path.join(directory, f)
                r = subprocess.run([binary, "check", path, "--brief"], capture_output=True, text=True)
                check(r.returncode == 0, f"anthroplan check {path}: exit {r.returncode}: {r.stdout}{r.stderr}")

        # bad arguments: exit 2, a message, nothing written
        bad_out = os.path.join(tmp, "bad")
        occupied = os.path.join(tmp, "occupied")
        os.makedirs(occupied)
        with open(os.path.join(occupied, "keep.txt"), "w") as f:
            f.write("x")
        ok = ["--family", "human_aperture", "--difficulty", "easy", "--count", "1", "--seed", "1"]
        cases = {
            "unknown family": ["--family", "human_jungle"] + ok[2:] + ["-o", bad_out],
            "unknown difficulty": ok[:2] + ["--difficulty", "extreme"] + ok[4:] + ["-o", bad_out],
            "count 0": ok[:4] + ["--count", "0"] + ok[6:] + ["-o", bad_out],
            "count not a number": ok[:4] + ["--count", "three"] + ok[6:] + ["-o", bad_out],
            "negative seed": ok[:6] + ["--seed", "-1", "-o", bad_out],
            "no output": ok,
            "unknown option": ok + ["-o", bad_out, "--colour", "red"],
            "occupied output": ok + ["-o", occupied],
            # --force replaces only a set this program wrote (an empty -o was the working directory, deleted)
            "occupied output, forced": ok + ["-o", occupied, "--force"],
            "empty output, forced": ok + ["-o", "", "--force"],
            "list with a family": ["--list", "--family", "nope"],
        }
        for what, args in cases.items():
            r = generate(binary, *args)
            check(r.returncode == 2 and r.stderr.strip(), f"{what}: exit 2 and a message expected, got "
                                                          f"{r.returncode}: {r.stderr}")
        r = generate(os.path.join(tmp, "no-such-anthroplan"), *ok, "-o", bad_out)
        check(r.returncode == 2 and "anthroplan" in r.stderr, f"a missing binary: exit 2 expected: {r.stderr}")
        check(not os.path.exists(bad_out), "a failed run must not leave its output directory")
        check(os.listdir(occupied) == ["keep.txt"], "an occupied output directory must be left as it was")
        check(not [n for n in os.listdir(tmp) if ".tmp-" in n], f"no temporary directories may remain: {os.listdir(tmp)}")

        # run_sweep.py expands {generated: DIR}
        sys.path.insert(0, os.path.join(ROOT, "experiments"))
        import run_sweep
        if shipped:
            rel = os.path.relpath(shipped[0], ROOT)
            problems = run_sweep.expand_problems({"problems": [{"generated": rel}]}, os.path.dirname(binary))
            with open(os.path.join(shipped[0], "index.yaml")) as f:
                index = yaml.safe_load(f)
            name = f"{index['family']}-{index['difficulty']}"
            check([p[0] for p in problems] == [f"{name}/{f[:4]}" for f in problem_files(shipped[0])],
                  f"run_sweep labels: {[p[0] for p in problems]}")
            for entry in ({"generatd": rel}, {"generated": rel, "first": 2}, {"generated": "no/such/dir"}):
                try:
                    run_sweep.expand_problems({"problems": [entry]}, os.path.dirname(binary))
                    check(False, f"run_sweep must reject {entry}")
                except run_sweep.SweepError as e:
                    check(str(e), f"{entry}: an error message expected")

        # the shipped sets are what the generator writes now
        for directory in shipped:
            with open(os.path.join(directory, "index.yaml")) as f:
                index = yaml.safe_load(f)
            out = os.path.join(tmp, "shipped", os.path.basename(directory))
            r = generate(binary, "--family", index["family"], "--difficulty", index["difficulty"],
                         "--count", str(index["count"]), "--seed", str(index["seed"]), "-o", out)
            if check(r.returncode == 0, f"regenerating {directory}: exit {r.returncode}: {r.stderr}"):
                diff = differences(directory, out, normalize=True)
                check(not diff, f"{os.path.relpath(directory, ROOT)} is out of date (differ: {diff}); regenerate it "
                                f"as data/generated/README.md says")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""experiments/ompl_benchmark_logs.py: logs that OMPL 1.5's ompl_benchmark_statistics.py would read, with the
records' counts and values; bad input exits 2 and leaves the output folder as it was.

The reader below is ours, written after the logic of readBenchmarkLog in OMPL 1.5's
scripts/ompl_benchmark_statistics.py: it reads line by line with the same token expectations, and stores the
log in an SQLite database of the same tables (experiments, plannerConfigs, enums, runs, progress), adding a
column per run property as that script does -- so a property name that is no SQL column, or a run line with
the wrong number of values, fails here as it would fail there.

Usage: test_ompl_logs.py
"""
import json
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "experiments", "ompl_benchmark_logs.py")


class LogError(Exception):
    pass


class Lines:
    """A log read line by line; like a file with tell/seek, readline gives "" past the end."""

    def __init__(self, text):
        self.lines = text.splitlines(keepends=True)
        self.i = 0

    def readline(self):
        line = self.lines[self.i] if self.i < len(self.lines) else ""
        self.i += 1
        return line

    def value(self, index, expected=None, what=None):
        """Token `index` of the next line if its tokens match `expected` {position: token}; else the line is
        not consumed and None is returned (or LogError raised when `what` names a required value)."""
        start = self.i
        tokens = self.readline().split()
        try:
            ok = all(tokens[k] == v for k, v in (expected or {}).items())
            result = tokens[index] if ok else None
        except IndexError:
            result = None
        if result is None:
            self.i = start
            if what:
                raise LogError(f"line {start + 1}: unable to read {what}")
        return result

    def block(self, required):
        start = self.i
        if not self.readline().startswith("<<<|"):
            self.i = start
            if required:
                raise LogError(f"line {start + 1}: expected <<<|")
            return None
        text = ""
        line = self.readline()
        while not line.startswith("|>>>"):
            if line == "":
                raise LogError(f"line {start + 1}: <<<| without |>>>")
            text += line
            line = self.readline()
        return text


def create_tables(db):
    db.executescript("""
        CREATE TABLE IF NOT EXISTS experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
            totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128),
            hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed VARCHAR(24), setup TEXT);
        CREATE TABLE IF NOT EXISTS plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT,
            name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE IF NOT EXISTS enums (name VARCHAR(512), value INTEGER, description TEXT,
            PRIMARY KEY (name, value));
        CREATE TABLE IF NOT EXISTS runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER,
            plannerid INTEGER);
        CREATE TABLE IF NOT EXISTS progress (runid INTEGER, time REAL, PRIMARY KEY (runid, time));""")


def columns(db, table):
    return [row[1] for row in db.execute(f"PRAGMA table_info({table})")]


def read_log(path, db):
    """Reads one benchmark log into db, as OMPL 1.5's readBenchmarkLog does (without --moveit)."""
    with open(path) as f:
        log = Lines(f.read())
    library = log.value(0, {1: "version"}) or "OMPL"
    log.i = 0  # the version line is read twice: its first token, then its last
    version = " ".join([library, log.value(-1, {1: "version"}) or "0.0.0"])
    name = log.value(-1, {0: "Experiment"}, "experiment name")
    properties = {}
    for _ in range(int(log.value(0, {-2: "experiment", -1: "properties"}) or 0)):
        entry = log.readline().strip().split(" = ")
        name_and_type = entry[0].split(" ")
        properties["".join(name_and_type[:-1]).replace("-", "_")] = (entry[1], name_and_type[-1])
    for prop in sorted(properties):
        if prop not in columns(db, "experiments"):
            db.execute(f"ALTER TABLE experiments ADD {prop} {properties[prop][1]}")
    hostname = log.value(-1, {0: "Running"}, "hostname")
    line = log.readline()
    if not line.startswith("Starting"):
        raise LogError(f"line {log.i}: expected Starting")
    date = " ".join(line.split()[2:])
    setup = log.block(required=True)
    cpuinfo = log.block(required=False)
    seed = log.value(0, {-2: "random", -1: "seed"}, "random seed")
    timelimit = float(log.value(0, {-3: "seconds", -2: "per", -1: "run"}, "time limit"))
    memorylimit = float(log.value(0, {-3: "MB", -2: "per", -1: "run"}, "memory limit"))
    runcount = log.value(0, {-3: "runs", -2: "per", -1: "planner"})
    runcount = -1 if runcount is None else int(runcount)
    totaltime = float(log.value(0, {-3: "collect", -2: "the", -1: "data"}, "total time"))
    for _ in range(int(log.value(0, {-2: "enum"}) or 0)):
        enum = log.readline()[:-1].split("|")
        if db.execute("SELECT * FROM enums WHERE name IS ?", (enum[0],)).fetchone() is None:
            for j, description in enumerate(enum[1:]):
                db.execute("INSERT INTO enums VALUES (?,?,?)", (enum[0], j, description))
    names = ["name", "totaltime", "timelimit", "memorylimit", "runcount", "version", "hostname", "cpuinfo",
             "date", "seed", "setup"] + list(properties)
    values = [name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed,
              setup] + [v for v, _ in properties.values()]
    experiment_id = db.execute(f"INSERT INTO experiments ({','.join(names)}) VALUES ({','.join('?' * len(values))})",
                               values).lastrowid
    for _ in range(int(log.value(0, {-1: "planners"}, "planner count"))):
        planner = log.readline()[:-1]
        settings = "".join(log.readline() + ";" for _ in range(int(log.readline().split()[0])))
        row = db.execute("SELECT id FROM plannerConfigs WHERE (name=? AND settings=?)", (planner, settings)).fetchone()
        planner_id = row[0] if row else db.execute("INSERT INTO plannerConfigs VALUES (?,?,?)",
                                                   (None, planner, settings)).lastrowid
        names = ["experimentid", "plannerid"]
        for _ in range(int(log.readline().split()[0])):
            field = log.readline().split()
            prop = "_".join(field[:-1])
            if prop not in columns(db, "runs"):
                db.execute(f"ALTER TABLE runs ADD {prop} {field[-1]}")
            names.append(prop)
        insert = f"INSERT INTO runs ({','.join(names)}) VALUES ({','.join('?' * len(names))})"
        for _ in range(int(log.readline().split()[0])):
            values = [None if not x or x in ("nan", "inf") else x for x in log.readline().split("; ")[:-1]]
            db.execute(insert, [experiment_id, planner_id] + values)
        if log.readline().strip() != ".":
            raise LogError(f"line {log.i}: progress properties: none expected from anthroplan's records")
    if log.i < len(log.lines):
        raise LogError(f"line {log.i + 1}: unexpected text after the last planner")


def record(problem, planner, seed, status, setting="default", certified=True, total=1.0, length=2.0):
    r = {"format": "anthroplan-result/1", "problem": f"/data/{problem}.yaml", "planner": planner, "seed": seed,
         "status": status, "run": {"problem": problem, "planner": planner, "setting": setting, "seed": seed,
                                   "id": f"{problem}{planner}{seed}{setting}", "wall_s": total + 0.25}}
    if status == "crashed":
        r["failure"] = {"group": -1, "reason": "exit -11: "}
        return r
    r["settings"] = {"time_limit_s": 5, "resolution": 32, "branch_order": ["right_arm", "left_arm"],
                     "lookahead": True, "seed_dependent": seed}
    r["times_s"] = {"total": total, "cspace": 0.125, "search": total / 2, "smoothing": 0.0625, "certify": 0.03125}
    r["counts"] = {"collision_checks": 1000 + seed, "cells": 0, "regions": 0, "backtracks": 0}
    r["metrics"] = {"length_rad": length, "min_clearance_m": 0.01, "smoothness": 1e-6, "certified": certified}
    r["joint_trajectory"] = {"joint_names": ["a"], "points": [{"positions": [0.0]}] * 4}
    return r


RECORDS = [
    record("p1", "cgroups", 1, "solved", total=0.5, length=1.25),
    record("p1", "cgroups", 2, "no_path", certified=False, total=2.0),
    record("p1", "ompl:RRTConnect", 2, "timeout", certified=False, total=5.001),
    record("p1", "ompl:RRTConnect", 1, "solved", certified=False, total=3.0, length=7.5),
    record("p1", "ompl:KPIECE1", 1, "crashed"),
    record("p1", "cgroups", 1, "goal_in_collision", setting="ablation", certified=False, total=0.01),
    record("mbm_set/0001", "cgroups", 1, "start_in_collision", certified=False, total=0.02),
]


def main():
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        records = os.path.join(tmp, "records.jsonl")
        with open(records, "w") as f:
            f.write("".join(json.dumps(r) + "\n" for r in RECORDS) + "\n")
        out = os.path.join(tmp, "logs")
        os.makedirs(out)
        with open(os.path.join(out, "stale.log"), "w") as f:
            f.write("from an earlier sweep\n")
        args = [sys.executable, SCRIPT, records, "-o", out, "--time-limit", "5", "--memory-limit-mb", "1000",
                "--hostname", "testhost", "--date", "2024-05-06 07:08:09"]
        p = subprocess.run(args, capture_output=True, text=True)
        check(p.returncode == 0, f"exit {p.returncode}: {p.stderr}")
        files = sorted(os.listdir(out)) if os.path.isdir(out) else []
        check(files == ["mbm_set_0001.default.log", "p1.ablation.log", "p1.default.log"],
              f"one log per problem and setting (and the stale one gone) expected, got {files}")
        check(sorted(os.listdir(tmp)) == ["logs", "records.jsonl"], f"temporary folders left: {os.listdir(tmp)}")

        db = sqlite3.connect(":memory:")
        create_tables(db)
        for name in files:
            try:
                read_log(os.path.join(out, name), db)
            except (LogError, sqlite3.Error, ValueError, IndexError) as e:
                failures.append(f"{name}: the OMPL reader fails: {e}")
        q = lambda sql, *a: db.execute(sql, a).fetchall()  # noqa: E731

        check(q("SELECT count(*) FROM experiments") == [(3,)], "three experiments expected")
        exp = q("SELECT name, totaltime, timelimit, memorylimit, runcount, version, hostname, date, seed, "
                "problem, setting FROM experiments WHERE setting = 'default' AND problem = 'p1'")
        check(len(exp) == 1 and abs(exp[0][1] - (0.75 + 2.25 + 5.251 + 3.25 + 1.25)) < 1e-9
              and exp[0][:1] + exp[0][2:] == ("p1:default", 5.0, 1000.0, 2, "OMPL 1.5.2", "testhost",
                                              "2024-05-06 07:08:09", "1", "p1", "default"),
              f"experiment p1/default (total time: the runs' wall times): {exp}")
        setup = q("SELECT setup, cpuinfo FROM experiments WHERE problem = 'mbm_set/0001'")
        check(setup and "/data/mbm_set/0001.yaml" in setup[0][0] and setup[0][1], f"setup and CPU text: {setup}")
        enums = q("SELECT value, description FROM enums WHERE name = 'status' ORDER BY value")
        check([v for v, _ in enums] == list(range(9)) and enums[6] == (6, "Exact solution")
              and enums[4] == (4, "Timeout") and enums[7] == (7, "Crash"), f"status enum: {enums}")
        planners = q("SELECT DISTINCT name FROM plannerConfigs ORDER BY name")
        check(planners == [("geometric_KPIECE1",), ("geometric_RRTConnect",), ("geometric_cgroups",)],
              f"every planner its own entry: {planners}")
        settings = [s for s, in q("SELECT c.settings FROM plannerConfigs c JOIN runs ON runs.plannerid = c.id "
                                  "JOIN experiments e ON e.id = runs.experimentid WHERE c.name = 'geometric_cgroups' "
                                  "AND e.problem = 'p1' GROUP BY c.id ORDER BY e.setting")]
        check(len(settings) == 2 and all("resolution = 32\n;" in s and "branch_order = right_arm,left_arm\n;" in s
                                         for s in settings)
              and "sweep_setting = ablation\n;" in settings[0] and "seed_dependent = 1\n;" in settings[0]
              and "seed_dependent" not in settings[1],
              f"common properties: the settings all of a planner's runs share, and the setting label: {settings}")
        want = {"time", "status", "solved", "correct_solution", "solution_length", "solution_clearance",
                "solution_smoothness", "solution_segments", "simplification_time", "seed", "wall_time",
                "collision_checks", "cspace_time", "search_time", "certification_time"}
        check(want <= set(columns(db, "runs")), f"run properties: {columns(db, 'runs')}")
        types = {row[1]: row[2] for row in db.execute("PRAGMA table_info(runs)")}
        check(types.get("time") == "REAL" and types.get("solved") == "BOOLEAN" and types.get("status") == "ENUM"
              and types.get("solution_segments") == "INTEGER", f"property types: {types}")
        check(q("SELECT count(*) FROM runs") == [(len(RECORDS),)], "one run row per record")

        def run(problem, setting, planner, seed):
            rows = db.execute(
                "SELECT runs.* FROM runs JOIN experiments e ON e.id = runs.experimentid "
                "JOIN plannerConfigs c ON c.id = runs.plannerid WHERE e.problem = ? AND e.setting = ? "
                "AND c.name = ? AND runs.seed = ?", (problem, setting, planner, seed))
            names = [d[0] for d in rows.description]
            rows = rows.fetchall()
            return dict(zip(names, rows[0])) if len(rows) == 1 else {"rows": len(rows)}

        r = run("p1", "default", "geometric_cgroups", 1)
        check((r.get("time"), r.get("status"), r.get("solved"), r.get("correct_solution"), r.get("solution_length"),
               r.get("solution_segments"), r.get("simplification_time"), r.get("collision_checks"))
              == (0.5, 6, 1, 1, 1.25, 3, 0.0625, 1001), f"cgroups seed 1 (solved, certified): {r}")
        r = run("p1", "default", "geometric_cgroups", 2)
        check((r.get("status"), r.get("solved"), r.get("solution_length")) == (8, 0, None), f"no_path: {r}")
        r = run("p1", "default", "geometric_RRTConnect", 1)
        check((r.get("time"), r.get("status"), r.get("solved"), r.get("correct_solution"), r.get("solution_length"))
              == (3.0, 6, 0, 0, 7.5), f"solved but not certified counts as not solved: {r}")
        r = run("p1", "default", "geometric_RRTConnect", 2)
        check((r.get("time"), r.get("status"), r.get("solved")) == (5.001, 4, 0), f"timeout: {r}")
        r = run("p1", "default", "geometric_KPIECE1", 1)
        check((r.get("time"), r.get("status"), r.get("solved"), r.get("wall_time"), r.get("search_time"))
              == (1.25, 7, 0, 1.25, None), f"crashed: time is the wall time, no planner times: {r}")
        r = run("p1", "ablation", "geometric_cgroups", 1)
        check((r.get("status"), r.get("time")) == (2, 0.01), f"goal_in_collision, ablation setting: {r}")
        r = run("mbm_set/0001", "default", "geometric_cgroups", 1)
        check(r.get("status") == 1, f"start_in_collision: {r}")

        with open(os.path.join(out, "p1.default.log")) as f:
            text = f.read()
        check(text.startswith("OMPL version 1.5.2\nExperiment p1:default\n2 experiment properties\n"),
              "the header's first lines")
        check("\n2 runs\n" in text and "; \n" in text and text.endswith("\n.\n"), "runs as '; '-terminated values")

        sweep = os.path.join(tmp, "tiny.yaml")
        with open(sweep, "w") as f:
            f.write("format: anthroplan-sweep/1\nname: tiny\ntime_limit_s: 7\nmemory_limit_mb: 3000\n"
                    "problems: [data/problems/human_simple.yaml]\nplanners: [cgroups]\nseeds: [1]\n")
        swept = os.path.join(tmp, "swept")
        p = subprocess.run([sys.executable, SCRIPT, records, "-o", swept, "--sweep", sweep], capture_output=True,
                           text=True)
        try:
            with open(os.path.join(swept, "p1.default.log")) as f:
                text = f.read()
        except OSError as e:
            text = str(e)
        check(p.returncode == 0 and "\nExperiment tiny:p1:default\n" in text and "\n7 seconds per run\n" in text
              and "\n3000 MB per run\n" in text, f"--sweep: its name and limits: {p.stderr}")
        shutil.rmtree(swept, ignore_errors=True)
        os.remove(sweep)
        p = subprocess.run(args[:-1] + ["2024-05-06"], capture_output=True, text=True)
        check(p.returncode == 2 and "--date" in p.stderr, f"a malformed --date: exit 2 expected: {p.stderr}")

        before = {n: open(os.path.join(out, n)).read() for n in os.listdir(out)}
        bad = os.path.join(tmp, "bad.jsonl")
        with open(bad, "w") as f:
            f.write(json.dumps(RECORDS[0]) + "\n" + json.dumps({"status": "solved", "run": {"problem": "p"}}) + "\n")
        p = subprocess.run([sys.executable, SCRIPT, bad, "-o", out], capture_output=True, text=True)
        check(p.returncode == 2 and f"{bad}:2:" in p.stderr and "run.planner" in p.stderr,
              f"a malformed record: exit 2 naming file:line and key expected, got {p.returncode}: {p.stderr}")
        with open(bad, "w") as f:
            f.write(json.dumps(RECORDS[0]) + "\n" + json.dumps(RECORDS[0]) + "\n")
        p = subprocess.run([sys.executable, SCRIPT, bad, "-o", out], capture_output=True, text=True)
        check(p.returncode == 2 and "twice" in p.stderr, f"a run recorded twice: exit 2 expected: {p.stderr}")
        with open(os.path.join(out, "notes.txt"), "w") as f:
            f.write("mine\n")
        p = subprocess.run(args, capture_output=True, text=True)
        check(p.returncode == 2 and "notes.txt" in p.stderr, f"a folder with other files is not replaced: {p.stderr}")
        os.remove(os.path.join(out, "notes.txt"))
        after = {n: open(os.path.join(out, n)).read() for n in os.listdir(out)}
        check(after == before, "failed runs must leave the logs as they were")
        check(sorted(os.listdir(tmp)) == ["bad.jsonl", "logs", "records.jsonl"], f"left behind: {os.listdir(tmp)}")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

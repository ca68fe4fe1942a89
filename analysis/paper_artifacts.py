#!/usr/bin/python3
"""Regenerates every table and figure of the paper from the ablation records (what `make paper` runs): each
analysis/table_*.py and fig_*.py on out/ablations/PROFILE/NAME/records.jsonl, into one folder.

Usage: paper_artifacts.py PROFILE [-o paper/generated] [--records-root out/ablations] [--anthroplan BIN] [--check]

Writes, for each table, NAME.tex (booktabs, \\input by paper/) and NAME.md; for each figure NAME.pdf (and
.png); numbers.tex (paper_numbers.py: the macros the text cites); the filmstrips of the paper's two scenes
(anthroplan render, from the baselines sweep's recorded runs); the Cspace slices of CSPACE_FIGURES (planned
afresh with --dump-cspace: pictures, no numbers); profile.tex (\\def\\GeneratedProfile{PROFILE}).
An ablation without records is skipped with a warning, and its table says so in the paper (a placeholder).

With --check, writes nothing and compares every table (.tex and .md) and numbers.tex in the folder with what
the records give now: exit 1 when any differs or is missing (figures are not compared).
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

TABLES = [  # (script, ablation, output stem)
    ("table_grouping.py", "grouping", "tab_grouping"),
    ("table_grouping_by_problem.py", "grouping", "tab_grouping_by_problem"),
    ("table_clearance.py", "clearance", "tab_clearance"),
    ("table_smoothing.py", "smoothing", "tab_smoothing"),
    ("table_parameter.py", "parameter", "tab_parameter"),
    ("table_linkage.py", "linkage", "tab_linkage"),
    ("table_resolution.py", "resolution", "tab_resolution"),
    ("table_search.py", "search", "tab_search"),
    ("table_branch_order.py", "branch_order", "tab_branch_order"),
    ("table_baselines.py", "baselines", "tab_baselines"),
    ("table_baselines_by_problem.py", "baselines", "tab_baselines_by_problem"),
]
FIGURES = [  # (script, ablations, output stem, extra arguments)
    ("fig_grouping.py", ["grouping"], "fig_grouping", []),
    ("fig_clearance.py", ["clearance"], "fig_clearance", []),
    ("fig_resolution.py", ["resolution"], "fig_resolution", []),
    ("fig_smoothing.py", ["smoothing"], "fig_smoothing", []),
    ("fig_time_distributions.py", ["grouping", "clearance", "smoothing", "parameter", "linkage", "resolution", "search",
                                   "branch_order", "baselines"], "fig_time_distributions", []),
    ("success_plot.py", ["baselines"], "fig_baselines_success", ["--title", "anthroplan and OMPL: solved within budget"]),
]
FILMSTRIPS = [("two_apertures", "film_two_apertures"), ("bomb_robot_clutter", "film_bomb_robot_clutter")]
# Cspace slices (analysis/cspace_pictures.py) of one group of a shipped problem, planned afresh with the
# defaults and --dump-cspace (a picture, no numbers): (problem, group, output stem).
CSPACE_FIGURES = [("bomb_robot_clutter", 1, "fig_cspace_bomb_robot_clutter")]


def placeholder(stem, ablation, profile):
    text = (f"% No records for the {ablation} ablation (profile {profile}): run experiments/run_ablations.py.\n"
            f"\\emph{{No records: the {ablation.replace('_', ' ')} ablation of the {profile} profile was not run.}}\n")
    return text


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("profile")
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "paper", "generated"))
    ap.add_argument("--records-root", default=os.path.join(ROOT, "out", "ablations"))
    ap.add_argument("--anthroplan", default=os.path.join(ROOT, "build", "anthroplan"))
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args(argv)
    base = os.path.join(a.records_root, a.profile)
    out = a.output
    os.makedirs(out, exist_ok=True)

    def records(name):
        return os.path.join(base, name, "records.jsonl")

    def run(cmd):
        p = subprocess.run([sys.executable] + cmd, cwd=ROOT)
        return p.returncode

    status = 0
    for script, ablation, stem in TABLES:
        tex, md = os.path.join(out, stem + ".tex"), os.path.join(out, stem + ".md")
        if not os.path.exists(records(ablation)):
            print(f"paper_artifacts: no {records(ablation)}: {stem} is a placeholder", file=sys.stderr)
            if not a.check:
                with open(tex, "w") as f:
                    f.write(placeholder(stem, ablation, a.profile))
            continue
        code = run([os.path.join(HERE, script), records(ablation), "--tex", tex, "--md", md] +
                   (["--check"] if a.check else []))
        if code != 0:
            print(f"paper_artifacts: {script} exited {code}", file=sys.stderr)
            status = status or code
    code = run([os.path.join(HERE, "paper_numbers.py"), base, "--tex", os.path.join(out, "numbers.tex"),
                "--md", os.path.join(out, "numbers.md")] + (["--check"] if a.check else []))
    status = status or code
    if a.check:
        return status
    with open(os.path.join(out, "profile.tex"), "w") as f:
        f.write(f"% Generated by analysis/paper_artifacts.py.\n\\def\\GeneratedProfile{{{a.profile}}}\n")
    for script, ablations, stem, extra in FIGURES:
        paths = [records(n) for n in ablations if os.path.exists(records(n))]
        target = os.path.join(out, stem + ".pdf")
        if not paths:
            print(f"paper_artifacts: no records for {stem}: skipped", file=sys.stderr)
            if os.path.exists(target):
                os.remove(target)
            continue
        code = run([os.path.join(HERE, script)] + paths + ["-o", target] + extra)
        if code != 0:
            print(f"paper_artifacts: {script} exited {code}", file=sys.stderr)
            status = status or code
    for problem, stem in FILMSTRIPS:
        target = os.path.join(out, stem + ".png")
        for old in (target, os.path.join(out, stem + ".provenance.tex")):
            if os.path.exists(old):
                os.remove(old)
        if not os.path.exists(records("baselines")):
            continue
        code = run([os.path.join(HERE, "fig_filmstrip.py"), records("baselines"), "--problem", problem,
                    "--anthroplan", a.anthroplan, "-o", target])
        if code == 1:  # no solved run of that problem: the paper leaves the picture out
            continue
        status = status or code
    for problem, group, stem in CSPACE_FIGURES:
        target = os.path.join(out, stem + ".png")
        if os.path.exists(target):
            os.remove(target)
        with tempfile.TemporaryDirectory() as tmp:
            plan = subprocess.run([a.anthroplan, "plan", os.path.join(ROOT, "data", "problems", problem + ".yaml"),
                                   "-o", os.path.join(tmp, "result.json"), "--dump-cspace", os.path.join(tmp, "dump"),
                                   "--smooth", "none", "--threads", "1", "--quiet"], cwd=ROOT).returncode
            if plan != 0:
                print(f"paper_artifacts: anthroplan plan {problem} exited {plan}: {stem} skipped", file=sys.stderr)
                status = status or plan
                continue
            code = run([os.path.join(HERE, "cspace_pictures.py"), os.path.join(tmp, "dump"), "-o",
                        os.path.join(tmp, "pictures"), "--group", str(group), "--slices", "4"])
            if code != 0:
                status = status or code
                continue
            shutil.copyfile(os.path.join(tmp, "pictures", f"group_{group:02d}.png"), target)
    return status


if __name__ == "__main__":
    sys.exit(main())

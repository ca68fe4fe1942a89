#!/usr/bin/python3
"""The numbers and sentences that the paper's text cites, as LaTeX macros computed from the ablation records,
so that no number in the text is typed: out/ablations/PROFILE/NAME/records.jsonl -> numbers.tex.

Usage: paper_numbers.py DIR [--tex OUT.tex] [--md OUT.md] [--check]

DIR is out/ablations/PROFILE (one folder per ablation, each with records.jsonl); ablations without records
are left out and their macros say "not run". For every ablation NAME (CamelCase in the macro names:
Grouping, Clearance, Smoothing, Parameter, Linkage, Resolution, Search, BranchOrder, Baselines):

    \\NAMERuns, \\NAMEProblems, \\NAMESeeds     runs, problems and seeds of its records
    \\NAMESummary                              per setting: solved/runs, median time (s), median paired ratio
    \\NAMEMostSolved, \\NAMEFastest            the setting(s) with the most runs solved; with the least
                                               median time ratio against the baseline (paired)
    \\NAMEProvenance                           the provenance line of its records
and \\Profile, \\TotalRuns, \\TimeLimits, \\Provenance, \\ProblemDofs (each problem group's DOFs), \\DofRange, the
defaults as the records state them (\\DefaultResolution, \\DefaultClearance, ...); for the baselines \\BaselinesFaster, \\BaselinesSlower,
\\BaselinesOnlyOurs, \\BaselinesOnlyOmpl, \\BaselinesNoneSolved (problem counts), \\BaselinesCompared,
\\BaselinesSlowerList, \\BaselinesFasterList, \\BaselinesOnlyOursList, \\MbmRuns, \\MbmSummary (the
MotionBenchMaker problems of the baselines sweep, per planner); \\SmoothingRejected (per method);
\\SearchLazySamePaths; \\LinkageSameBase; \\ClearanceRelaxed, \\ClearanceGroupsAtAsked (per clearance asked: runs
relaxed below it, searched groups that kept it); \\PlannerRuns, \\RunsWithBacktracks, \\RunsWithRepairs (anthroplan's
runs over every ablation, and those that backtracked or were repaired). --md writes the same as a Markdown list. Deterministic; --check
compares existing files with what the records give (exit 1 on a mismatch).
"""
import argparse
import os
import sys

import ablation_common as ac
import table_baselines_by_problem

ABLATIONS = [  # (folder, macro stem, baseline label, setting order)
    ("grouping", "Grouping", "2", ac.SETTING_ORDERS["grouping"]),
    ("clearance", "Clearance", "2", ac.SETTING_ORDERS["clearance"]),
    ("smoothing", "Smoothing", "none", ac.SETTING_ORDERS["smoothing"]),
    ("parameter", "Parameter", "nontemporal", ac.SETTING_ORDERS["parameter"]),
    ("linkage", "Linkage", "own_links", ac.SETTING_ORDERS["linkage"]),
    ("resolution", "Resolution", "32", ac.SETTING_ORDERS["resolution"]),
    ("search", "Search", "regions-eager", ac.SETTING_ORDERS["search"]),
    ("branch_order", "BranchOrder", "right-left-head", ac.SETTING_ORDERS["branch_order"]),
    ("baselines", "Baselines", "cgroups", ()),
]


def listing(items):
    items = list(items)
    if not items:
        return "none"
    if len(items) == 1:
        return items[0]
    return ", ".join(items[:-1]) + " and " + items[-1]


def setting_records(name, records):
    """The baselines' planners play the part of settings."""
    if name == "baselines":
        return [(w, dict(r, run=dict(r["run"], setting=r["run"]["planner"], planner="any"))) for w, r in records]
    return records


def summarize(name, stem, baseline, order, records):
    out = {}
    recs = setting_records(name, records)
    settings = ac.by_setting(recs, order)
    out[stem + "Runs"] = str(len(records))
    out[stem + "Problems"] = str(len({r["run"]["problem"] for _, r in records}))
    out[stem + "Seeds"] = str(len({r["run"]["seed"] for _, r in records}))
    parts, solved, ratios = [], {}, {}
    for label, rs in settings.items():
        ok = [r for r in rs if ac.succeeded(r)]
        solved[label] = len(ok)
        t = ac.median([ac.time_to_solution(r) for r in ok])
        text = f"{label}: {len(ok)}/{len(rs)} solved, median {ac.sig(t)} s" if t is not None else \
            f"{label}: {len(ok)}/{len(rs)} solved"
        if label != baseline and baseline in settings:
            ratio = ac.median(ac.paired_ratios(recs, label, baseline))
            if ratio is not None:
                ratios[label] = ratio
                text += f" ({ac.sig(ratio)}× {baseline}, paired)"
        elif label == baseline:
            ratios[label] = 1.0
        parts.append(text)
    out[stem + "Summary"] = "; ".join(parts)
    best = max(solved.values()) if solved else 0
    out[stem + "MostSolved"] = listing(l for l in settings if solved[l] == best)
    if ratios:
        lowest = min(ratios.values())
        out[stem + "Fastest"] = listing(l for l in settings if l in ratios and ratios[l] == lowest)
    else:
        out[stem + "Fastest"] = "none (no paired runs)"
    return out


def baseline_numbers(records):
    out = {}
    rows = table_baselines_by_problem.compare(records)
    verdicts = {}
    for problem, _, _, _, _, verdict in rows:
        verdicts.setdefault(verdict, []).append(problem)
    out["BaselinesFaster"] = str(len(verdicts.get("faster", [])))
    out["BaselinesSlower"] = str(len(verdicts.get("slower", [])))
    out["BaselinesOnlyOurs"] = str(len(verdicts.get("only anthroplan solved", [])))
    out["BaselinesOnlyOmpl"] = str(len(verdicts.get("only OMPL solved", [])))
    out["BaselinesNoneSolved"] = str(len(verdicts.get("none solved", [])))
    out["BaselinesCompared"] = str(len(rows))
    out["BaselinesSlowerList"] = listing(verdicts.get("slower", []))
    out["BaselinesFasterList"] = listing(verdicts.get("faster", []))
    out["BaselinesOnlyOursList"] = listing(verdicts.get("only anthroplan solved", []))
    out["BaselinesOnlyOmplList"] = listing(verdicts.get("only OMPL solved", []))
    out["BaselinesPlanners"] = listing(sorted({r["run"]["planner"] for _, r in records} - {"cgroups"}))
    mbm = [(w, r) for w, r in records if "baxter" in ac.problem_group(r["run"]["problem"])]
    out["MbmRuns"] = str(len(mbm))
    parts = []
    for planner, rs in ac.by_key(mbm, lambda r: r["run"]["planner"]).items():
        ok = [r for r in rs if ac.succeeded(r)]
        t = ac.median([ac.time_to_solution(r) for r in ok])
        parts.append(f"{planner} {len(ok)}/{len(rs)}" + (f" (median {ac.sig(t)} s)" if t is not None else ""))
    out["MbmSummary"] = "; ".join(parts) if parts else "no MotionBenchMaker problems in these records"
    return out


DEFAULTS = [  # (macro, settings key, format)
    ("DefaultJointsPerGroup", "joints_per_group", str), ("DefaultResolution", "resolution", str),
    ("DefaultClearance", "clearance_cells", str), ("DefaultBacktracks", "backtrack_budget", str),
    ("DefaultCertifyStep", "certify_step", "{:g}".format), ("DefaultPlaybackStep", "playback_step", "{:g}".format),
    ("DefaultSafetyDistance", "safety_distance_m", "{:g}".format), ("DefaultSmooth", "smooth", str),
    ("DefaultSearch", "search", str), ("DefaultEvaluation", "evaluation", str), ("DefaultParameter", "parameter", str),
    ("DefaultLinkage", "first_group_linkage", str),
]


def defaults_and_problems(every):
    """The default settings as the records of the planner's baseline runs state them (the baselines sweep's
    cgroups runs), and each problem's DOF count (the joint names of its trajectory)."""
    out = {}
    base = [r for _, r in every if r["run"]["planner"] == "cgroups" and r["run"]["setting"] == "default"
            and isinstance(r.get("settings"), dict)]
    for macro, key, fmt in DEFAULTS:
        vals = sorted({str(fmt(r["settings"][key])) for r in base if r["settings"].get(key) is not None})
        out[macro] = listing(vals) if vals else "unknown"
    dofs = {}
    for _, r in every:
        names = ac.get(r, "joint_trajectory.joint_names")
        if names:
            dofs.setdefault(ac.problem_group(r["run"]["problem"]), set()).add(len(names))
    out["ProblemDofs"] = listing(f"{p} ({'/'.join(map(str, sorted(n)))})" for p, n in sorted(dofs.items()))
    figures = sorted({n for v in dofs.values() for n in v})
    out["DofRange"] = (f"{figures[0]} to {figures[-1]}" if len(figures) > 1 else str(figures[0])) if figures else "unknown"
    return out


def numbers(directory):
    values = {}
    every, paths, limits = [], [], set()
    for name, stem, baseline, order in ABLATIONS:
        path = os.path.join(directory, name, "records.jsonl")
        if not os.path.exists(path):
            for k in ("Runs", "Problems", "Seeds"):
                values[stem + k] = "0"
            for k in ("Summary", "MostSolved", "Fastest", "Provenance"):
                values[stem + k] = "not run"
            continue
        records = ac.load_records([path])
        every += records
        paths.append(path)
        limits |= {ac.get(r, "settings.time_limit_s") for _, r in records if ac.get(r, "settings.time_limit_s")}
        values.update(summarize(name, stem, baseline, order, records))
        values[stem + "Provenance"] = ac.provenance(records, [path], "paper_numbers.py")
        if name == "baselines":
            values.update(baseline_numbers(records))
        if name == "smoothing":
            parts = []
            for label, rs in ac.by_setting(records, order).items():
                ok = [r for r in rs if ac.succeeded(r)]
                rejected = sum(1 for r in ok if "rejected" in (ac.get(r, "smoothing.method") or ""))
                parts.append(f"{label} {rejected}/{len(ok)}")
            values["SmoothingRejected"] = "; ".join(parts)
        if name == "clearance":
            relaxed, kept = [], []
            for label, rs in ac.by_setting(records, order).items():
                ok = [r for r in rs if ac.succeeded(r)]
                asked = ac.get(rs[0], "settings.clearance_cells")
                least = [c for c in (ac.clearance_achieved_cells(r) for r in ok) if c is not None]
                used = [g["clearance_cells_used"] for r in ok for g in ac.searched_groups(r)
                        if isinstance(g.get("clearance_cells_used"), int) and g["clearance_cells_used"] >= 0]
                relaxed.append(f"{label}: {sum(1 for c in least if asked is not None and c < asked)}/{len(least)}")
                kept.append(f"{label}: {sum(1 for u in used if asked is not None and u >= asked)}/{len(used)}")
            values["ClearanceRelaxed"] = "; ".join(relaxed)
            values["ClearanceGroupsAtAsked"] = "; ".join(kept)
        if name == "search":
            import table_search
            same = ac.paired_same(records, "cells-lazy", "cells-eager", table_search.group_paths)
            values["SearchLazySamePaths"] = f"{same[0]}/{same[1]}"
        if name == "linkage":
            import table_linkage
            parts = []
            for label in order[1:]:
                same = ac.paired_same(records, label, "own_links", table_linkage.base_path)
                parts.append(f"{label} {same[0]}/{same[1]}")
            values["LinkageSameBase"] = "; ".join(parts)
    for key in ("BaselinesFaster", "BaselinesSlower", "BaselinesOnlyOurs", "BaselinesOnlyOmpl", "BaselinesNoneSolved",
                "BaselinesCompared"):
        values.setdefault(key, "0")
    for key in ("BaselinesSlowerList", "BaselinesFasterList", "BaselinesOnlyOursList", "BaselinesOnlyOmplList",
                "BaselinesPlanners"):
        values.setdefault(key, "none")
    values.setdefault("MbmRuns", "0")
    values.setdefault("MbmSummary", "no MotionBenchMaker problems in these records")
    values.setdefault("SmoothingRejected", "not run")
    values.setdefault("SearchLazySamePaths", "not run")
    values.setdefault("LinkageSameBase", "not run")
    values.update(defaults_and_problems(every))
    ours = [r for _, r in every if r["run"]["planner"] == "cgroups" and r.get("counts")]
    values["PlannerRuns"] = str(len(ours))
    values["RunsWithBacktracks"] = str(sum(1 for r in ours if (ac.get(r, "counts.backtracks") or 0) > 0))
    values["RunsWithRepairs"] = str(sum(1 for r in ours if (ac.get(r, "metrics.repairs") or 0) > 0))
    values.setdefault("ClearanceRelaxed", "not run")
    values.setdefault("ClearanceGroupsAtAsked", "not run")
    values["Profile"] = os.path.basename(os.path.normpath(directory))
    values["TotalRuns"] = str(len(every))
    values["TimeLimits"] = listing(f"{t:g} s" for t in sorted(limits)) if limits else "unknown"
    values["Provenance"] = ac.provenance(every, paths, "paper_numbers.py") if every else "no records"
    return values


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("directory", help="out/ablations/PROFILE")
    ap.add_argument("--tex")
    ap.add_argument("--md")
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args(argv)
    try:
        values = numbers(a.directory)
    except ac.RecordError as e:
        print(f"paper_numbers: {e}", file=sys.stderr)
        return 2
    tex = ["% Generated from result records by analysis/paper_numbers.py; do not edit: regenerate."]
    tex += [f"\\newcommand{{\\{k}}}{{{ac.latex_escape(v, breaks=k.endswith(('Provenance', 'List')))}}}" for k, v in sorted(values.items())]
    md = [f"- `\\{k}`: {v}" for k, v in sorted(values.items())]
    outputs = [(a.tex, "\n".join(tex) + "\n")] if a.tex or not a.md else []
    if a.md:
        outputs.append((a.md, "\n".join(md) + "\n"))
    return ac.write_or_check(outputs, a.check, "paper_numbers")


if __name__ == "__main__":
    sys.exit(main())

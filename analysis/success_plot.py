#!/usr/bin/python3
"""Plots the share of runs solved within a time budget, per planner, from a sweep's records (PNG and PDF).

Usage: success_plot.py RECORDS.jsonl [RECORDS.jsonl ...] [-o success.png] [--by-problem] [--budgets 0.5,1,5,10]
                       [--time-limit S] [--title TEXT]

A run succeeds within budget b (s) iff its status is "solved", its trajectory is certified, and its time to
solution (times_s.total: the whole time, planning, smoothing and certifying, as sweep_table.py counts it) is at
most b. Every other run -- not solved, not certified, crashed -- counts as a failure at every budget, so each
curve is (runs solved and certified within b) / (all runs of that planner). One curve per planner (per planner
and setting label where the records hold several settings), over all problems of the records; with
--by-problem one panel per problem group (a MotionBenchMaker set is one group, each shipped problem its own).

The x axis is logarithmic. By default the curves are exact step functions from just below the shortest
successful time up to the time limit (--time-limit, else the largest settings.time_limit_s of the records; at
least the longest successful time, since smoothing may end after the limit); with --budgets only those
budgets are evaluated and drawn as points joined by lines. Writes STEM.png and STEM.pdf for -o STEM.png (or
STEM.pdf, or STEM), each first to a temporary file that is then renamed. Exit 0 written, 2 bad input (a
malformed record is named by file and line).
"""
import argparse
import bisect
import collections
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from records import RecordError, load_records, succeeded, time_limit, time_to_solution  # noqa: E402

ALL_PROBLEMS = "all problems"


def problem_group(problem):
    """The panel of a problem label: a MotionBenchMaker problem "SET/0001" belongs to SET."""
    return problem.split("/")[0]


def success_curves(records, by_problem=False):
    """{panel: {curve label: (number of runs, sorted times to solution of the successful runs)}}.

    records: [(where, record)] as load_records returns them.
    """
    several_settings = len({r["run"]["setting"] for _, r in records}) > 1
    curves = collections.defaultdict(lambda: collections.defaultdict(lambda: [0, []]))
    for _, r in records:
        run = r["run"]
        panel = problem_group(run["problem"]) if by_problem else ALL_PROBLEMS
        label = run["planner"] + (f" [{run['setting']}]" if several_settings else "")
        curve = curves[panel][label]
        curve[0] += 1
        if succeeded(r):
            curve[1].append(time_to_solution(r))
    return {panel: {label: (n, sorted(times)) for label, (n, times) in sorted(by_label.items())}
            for panel, by_label in sorted(curves.items())}


def fractions(n_runs, sorted_times, budgets):
    """The share of n_runs runs solved within each budget, given the successful runs' sorted times."""
    return [bisect.bisect_right(sorted_times, b) / n_runs for b in budgets]


def default_budgets(curves, limit):
    """Budgets (s) for exact step curves: a log grid from below the shortest success to the limit, plus every
    successful time itself (where the curves step)."""
    times = sorted({t for by_label in curves.values() for _, ts in by_label.values() for t in ts})
    positive = [t for t in times if t > 0]
    hi = max([x for x in (limit, times[-1] if times else None) if x is not None] or [1.0])
    lo = positive[0] / 1.25 if positive else hi / 100
    lo = min(lo, hi / 10)
    grid = [lo * (hi / lo) ** (i / 199) for i in range(200)]
    return sorted(set(grid) | set(t for t in times if lo <= t <= hi))


def parse_budgets(text):
    try:
        budgets = sorted({float(b) for b in text.split(",") if b.strip()})
    except ValueError:
        budgets = []
    if not budgets or not all(b > 0 and math.isfinite(b) for b in budgets):
        raise argparse.ArgumentTypeError(f"expected positive numbers (s) separated by commas, got {text!r}")
    return budgets


def output_paths(output):
    stem, ext = os.path.splitext(output)
    if ext.lower() not in (".png", ".pdf"):
        stem = output
    return stem + ".png", stem + ".pdf"


def plot(curves, budgets, stepped, limit, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = list(curves)
    ncols = min(3, len(panels))
    nrows = math.ceil(len(panels) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.0 * ncols, 3.6 * nrows), squeeze=False,
                             sharex=True, sharey=True)
    labels = sorted({label for by_label in curves.values() for label in by_label})
    colours = {label: plt.get_cmap("tab10")(i % 10) for i, label in enumerate(labels)}
    single = len(panels) == 1
    for ax, panel in zip(axes.flat, panels):
        counts = sorted({n for n, _ in curves[panel].values()})
        for label, (n, times) in curves[panel].items():
            ys = fractions(n, times, budgets)
            style = dict(drawstyle="steps-post") if stepped else dict(marker="o")
            ax.plot(budgets, ys, color=colours[label], label=f"{label} ({n} runs)" if single else label, **style)
        if limit is not None:
            ax.axvline(limit, color="grey", linestyle=":", linewidth=1)
        ax.set_xscale("log")
        ax.set_ylim(-0.02, 1.02)
        runs = f"{counts[0]}" if len(counts) == 1 else f"{counts[0]}-{counts[-1]}"
        ax.set_title(panel if single else f"{panel} ({runs} runs per curve)", fontsize="medium")
        ax.grid(True, which="major", color="lightgrey", linewidth=0.5)
    spare = list(axes.flat[len(panels):])
    for ax in spare:
        ax.axis("off")
    handles = [plt.Line2D([], [], color=colours[label]) for label in labels]
    if single:
        axes[0, 0].legend(fontsize="small", loc="best")
    elif spare:
        spare[0].legend(handles, labels, loc="center", fontsize="small")
    else:
        fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 4), fontsize="small")
    for i, ax in enumerate(axes.flat):
        if i < len(panels) and i + ncols >= len(panels):  # the lowest panel of its column: label the budget axis
            ax.xaxis.set_tick_params(labelbottom=True)
            ax.set_xlabel("time budget (s)")
    for ax in axes[:, 0]:
        ax.set_ylabel("solved and certified")
    if title:
        fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.06 if len(panels) > 1 and not spare else 0, 1, 1))
    return fig


def save(fig, paths):
    """Writes the figure to each path through a temporary file in the same folder, then renames them all."""
    temps = []
    umask = os.umask(0)
    os.umask(umask)
    try:
        for path in paths:
            fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)), prefix=".success_plot.")
            os.close(fd)
            temps.append(tmp)
            os.chmod(tmp, 0o666 & ~umask)
            fig.savefig(tmp, format=os.path.splitext(path)[1][1:], dpi=150)
        for tmp, path in zip(temps, paths):
            os.replace(tmp, path)
    finally:
        for tmp in temps:
            if os.path.exists(tmp):
                os.remove(tmp)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("records", nargs="+", help="records.jsonl files of sweeps (run_sweep.py)")
    ap.add_argument("-o", "--output", default="success.png", help="STEM.png: writes STEM.png and STEM.pdf")
    ap.add_argument("--by-problem", action="store_true", help="one panel per problem group")
    ap.add_argument("--budgets", type=parse_budgets, help="comma-separated budgets (s) instead of exact steps")
    ap.add_argument("--time-limit", type=float, help="the sweep's time limit (s); default: from the records")
    ap.add_argument("--title")
    a = ap.parse_args(argv)
    try:
        records = load_records(a.records)
    except RecordError as e:
        print(f"success_plot: {e}", file=sys.stderr)
        return 2
    if not records:
        print(f"success_plot: no records in {', '.join(a.records)}", file=sys.stderr)
        return 2
    limit = a.time_limit if a.time_limit is not None else time_limit(records)
    curves = success_curves(records, a.by_problem)
    budgets = a.budgets or default_budgets(curves, limit)
    paths = output_paths(a.output)
    try:
        save(plot(curves, budgets, a.budgets is None, limit, a.title), paths)
    except OSError as e:
        print(f"success_plot: {e.filename or a.output}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

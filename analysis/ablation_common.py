"""Shared by the ablation tables and figures (analysis/table_*.py, analysis/fig_*.py): statistics over result
records, the Markdown and LaTeX (booktabs) writers, the provenance line and the --check mode.

Everything here reads records as analysis/records.py loads them ([(where, record)]); nothing reads anything
else, except the sweep's provenance log (experiments/run_ablations.py: provenance.jsonl beside records.jsonl),
which the provenance line quotes when the records themselves carry no commit or machine.

Statistics: a column is the median of its values over the runs of one setting with the interquartile range
[q1, q3] beside it, quartiles by linear interpolation between order statistics (numpy's default, statistics'
"inclusive" method); one value gives q1 = median = q3. Quality metrics (length, clearance, smoothness) and the
time are over the runs that succeeded (solved and certified, records.succeeded); counts of work (cells, collision
checks, backtracks) over every run that reports them. A paired ratio compares each run with the run of the
baseline setting on the same problem and seed (both succeeded): the median [IQR] of those ratios.

Deterministic: the same records give byte-identical output (no dates, no absolute times), so that --check can
compare a checked-in table with what its records give now.
"""
import argparse
import collections
import difflib
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from records import RecordError, is_number, load_records, succeeded, time_to_solution  # noqa: E402,F401
from success_plot import problem_group  # noqa: E402,F401

ANALYSIS = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(ANALYSIS)


# ---------------------------------------------------------------------------------------------------- statistics

def quartiles(values):
    """(q1, median, q3) of the values, linear interpolation (numpy.percentile's default); None when empty."""
    xs = sorted(v for v in values if v is not None)
    if not xs:
        return None
    if len(xs) == 1:
        return (xs[0], xs[0], xs[0])
    q1, q2, q3 = statistics.quantiles(xs, n=4, method="inclusive")
    return (q1, q2, q3)


def median(values):
    q = quartiles(values)
    return None if q is None else q[1]


def get(record, path, default=None):
    """record["a"]["b"]... for path "a.b...", or default where any step is missing or None."""
    v = record
    for key in path.split("."):
        if not isinstance(v, dict) or v.get(key) is None:
            return default
        v = v[key]
    return v


def mm(metres):
    """Metres to millimetres (None stays None): the tables give clearances in mm."""
    return None if metres is None else 1000.0 * metres


def searched_groups(record):
    """The groups of a record that searched a grid (classified cells): straight-line guesses did not."""
    return [g for g in record.get("groups") or [] if (g.get("cells_classified") or 0) > 0]


def clearance_achieved_cells(record):
    """The least clearance (cells) that a searched group's path kept, after relaxation; None if none searched."""
    used = [g["clearance_cells_used"] for g in searched_groups(record)
            if is_number(g.get("clearance_cells_used")) and g["clearance_cells_used"] >= 0]
    return min(used) if used else None


def raw_metric(record, name):
    """The planner's own path's metric (before smoothing): smoothing.raw_metrics, else the record's metrics."""
    v = get(record, "smoothing.raw_metrics." + name)
    return v if v is not None else get(record, "metrics." + name)


def base_path_length_m(record):
    """Length (m) of the first group's path in the plane (its first two axes: base_x, base_y); None without."""
    groups = record.get("groups") or []
    if not groups or groups[0].get("branch") != "base" or not groups[0].get("path"):
        return None
    pts = groups[0]["path"]
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:]))


# Each ablation's setting labels (experiments/ablations/*/NAME.yaml) in the order its tables and figures show
# them; the first is its baseline where paper_numbers.py compares against one.
SETTING_ORDERS = {
    "grouping": ("1", "2", "3"),
    "clearance": ("0", "1", "2", "3", "4"),
    "smoothing": ("none", "shortcut", "nlopt", "ompl", "ompl-safety"),
    "parameter": ("nontemporal", "temporal"),
    "linkage": ("own_links", "full_torso", "upright_thickness", "minimum_dimension"),
    "resolution": ("16", "24", "32", "48", "64"),
    "search": ("regions-eager", "cells-eager", "cells-lazy"),
    "branch_order": ("right-left-head", "left-right-head", "head-right-left"),
}


def by_setting(records, order=()):
    """{setting label: [record]} with the labels in `order` first (those present), then the others sorted."""
    groups = collections.defaultdict(list)
    for _, r in records:
        groups[r["run"]["setting"]].append(r)
    labels = [l for l in order if l in groups] + sorted(l for l in groups if l not in order)
    return collections.OrderedDict((l, groups[l]) for l in labels)


def by_key(records, key):
    """{key(record): [record]} in sorted key order."""
    groups = collections.defaultdict(list)
    for _, r in records:
        groups[key(r)].append(r)
    return collections.OrderedDict((k, groups[k]) for k in sorted(groups))


def paired_ratios(records, label, baseline, value=time_to_solution):
    """value(run) / value(baseline run) over the (problem, planner, seed) where both succeeded and the
    baseline's value is positive."""
    runs = {}
    for _, r in records:
        run = r["run"]
        runs[(run["problem"], run["planner"], run["seed"], run["setting"])] = r
    out = []
    for (problem, planner, seed, setting), r in sorted(runs.items()):
        if setting != label:
            continue
        b = runs.get((problem, planner, seed, baseline))
        if b is None or not succeeded(r) or not succeeded(b):
            continue
        vr, vb = value(r), value(b)
        if vr is not None and vb is not None and vb > 0:
            out.append(vr / vb)
    return out


def paired_same(records, label, baseline, key):
    """(same, compared): runs of `label` whose key(record) equals the baseline run's (same problem, planner,
    seed), both succeeded."""
    runs = {}
    for _, r in records:
        run = r["run"]
        runs[(run["problem"], run["planner"], run["seed"], run["setting"])] = r
    same = compared = 0
    for (problem, planner, seed, setting), r in sorted(runs.items()):
        if setting != label:
            continue
        b = runs.get((problem, planner, seed, baseline))
        if b is None or not succeeded(r) or not succeeded(b):
            continue
        compared += 1
        same += key(r) == key(b)
    return same, compared


# ---------------------------------------------------------------------------------------------------- formatting

def sig(v, digits=3):
    """A number with `digits` significant digits, plain (no exponent) between 1e-4 and 1e6."""
    if v is None:
        return "-"
    if v == 0:
        return "0"
    if not math.isfinite(v):
        return str(v)
    mag = math.floor(math.log10(abs(v)))
    if mag >= 6 or mag < -4:
        return f"{v:.{digits - 1}e}"
    decimals = max(0, digits - 1 - mag)
    return f"{v:.{decimals}f}"


def count(v):
    """A count of work: 1234 -> 1234, 12345 -> 12.3k, 1234567 -> 1.23M."""
    if v is None:
        return "-"
    if abs(v) < 10000:
        return f"{v:.0f}" if float(v).is_integer() else sig(v)
    if abs(v) < 1e6:
        return sig(v / 1e3) + "k"
    return sig(v / 1e6) + "M"


class Cell:
    """A table cell: a median with its IQR, a fraction, or plain text; rendered for Markdown or LaTeX."""

    def __init__(self, text, iqr=None):
        self.text, self.iqr = text, iqr

    def markdown(self):
        return self.text if self.iqr is None else f"{self.text} [{self.iqr[0]}, {self.iqr[1]}]"

    def latex(self):
        t = latex_escape(self.text)
        if self.iqr is None:
            return t
        iqr = f"{{\\scriptsize[{latex_escape(self.iqr[0])}, {latex_escape(self.iqr[1])}]}}"
        return f"\\begin{{tabular}}[t]{{@{{}}r@{{}}}}{t}\\\\{iqr}\\end{{tabular}}"  # the IQR under the median


def stat_cell(values, fmt=sig):
    """Median [q1, q3] of the values; "x (1 run)" for one value (no spread to show); "-" when there are none."""
    xs = [v for v in values if v is not None]
    q = quartiles(xs)
    if q is None:
        return Cell("-")
    if len(xs) == 1:
        return Cell(f"{fmt(q[1])} (1 run)")
    return Cell(fmt(q[1]), (fmt(q[0]), fmt(q[2])))


def fraction_cell(k, n):
    return Cell(f"{k}/{n}" if n else "-")


def latex_escape(text, breaks=False):
    """Text for LaTeX: special characters escaped; with `breaks`, a line may break after each "/" and "_"
    (paths, problem names)."""
    out = str(text)
    for a, b in (("\\", "\\textbackslash{}"), ("&", "\\&"), ("%", "\\%"), ("_", "\\_"), ("#", "\\#"),
                 ("$", "\\$"), ("{", "\\{"), ("}", "\\}"), ("~", "\\textasciitilde{}"), ("^", "\\textasciicircum{}")):
        out = out.replace(a, b)
    out = out.replace("<=", "$\\le$").replace(">=", "$\\ge$").replace("×", "$\\times$")
    if breaks:
        out = out.replace("/", "/\\allowbreak{}").replace("\\_", "\\_\\allowbreak{}")
    return out


def header_cell(text, align="r"):
    """A column header, broken over two lines at the space nearest its middle when it is long."""
    words = str(text).split(" ")
    if len(text) <= 10 or len(words) < 2:
        return latex_escape(text)
    best = min(range(1, len(words)), key=lambda i: abs(len(" ".join(words[:i])) - len(" ".join(words[i:]))))
    lines = latex_escape(" ".join(words[:best])) + "\\\\" + latex_escape(" ".join(words[best:]))
    return f"\\begin{{tabular}}[b]{{@{{}}{align}@{{}}}}{lines}\\end{{tabular}}"


class Table:
    """A header, rows of cells (str or Cell), an optional note and the provenance line."""

    def __init__(self, header, rows, note="", provenance="", align=None):
        self.header, self.rows, self.note, self.provenance = header, rows, note, provenance
        self.align = align or ("l" + "r" * (len(header) - 1))

    @staticmethod
    def _cell(c):
        return c if isinstance(c, Cell) else Cell(str(c))

    def markdown(self, title=None):
        out = []
        if title:
            out += [f"**{title}**", ""]
        out.append("| " + " | ".join(self.header) + " |")
        out.append("|" + "|".join("---" if a == "l" else "---:" for a in self.align) + "|")
        for row in self.rows:
            out.append("| " + " | ".join(self._cell(c).markdown().replace("|", "\\|") for c in row) + " |")
        out.append("")
        if self.note:
            out += [self.note, ""]
        if self.provenance:
            out.append(f"_Provenance: {self.provenance}_")
        return "\n".join(out).rstrip("\n") + "\n"

    def latex(self):
        out = ["% Generated from result records by analysis/ (ablation_common.py); do not edit: regenerate.",
               "\\providecommand{\\fittable}[1]{#1}",
               "\\setlength{\\tabcolsep}{3pt}",
               "\\fittable{%",
               "\\begin{tabular}{" + self.align + "}", "\\toprule",
               " & ".join(header_cell(h, a) for h, a in zip(self.header, self.align)) + " \\\\", "\\midrule"]
        for row in self.rows:
            if row == "midrule":
                out.append("\\midrule")
                continue
            out.append(" & ".join(self._cell(c).latex() for c in row) + " \\\\")
        out += ["\\bottomrule", "\\end{tabular}}"]
        if self.note:
            out += ["", "\\par\\smallskip{\\raggedright\\footnotesize " + latex_escape(self.note) + "\\par}"]
        if self.provenance:
            out += ["", "\\par\\smallskip{\\raggedright\\scriptsize\\emph{Provenance:} " +
                    latex_escape(self.provenance, breaks=True) + "\\par}"]
        return "\n".join(out) + "\n"


# ---------------------------------------------------------------------------------------------------- provenance

def _distinct(values):
    return sorted({v for v in values if v})


def provenance_log(record_paths):
    """The entries of each records file's provenance log (provenance.jsonl beside it), in order."""
    entries = []
    for path in record_paths:
        log = os.path.join(os.path.dirname(os.path.abspath(path)), "provenance.jsonl")
        if not os.path.exists(log):
            continue
        with open(log) as f:
            for line in f:
                line = line.strip()
                if line:
                    try:
                        entries.append(json.loads(line))
                    except ValueError:
                        pass
    return entries


def describe_commit(entry):
    c = entry.get("commit")
    if not c:
        return None
    return c[:12] + (" with uncommitted changes" if entry.get("dirty") else "")


def provenance(records, record_paths, script):
    """One line: the records (files, runs, planners, seeds), the commit and machine they came from (from the
    records when they say, else from the sweep's provenance log, else unknown) and the script that made this."""
    recs = [r for _, r in records]
    commits = _distinct(get(r, "commit") or get(r, "run.commit") or get(r, "provenance.commit") for r in recs)
    machines = _distinct(get(r, "machine") or get(r, "run.machine") or get(r, "provenance.machine") for r in recs)
    log = provenance_log(record_paths)
    if commits:
        commit = ", ".join(c[:12] for c in commits)
    elif log and _distinct(describe_commit(e) for e in log):
        commit = "not in the records; sweep log: " + "; ".join(_distinct(describe_commit(e) for e in log))
    else:
        commit = "unknown (not in the records)"
    if machines:
        machine = "; ".join(machines)
    elif log and _distinct(e.get("machine") for e in log):
        machine = "not in the records; sweep log: " + "; ".join(_distinct(e.get("machine") for e in log))
    else:
        machine = "unknown (not in the records)"
    binaries = _distinct((e.get("anthroplan_sha256") or "")[:12] for e in log)
    planners = _distinct(r["run"]["planner"] for r in recs)
    seeds = sorted({r["run"]["seed"] for r in recs})
    problems = {r["run"]["problem"] for r in recs}
    paths = ", ".join(os.path.relpath(p, ROOT) if os.path.abspath(p).startswith(ROOT + os.sep) else p
                      for p in record_paths)
    def n(k, word):
        return f"{k} {word}" + ("" if k == 1 else "s")
    parts = [f"{n(len(recs), 'run')} ({n(len(problems), 'problem')}; {'seed' if len(seeds) == 1 else 'seeds'} "
             f"{', '.join(map(str, seeds))}; {'planner' if len(planners) == 1 else 'planners'} {', '.join(planners)}) "
             f"from {paths}",
             f"commit: {commit}", f"machine: {machine}"]
    if binaries:
        parts.append("anthroplan binary sha256: " + ", ".join(binaries))
    parts.append(f"made by analysis/{script}")
    return "; ".join(parts) + "."


# ---------------------------------------------------------------------------------------------------- command line

def argument_parser(description):
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("records", nargs="+", help="records.jsonl of the ablation's sweep (run_sweep.py)")
    ap.add_argument("--md", help="write the Markdown table here")
    ap.add_argument("--tex", help="write the LaTeX (booktabs) table here")
    ap.add_argument("--check", action="store_true",
                    help="write nothing: compare the files of --md/--tex with what the records give; exit 1 on a mismatch")
    return ap


def write_or_check(outputs, check, prog):
    """outputs: [(path or None, text)]. Writes each (stdout when no path is given), or with `check` compares
    each existing file with the text. Returns the exit status: 0, 1 (a file differs or is missing)."""
    given = [(p, t) for p, t in outputs if p]
    if check and any(p == "-" for p, _ in given):
        print(f"{prog}: --check compares files; '-' (stdout) is not one", file=sys.stderr)
        return 2
    if check:
        if not given:
            print(f"{prog}: --check needs --md and/or --tex (the files to compare)", file=sys.stderr)
            return 2
        status = 0
        for path, text in given:
            try:
                with open(path) as f:
                    old = f.read()
            except OSError as e:
                print(f"{prog}: {path}: {e.strerror}", file=sys.stderr)
                status = 1
                continue
            if old != text:
                diff = difflib.unified_diff(old.splitlines(), text.splitlines(), path, "from the records", lineterm="")
                print(f"{prog}: {path} does not match its records:", file=sys.stderr)
                print("\n".join(list(diff)[:40]), file=sys.stderr)
                status = 1
        return status
    if not given:
        sys.stdout.write(outputs[0][1])
        return 0
    for path, text in given:
        if path == "-":
            sys.stdout.write(text)
            continue
        if os.path.exists(path) and not os.path.isfile(path):  # a pipe or a device: written to, never replaced
            with open(path, "w") as f:
                f.write(text)
            continue
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    return 0


def table_main(argv, description, script, build, title):
    """The command line of a table script: build(records) -> Table."""
    a = argument_parser(description).parse_args(argv)
    prog = os.path.splitext(script)[0]
    try:
        records = load_records(a.records)
    except RecordError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return 2
    if not records:
        print(f"{prog}: no records in {', '.join(a.records)}", file=sys.stderr)
        return 2
    table = build(records)
    table.provenance = provenance(records, a.records, script)
    outputs = [(a.md, table.markdown(title))] if a.md or not a.tex else []
    if a.tex:
        outputs.append((a.tex, table.latex()))
    return write_or_check(outputs, a.check, prog)


# ---------------------------------------------------------------------------------------------------- common columns

def standard_columns(rs, records, label, baseline):
    """runs, solved and certified, time (s) of the successful runs, paired time ratio against the baseline,
    length (rad) and minimum clearance (mm) of the successful runs."""
    ok = [r for r in rs if succeeded(r)]
    ratio = Cell("1 (baseline)") if label == baseline else stat_cell(paired_ratios(records, label, baseline))
    return [str(len(rs)), fraction_cell(len(ok), len(rs)),
            stat_cell([time_to_solution(r) for r in ok]), ratio,
            stat_cell([get(r, "metrics.length_rad") for r in ok]),
            stat_cell([mm(get(r, "metrics.min_clearance_m")) for r in ok])]


STANDARD_HEADER = ["runs", "solved", "time (s)", "time / baseline", "length (rad)", "min clearance (mm)"]
STANDARD_NOTE = ("Median [interquartile range]. solved: solved and certified. time: the whole time (planning, smoothing, "
                 "certifying) of the solved runs; time / baseline: per problem and seed, against the baseline setting, "
                 "where both solved. length (joint space, all DOFs) and min clearance: of the returned trajectory of "
                 "the solved runs.")


def by_problem_table(records, order, what, key=lambda r: r["run"]["setting"]):
    """Rows: problem groups; columns: for each setting (or planner, with key), solved/runs and the median
    [IQR] time (s) of the solved runs."""
    labels = list(by_setting([(None, dict(r, run=dict(r["run"], setting=key(r)))) for _, r in records], order))
    groups = by_key(records, lambda r: problem_group(r["run"]["problem"]))
    header = ["problem group", "runs"]
    for label in labels:
        header += [f"{label}: solved", f"{label}: time (s)"]
    rows = []
    for group, rs in groups.items():
        row = [group, str(len(rs))]
        for label in labels:
            got = [r for r in rs if key(r) == label]
            ok = [r for r in got if succeeded(r)]
            row += [fraction_cell(len(ok), len(got)), stat_cell([time_to_solution(r) for r in ok])]
        rows.append(row)
    note = (f"Per problem group and {what}: solved and certified runs of all runs, and the median [interquartile "
            "range] of the whole time of the solved runs.")
    return Table(header, rows, note)


# ---------------------------------------------------------------------------------------------------- figures

def figure_main_args(description):
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("records", nargs="+", help="records.jsonl of the ablation's sweep (run_sweep.py)")
    ap.add_argument("-o", "--output", required=True, help="STEM.pdf or STEM.png: writes STEM.pdf and STEM.png")
    return ap


def load_or_exit(paths, prog):
    try:
        records = load_records(paths)
    except RecordError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        sys.exit(2)
    if not records:
        print(f"{prog}: no records in {', '.join(paths)}", file=sys.stderr)
        sys.exit(2)
    return records


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "legend.fontsize": 7,
                         "pdf.fonttype": 42, "svg.hashsalt": "anthroplan"})
    return plt


def log_axis(ax):
    """A logarithmic y axis labelled at 1, 2 and 5 times the powers of ten, in plain numbers."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    ax.set_yscale("log")
    lo, hi = ax.get_ylim()
    wide = lo > 0 and hi / lo > 300  # many decades: label the powers of ten only
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0,) if wide else (1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())


def add_provenance(fig, text):
    import textwrap
    fig.text(0.01, 0.005, "\n".join(textwrap.wrap("Provenance: " + text, 170)), fontsize=5.5, color="dimgrey",
             va="bottom", ha="left")


def save_figure(fig, output):
    """Writes STEM.pdf and STEM.png for STEM.pdf, STEM.png or STEM (through temporary files, then renamed)."""
    stem, ext = os.path.splitext(output)
    if ext.lower() not in (".png", ".pdf"):
        stem = output
    os.makedirs(os.path.dirname(os.path.abspath(stem)), exist_ok=True)
    for kind in ("pdf", "png"):
        tmp = f"{stem}.tmp.{kind}"
        fig.savefig(tmp, format=kind, dpi=150, metadata={"CreationDate": None} if kind == "pdf" else None)
        os.replace(tmp, f"{stem}.{kind}")


def curve_figure(records, x_of, panels, xlabel, title, provenance_text, xticks=None):
    """Curves over a numeric setting: one panel per (ylabel, value(record) or None for the solved share, over
    "solved" or "all" runs, log y). The median over all problems with its interquartile range as error bars;
    thin lines: the median per problem group."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(panels), figsize=(2.3 * len(panels) + 0.4, 2.6), squeeze=False)
    xs_all = sorted({x_of(r) for _, r in records if x_of(r) is not None})
    groups = by_key(records, lambda r: problem_group(r["run"]["problem"]))
    for ax, (ylabel, value, over, logy) in zip(axes[0], panels):
        def series(rs):
            pts = []
            for x in xs_all:
                at = [r for r in rs if x_of(r) == x]
                if value is None:
                    if at:
                        pts.append((x, sum(1 for r in at if succeeded(r)) / len(at), None))
                    continue
                vals = [value(r) for r in at if (succeeded(r) if over == "solved" else True)]
                q = quartiles(vals)
                if q is not None:
                    pts.append((x, q[1], (q[1] - q[0], q[2] - q[1])))
            return pts
        if len(groups) > 1:
            for g, rs in groups.items():
                pts = series(rs)
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], color="lightgrey", linewidth=0.7, zorder=1)
        pts = series([r for _, r in records])
        if pts:
            yerr = None
            if value is not None:
                yerr = [[p[2][0] for p in pts], [p[2][1] for p in pts]]
            ax.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=yerr, color="tab:blue", marker="o",
                        markersize=3.5, capsize=2.5, linewidth=1.3, zorder=3)
        if value is None:
            ax.set_ylim(-0.03, 1.03)
        if logy:
            log_axis(ax)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_xticks(xticks or xs_all)
        ax.grid(True, color="lightgrey", linewidth=0.4)
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    add_provenance(fig, provenance_text)
    return fig


def box_figure(records, group_of, order, panels, title, provenance_text):
    """Distributions: one panel per (ylabel, value(record), log y), a box (quartiles, whiskers at 1.5 IQR) per
    group (setting or planner) over its solved runs, every run drawn as a dot."""
    plt = pyplot()
    labels = [l for l in order if any(group_of(r) == l for _, r in records)]
    labels += sorted({group_of(r) for _, r in records} - set(labels))
    fig, axes = plt.subplots(1, len(panels), figsize=(2.5 * len(panels) + 0.4, 2.9), squeeze=False)
    for ax, (ylabel, value, logy) in zip(axes[0], panels):
        data = [[value(r) for _, r in records if group_of(r) == l and succeeded(r) and value(r) is not None]
                for l in labels]
        if logy:
            data = [[v for v in d if v > 0] for d in data]
        box_with_points(ax, data)
        ax.set_xticks(range(1, len(labels) + 1))
        ax.set_xticklabels(labels, rotation=30, ha="right")
        ax.set_xlim(0.4, len(labels) + 0.6)
        if logy:
            log_axis(ax)
        ax.set_ylabel(ylabel)
        ax.grid(True, axis="y", color="lightgrey", linewidth=0.4)
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    add_provenance(fig, provenance_text)
    return fig


def backtracks_cell(runs):
    """The backtracks of the runs: their sum, and in brackets how many runs backtracked at all."""
    return Cell(f"{sum(get(r, 'counts.backtracks', 0) for r in runs)} "
                f"({sum(1 for r in runs if get(r, 'counts.backtracks', 0) > 0)})")


def box_with_points(ax, data):
    """Box plots (no fliers, red medians) at positions 1..len(data), each run's value a dot over them."""
    pos = [i + 1 for i, d in enumerate(data) if d]
    if pos:
        ax.boxplot([d for d in data if d], positions=pos, widths=0.55, showfliers=False,
                   medianprops={"color": "tab:red"})
    for i, d in enumerate(data):
        ax.plot([i + 1] * len(d), d, linestyle="none", marker=".", markersize=3, color="tab:blue", alpha=0.5)

#!/usr/bin/python3
"""Draws the Cspace of planned groups from `anthroplan plan --dump-cspace DIR` (the paper's Figures 5 and 6).

Usage: cspace_pictures.py DUMP_DIR -o OUT_DIR [--group K ...] [--slices N]

For each dumped group (DUMP_DIR/group_KK.json, format anthroplan-cspace/1, io/cspace_dump.h) writes
OUT_DIR/group_KK.png: forbidden cells dark, free cells light, the regions of the decomposition each in its
own colour (when the group was searched by regions), the region graph (region centroids joined), and the path
found. A group with two axes (t and one joint) is one picture; with three or more, N slices along axis 0
(the parameter t, or base_x for the base group), each showing the next two axes at that slice (further axes
at their middle cell), with the path's points that fall in the slice. Only the dump is read.
"""
import argparse
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class DumpError(Exception):
    pass


def load(path):
    try:
        with open(path) as f:
            d = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise DumpError(f"{path}: {e}")
    if not isinstance(d, dict) or d.get("format") != "anthroplan-cspace/1":
        raise DumpError(f"{path}: expected format anthroplan-cspace/1")
    for key in ("group", "axes", "cells", "region_of_cell", "region_graph", "path"):
        if key not in d:
            raise DumpError(f"{path}: missing key '{key}'")
    shape = [a["cells"] for a in d["axes"]]
    if len(d["cells"]) != int(np.prod(shape)):
        raise DumpError(f"{path}: 'cells' has {len(d['cells'])} entries, the axes make {int(np.prod(shape))}")
    if d["region_of_cell"] and len(d["region_of_cell"]) != len(d["cells"]):
        raise DumpError(f"{path}: 'region_of_cell' has {len(d['region_of_cell'])} entries, expected {len(d['cells'])}")
    return d


def cell_of(axis, x):
    """The cell index along an axis holding coordinate x (clamped)."""
    u = (x - axis["lo"]) / (axis["hi"] - axis["lo"])
    return min(axis["cells"] - 1, max(0, int(u * axis["cells"])))


def colour_image(d, index):
    """RGB image of the cells selected by `index` (a tuple of slices/ints into the grid)."""
    shape = [a["cells"] for a in d["axes"]]
    state = np.frombuffer(d["cells"].encode(), dtype=np.uint8).reshape(shape) - ord("0")
    sub = state[index]
    img = np.ones(sub.shape + (3,)) * 0.93
    img[sub == 0] = (0.80, 0.80, 0.80)  # never classified (lazy)
    img[sub == 2] = (0.20, 0.22, 0.28)
    if d["region_of_cell"]:
        regions = np.asarray(d["region_of_cell"]).reshape(shape)[index]
        rng = np.random.default_rng(7)
        palette = 0.55 + 0.4 * rng.random((max(1, d["regions"]), 3))
        mask = regions >= 0
        img[mask] = palette[regions[mask]]
    return img


def centroids(d):
    """Region centroids in axis units (mean of their cell centres)."""
    shape = [a["cells"] for a in d["axes"]]
    regions = np.asarray(d["region_of_cell"]).reshape(shape)
    out = {}
    idx = np.argwhere(regions >= 0)
    ids = regions[regions >= 0]
    for r in np.unique(ids):
        cells = idx[ids == r].mean(axis=0)
        out[int(r)] = [a["lo"] + (c + 0.5) * (a["hi"] - a["lo"]) / a["cells"] for a, c in zip(d["axes"], cells)]
    return out


def draw_group(d, out, slices):
    axes = d["axes"]
    names = [a["name"] for a in axes]
    path = np.asarray(d["path"]) if d["path"] else np.zeros((0, len(axes)))
    title = f"group {d['group']} ({d['branch']}, {d.get('method', '?')}): {' x '.join(str(a['cells']) for a in axes)} cells"
    if d["regions"]:
        title += f", {d['regions']} regions"
    if len(axes) == 1:
        axes = axes + [{"name": "", "lo": 0, "hi": 1, "cells": 1}]
        names.append("")
        path = np.hstack([path, np.full((len(path), 1), 0.5)]) if len(path) else np.zeros((0, 2))
    if len(axes) == 2:
        fig, ax = plt.subplots(figsize=(6, 5))
        img = colour_image(d, (slice(None), slice(None))) if len(d["axes"]) == 2 else colour_image(d, (slice(None),))[:, None]
        ax.imshow(np.transpose(img, (1, 0, 2)), origin="lower", aspect="auto",
                  extent=[axes[0]["lo"], axes[0]["hi"], axes[1]["lo"], axes[1]["hi"]], interpolation="nearest")
        if d["region_of_cell"] and len(d["axes"]) == 2:
            c = centroids(d)
            for a, b in d["region_graph"]:
                ax.plot([c[a][0], c[b][0]], [c[a][1], c[b][1]], color="0.35", lw=0.6)
            xs = [v[0] for v in c.values()]
            ys = [v[1] for v in c.values()]
            ax.scatter(xs, ys, s=6, color="0.2", zorder=3)
        if len(path):
            ax.plot(path[:, 0], path[:, 1], color="#c0392b", lw=1.8, zorder=4)
            ax.scatter(path[[0, -1], 0], path[[0, -1], 1], color="#c0392b", s=25, zorder=5)
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        ax.set_title(title, fontsize=9)
    else:
        n = max(1, min(slices, axes[0]["cells"]))
        picks = sorted({round(i * (axes[0]["cells"] - 1) / max(1, n - 1)) for i in range(n)})
        fig, panels = plt.subplots(1, len(picks), figsize=(2.6 * len(picks), 3.0), squeeze=False)
        rest = tuple(a["cells"] // 2 for a in axes[3:])
        for ax, i in zip(panels[0], picks):
            img = colour_image(d, (i, slice(None), slice(None)) + rest)
            ax.imshow(np.transpose(img, (1, 0, 2)), origin="lower", aspect="auto",
                      extent=[axes[1]["lo"], axes[1]["hi"], axes[2]["lo"], axes[2]["hi"]], interpolation="nearest")
            if len(path):
                ax.plot(path[:, 1], path[:, 2], color="#c0392b", lw=0.6, alpha=0.35)
                here = np.array([cell_of(axes[0], p[0]) == i for p in path])
                if here.any():
                    ax.scatter(path[here, 1], path[here, 2], color="#c0392b", s=10, zorder=4)
            lo = axes[0]["lo"] + i * (axes[0]["hi"] - axes[0]["lo"]) / axes[0]["cells"]
            ax.set_title(f"{names[0]} = {lo:.2f}", fontsize=8)
            ax.set_xlabel(names[1], fontsize=8)
            ax.tick_params(labelsize=6)
        panels[0][0].set_ylabel(names[2], fontsize=8)
        fig.suptitle(title, fontsize=9)
    from matplotlib.patches import Patch
    handles = [Patch(color=(0.20, 0.22, 0.28), label="forbidden"),
               Patch(color=(0.93, 0.93, 0.93), label=f"free, nearer than the clearance ({d['clearance_cells_used']} cells)"
                     if d["region_of_cell"] else "free")]
    if "0" in d["cells"]:
        handles.append(Patch(color=(0.80, 0.80, 0.80), label="not classified (lazy)"))
    if d["region_of_cell"]:
        handles.insert(2, Patch(color=(0.75, 0.65, 0.85), label="regions (one colour each)"))
    handles.append(plt.Line2D([], [], color="#c0392b", lw=1.8, label="path"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=7, frameon=False)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dump_dir")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--group", type=int, action="append", help="only these groups (repeatable)")
    ap.add_argument("--slices", type=int, default=6)
    args = ap.parse_args(argv)
    files = sorted(glob.glob(os.path.join(args.dump_dir, "group_*.json")))
    if not files:
        print(f"cspace_pictures: {args.dump_dir}: no group_*.json (write them with anthroplan plan --dump-cspace)", file=sys.stderr)
        return 2
    if args.slices < 1:
        print("cspace_pictures: --slices must be >= 1", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    try:
        dumps = [load(f) for f in files]
        for d in dumps:
            if args.group and d["group"] not in args.group:
                continue
            out = os.path.join(args.out, f"group_{d['group']:02d}.png")
            draw_group(d, out, args.slices)
            print(out)
    except DumpError as e:
        print(f"cspace_pictures: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

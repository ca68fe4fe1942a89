#!/usr/bin/python3
"""Generates seeded, checked motion-planning problems for the human and the bomb-disposal robot.

Usage: generate_problems.py --family FAMILY --difficulty easy|medium|hard --count N --seed S -o DIR
                            [--anthroplan BIN] [--jobs N] [--max-attempts N] [--force]
       generate_problems.py --list            the families and their difficulty parameters (YAML)

Writes DIR/NNNN.yaml (anthroplan-problem/1, FORMATS.md), DIR/NNNN.scene.yaml (MoveIt planning-scene YAML)
and DIR/index.yaml (format anthroplan-generated/1: family, difficulty, seed, generator version, the
difficulty's parameters, and every problem with its sub-seed, the parameters drawn for it and how many
sub-seeds were rejected before it). Figure paths are relative to DIR and point at data/figures/ of this
repository. The set is built in a temporary directory beside DIR and renamed into place, so a failed or
interrupted run leaves nothing half-written; an existing non-empty DIR is replaced only with --force.

Randomness: problem i draws its first sub-seed as the i-th number of random.Random(S); attempt k uses
sub-seed + k and a fresh random.Random(sub-seed + k), so problem i does not depend on COUNT or on how many
attempts the other problems needed. Numbers are written with fixed precision (lengths and joint values 4
decimals, quaternions 6), so the same arguments give byte-identical files (for the same anthroplan verdicts).

Every problem is CHECKED, not assumed. An attempt's candidate is first screened in Python (a conservative
sphere cover of the figure from the URDF, forward kinematics of start and goal against the generated
obstacles); then `anthroplan check` must accept its start and goal (exact test: limits, obstacles, self
collision); at medium and hard difficulty the straight joint-space motion from start to goal must also be
blocked: its configurations at steps of at most 0.05 (rad, or m for base translations), visited
midpoint-first, go through `anthroplan check` two at a time, and an attempt where every one is free is
rejected as trivial. (The CLI has no cheaper test: `plan` has no straight-line-only mode, and its result
record cannot tell a straight-line solution from a planned one. The sampled test can call a line blocked
only where it truly is; it may call a line free that grazes an obstacle between two samples.) A rejected
attempt moves on to the next sub-seed; after --max-attempts (default 60) the run fails with exit 1.

Families (figure; base) and what the difficulty changes (the values are in PARAMETERS below, printed by
--list and written to index.yaml):

  human_clutter   human, planar_z base in place. Boxes and vertical cylinders floating around the figure
                  (obstacles: how many; distance_m: horizontal distance of their centres from the figure's
                  axis; size_m; clearance_m: the least gap to the figure at start and goal), plus
                  `blockers` placed on the arms half-way along the straight start-goal motion. Goal: both
                  arms at sampled joint values (and the waist from medium on); start: rest, or sampled (hard).
  human_aperture  human before a wall (near face at wall_distance_m) with one window per reaching arm; the
                  goal reaches through it with the hand tip depth_m beyond the far face. gap_m: the
                  window's height (its width up to 1.2 times that); as a multiple of the upper arm's
                  diameter (0.09 m): easy 5.0, medium 3.7, hard 2.8. arms: 1 (easy) or 2.
  human_low_beam  human before a horizontal bar (a box or a pipe, section_m thick, at beam_distance_m) on two
                  posts; each arm reaches `over` or `under` it (easy: both under, medium: one over and one
                  under, hard: both over), the hand depth_m beyond its far side; clearance_m between the
                  goal's arm and the bar.
  human_shelves   human before a shelf unit (front at shelf_distance_m, boards 2 cm thick with gap_m between
                  them, from 0.3 m to 2 m); the goal puts arms (1, or 2 in the same slot at hard) between two
                  boards, the hand depth_m inside. Hard starts with the right hand in the next slot; from
                  medium on the waist bends too. gap_m as a multiple of the forearm's diameter (0.07 m):
                  easy 5.7, medium 4.3, hard 3.4.
  bomb_clutter    bomb robot, planar base, crossing a 7 x 4.4 m room from x = -1 to x = 3.6 among crates and
                  drums (obstacles). A corridor bent round a waypoint is kept free (margin_m: its
                  clearance beyond the robot's own radius: the distance of the obstacles from the figure),
                  and `blockers` drums or crates stand on the straight line. Goal arms at sampled values.
  bomb_aperture   bomb robot drives up (from back_m behind, yaw within +-yaw) to a wall with windows (near
                  face wall_distance_m ahead of its goal position, 0.5 m of which is the robot's own front)
                  and reaches through: as human_aperture; gap_m as a multiple of the gripper's width
                  (0.12 m): easy 3.5, medium 2.7, hard 2.2. Start arms at 0 (easy) or folded (stowed).
  bomb_shelves    bomb robot drives up to a shelf unit and reaches between boards: as human_shelves (boards
                  from 0.25 m to 1.6 m, gap_m as a multiple of the gripper's width: easy 3.3, medium 2.5,
                  hard 2.1).
  bomb_low_beam   bomb robot (1.39 m high, 0.88 m wide) drives through a doorway in a dividing wall, under
                  its lintel: lintel_m (its height; as a fraction of the robot's height: easy 0.95, medium
                  0.85, hard 0.78) and opening_m (as a multiple of the robot's width: easy 1.8, medium 1.5,
                  hard 1.25); plus `obstacles` crates and drums off the route.

Goals are joint targets (arms, waist, base) inside the joint limits, constructed by forward kinematics so
that the goal's hands lie where the family says (through the window, between the boards, over the bar);
whether a collision-free path exists is for the planner to say.

Exit status: 0 written, 1 generation failed (no acceptable problem within the attempts; an anthroplan
failure), 2 bad arguments.
"""
import argparse
import concurrent.futures
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import threading
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATOR_VERSION = 1
PROBE_STEP = 0.05          # rad (or m): the largest joint step between straight-line samples
DIFFICULTIES = ("easy", "medium", "hard")


class UsageError(Exception):
    """Bad arguments: exit 2."""


class GenerationError(Exception):
    """No acceptable problem, or anthroplan failed: exit 1."""


# ----------------------------------------------------------------------------------------------------------
# Difficulty parameters (documented in the module docstring; written to index.yaml)

PARAMETERS = {
    "human_clutter": {
        "easy": {"obstacles": 6, "blockers": 0, "distance_m": [0.45, 0.9], "size_m": [0.06, 0.18],
                 "clearance_m": 0.08, "waist": False, "start": "rest"},
        "medium": {"obstacles": 12, "blockers": 1, "distance_m": [0.35, 0.8], "size_m": [0.06, 0.2],
                   "clearance_m": 0.05, "waist": True, "start": "rest"},
        "hard": {"obstacles": 20, "blockers": 2, "distance_m": [0.3, 0.7], "size_m": [0.06, 0.22],
                 "clearance_m": 0.03, "waist": True, "start": "sampled"},
    },
    "human_aperture": {
        "easy": {"arms": 1, "gap_m": 0.45, "wall_distance_m": [0.45, 0.55], "depth_m": [0.05, 0.15],
                 "clearance_m": 0.03},
        "medium": {"arms": 2, "gap_m": 0.33, "wall_distance_m": [0.38, 0.48], "depth_m": [0.12, 0.24],
                   "clearance_m": 0.02},
        "hard": {"arms": 2, "gap_m": 0.25, "wall_distance_m": [0.32, 0.42], "depth_m": [0.2, 0.32],
                 "clearance_m": 0.015},
    },
    "human_low_beam": {
        "easy": {"modes": ["under", "under"], "beam_distance_m": [0.45, 0.6], "section_m": 0.06,
                 "depth_m": [0.05, 0.15], "clearance_m": 0.04},
        "medium": {"modes": ["over", "under"], "beam_distance_m": [0.38, 0.5], "section_m": 0.08,
                   "depth_m": [0.1, 0.2], "clearance_m": 0.03},
        "hard": {"modes": ["over", "over"], "beam_distance_m": [0.32, 0.42], "section_m": 0.12,
                 "depth_m": [0.15, 0.28], "clearance_m": 0.025},
    },
    "human_shelves": {
        "easy": {"arms": 1, "gap_m": 0.4, "shelf_distance_m": [0.4, 0.55], "depth_m": [0.05, 0.12],
                 "clearance_m": 0.03, "waist": False, "start": "rest"},
        "medium": {"arms": 1, "gap_m": 0.3, "shelf_distance_m": [0.35, 0.5], "depth_m": [0.1, 0.2],
                   "clearance_m": 0.02, "waist": True, "start": "rest"},
        "hard": {"arms": 2, "gap_m": 0.24, "shelf_distance_m": [0.32, 0.45], "depth_m": [0.15, 0.28],
                 "clearance_m": 0.015, "waist": True, "start": "other_slot"},
    },
    "bomb_clutter": {
        "easy": {"obstacles": 5, "blockers": 0, "margin_m": 0.45},
        "medium": {"obstacles": 9, "blockers": 1, "margin_m": 0.25},
        "hard": {"obstacles": 14, "blockers": 1, "margin_m": 0.12},
    },
    "bomb_aperture": {
        "easy": {"arms": 1, "gap_m": 0.42, "wall_distance_m": [0.6, 0.7], "depth_m": [0.05, 0.15],
                 "clearance_m": 0.03, "back_m": [0.4, 0.7], "yaw": 0.0, "start": "zero", "waist": False},
        "medium": {"arms": 2, "gap_m": 0.32, "wall_distance_m": [0.58, 0.68], "depth_m": [0.1, 0.22],
                   "clearance_m": 0.02, "back_m": [0.6, 1.0], "yaw": 0.3, "start": "stowed", "waist": False},
        "hard": {"arms": 2, "gap_m": 0.26, "wall_distance_m": [0.55, 0.65], "depth_m": [0.18, 0.3],
                 "clearance_m": 0.015, "back_m": [0.8, 1.4], "yaw": 0.6, "start": "stowed", "waist": True},
    },
    "bomb_shelves": {
        "easy": {"arms": 1, "gap_m": 0.4, "shelf_distance_m": [0.6, 0.7], "depth_m": [0.05, 0.12],
                 "clearance_m": 0.03, "back_m": [0.4, 0.7], "yaw": 0.0, "waist": False, "start": "zero"},
        "medium": {"arms": 1, "gap_m": 0.3, "shelf_distance_m": [0.58, 0.68], "depth_m": [0.1, 0.2],
                   "clearance_m": 0.02, "back_m": [0.6, 1.0], "yaw": 0.3, "waist": True, "start": "stowed"},
        "hard": {"arms": 2, "gap_m": 0.25, "shelf_distance_m": [0.55, 0.65], "depth_m": [0.15, 0.26],
                 "clearance_m": 0.015, "back_m": [0.8, 1.4], "yaw": 0.6, "waist": True, "start": "stowed"},
    },
    "bomb_low_beam": {
        "easy": {"lintel_m": 1.32, "opening_m": 1.6, "obstacles": 0},
        "medium": {"lintel_m": 1.18, "opening_m": 1.3, "obstacles": 2},
        "hard": {"lintel_m": 1.08, "opening_m": 1.1, "obstacles": 4},
    },
}

# ----------------------------------------------------------------------------------------------------------
# Small rigid-body algebra: rotations as 3x3 tuples of rows, transforms as (R, p)

IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def mat_mul(A, B):
    return tuple(tuple(A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j] for j in range(3)) for i in range(3))


def mat_vec(A, v):
    return (A[0][0] * v[0] + A[0][1] * v[1] + A[0][2] * v[2],
            A[1][0] * v[0] + A[1][1] * v[1] + A[1][2] * v[2],
            A[2][0] * v[0] + A[2][1] * v[1] + A[2][2] * v[2])


def mat_t_vec(A, v):
    return (A[0][0] * v[0] + A[1][0] * v[1] + A[2][0] * v[2],
            A[0][1] * v[0] + A[1][1] * v[1] + A[2][1] * v[2],
            A[0][2] * v[0] + A[1][2] * v[1] + A[2][2] * v[2])


def compose(T1, T2):
    R1, p1 = T1
    R2, p2 = T2
    q = mat_vec(R1, p2)
    return mat_mul(R1, R2), (q[0] + p1[0], q[1] + p1[1], q[2] + p1[2])


def apply(T, p):
    R, t = T
    q = mat_vec(R, p)
    return (q[0] + t[0], q[1] + t[1], q[2] + t[2])


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def axis_matrix(axis, a):
    x, y, z = axis
    c, s = math.cos(a), math.sin(a)
    C = 1.0 - c
    return ((c + x * x * C, x * y * C - z * s, x * z * C + y * s),
            (y * x * C + z * s, c + y * y * C, y * z * C - x * s),
            (z * x * C - y * s, z * y * C + x * s, c + z * z * C))


def quat_matrix(q):
    x, y, z, w = q
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
            (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
            (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)))


def yaw_quat(yaw):
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


PIPE_ALONG_Y = (math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5))   # a cylinder's axis (z) turned onto y


def r4(x):
    """x rounded as it is written (4 decimals), so that the Python geometry is the written one."""
    v = round(x, 4)
    return 0.0 if v == 0 else v


def f4(x):
    s = "%.4f" % x
    return "0.0000" if s == "-0.0000" else s


def f6(x):
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s


# ----------------------------------------------------------------------------------------------------------
# Figures: the URDF's tree, forward kinematics and a conservative sphere cover of the collision shapes

class Joint:
    __slots__ = ("name", "type", "parent", "child", "origin", "axis", "lower", "upper")


class Figure:
    def __init__(self, urdf_path):
        robot = ET.parse(urdf_path).getroot()
        self.cover = {}                      # link -> [((x, y, z) in the link frame, radius)]
        for link in robot.findall("link"):
            spheres = []
            for col in link.findall("collision"):
                T = parse_origin(col.find("origin"))
                geometry = col.find("geometry")
                for g in geometry:
                    spheres += shape_cover(g, T)
            self.cover[link.get("name")] = spheres
        self.joints = {}
        self.children = {}
        children = set()
        for j in robot.findall("joint"):
            jt = Joint()
            jt.name, jt.type = j.get("name"), j.get("type")
            jt.parent, jt.child = j.find("parent").get("link"), j.find("child").get("link")
            jt.origin = parse_origin(j.find("origin"))
            axis = j.find("axis")
            a = [float(v) for v in axis.get("xyz").split()] if axis is not None else [1.0, 0.0, 0.0]
            n = math.sqrt(sum(v * v for v in a))
            jt.axis = tuple(v / n for v in a)
            limit = j.find("limit")
            jt.lower = float(limit.get("lower", "0")) if limit is not None else -math.pi
            jt.upper = float(limit.get("upper", "0")) if limit is not None else math.pi
            self.joints[jt.name] = jt
            self.children.setdefault(jt.parent, []).append(jt)
            children.add(jt.child)
        roots = [l.get("name") for l in robot.findall("link") if l.get("name") not in children]
        self.root = roots[0]
        self.order = []                      # movable joints, depth-first in document order
        self._dfs(self.root)

    def _dfs(self, link):
        for j in self.children.get(link, []):
            if j.type != "fixed":
                self.order.append(j.name)
            self._dfs(j.child)

    def subtree_links(self, joint_name):
        out, stack = [], [self.joints[joint_name].child]
        while stack:
            link = stack.pop()
            out.append(link)
            stack += [j.child for j in self.children.get(link, [])]
        return sorted(out)

    def poses(self, T_root, q, link=None):
        """Link poses in the world: of the whole tree, or of the subtree below `link` posed at T_root."""
        link = link or self.root
        out = {link: T_root}
        stack = [link]
        while stack:
            parent = stack.pop()
            for j in self.children.get(parent, []):
                T = compose(out[parent], j.origin)
                if j.type in ("revolute", "continuous"):
                    T = compose(T, (axis_matrix(j.axis, q.get(j.name, 0.0)), (0.0, 0.0, 0.0)))
                elif j.type == "prismatic":
                    d = q.get(j.name, 0.0)
                    T = compose(T, (IDENTITY, (j.axis[0] * d, j.axis[1] * d, j.axis[2] * d)))
                out[j.child] = T
                stack.append(j.child)
        return out

    def spheres(self, poses, links=None):
        """World spheres (x, y, z, r) of the links' covers, in a fixed order."""
        out = []
        for link in sorted(poses) if links is None else links:
            T = poses[link]
            for c, r in self.cover.get(link, []):
                p = apply(T, c)
                out.append((p[0], p[1], p[2], r))
        return out


def parse_origin(node):
    if node is None:
        return IDENTITY, (0.0, 0.0, 0.0)
    xyz = [float(v) for v in node.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in node.get("rpy", "0 0 0").split()]
    return rpy_matrix(*rpy), tuple(xyz)


def shape_cover(g, T):
    """Spheres that together contain the shape (a box: cells of at most 0.1 m; a cylinder: along its axis)."""
    if g.tag == "sphere":
        return [(T[1], float(g.get("radius")))]
    if g.tag == "cylinder":
        r, length = float(g.get("radius")), float(g.get("length"))
        n = max(1, math.ceil(length / r - 1e-9))
        s = length / n
        return [(apply(T, (0.0, 0.0, -length / 2 + s * (k + 0.5))), math.hypot(r, s / 2)) for k in range(n)]
    if g.tag == "box":
        size = [float(v) for v in g.get("size").split()]
        c = min(max(min(size), 0.02), 0.1)
        n = [max(1, math.ceil(d / c - 1e-9)) for d in size]
        cell = [d / k for d, k in zip(size, n)]
        r = 0.5 * math.sqrt(sum(v * v for v in cell))
        out = []
        for i in range(n[0]):
            for j in range(n[1]):
                for k in range(n[2]):
                    local = (-size[0] / 2 + cell[0] * (i + 0.5), -size[1] / 2 + cell[1] * (j + 0.5),
                             -size[2] / 2 + cell[2] * (k + 0.5))
                    out.append((apply(T, local), r))
        return out
    return []   # meshes: not in our figures


# What the generator needs to know of each figure besides its URDF.
FIGURES = {
    "human": {
        "urdf": "data/figures/human.urdf", "srdf": "data/figures/human.srdf", "base_type": "planar_z",
        "base_joints": ["base_x", "base_y", "base_z", "base_yaw"], "origin": (0.0, 0.0, 0.9275),
        "arms": {"right": {"root": "r_shoulder_flex", "prefix": "r_", "tip_link": "r_hand", "tip": (0.0, 0.0, -0.189)},
                 "left": {"root": "l_shoulder_flex", "prefix": "l_", "tip_link": "l_hand", "tip": (0.0, 0.0, -0.189)}},
        "waist": {"waist_flex": (0.0, 0.25)},
    },
    "bomb": {
        "urdf": "data/figures/bomb_robot.urdf", "srdf": "data/figures/bomb_robot.srdf", "base_type": "planar",
        "base_joints": ["base_x", "base_y", "base_yaw"], "origin": (0.0, 0.0, 0.0),
        "arms": {"right": {"root": "r_arm_1", "prefix": "r_", "tip_link": "r_gripper", "tip": (0.0, 0.0, 0.14)},
                 "left": {"root": "l_arm_1", "prefix": "l_", "tip_link": "l_gripper", "tip": (0.0, 0.0, 0.14)}},
        "waist": {"waist_pitch": (0.0, 0.3), "waist_yaw": (-0.15, 0.15)},
    },
}

# Sampling ranges of one arm's joints (name without the r_/l_ prefix; joints not named stay 0).
HUMAN_WIDE = {"shoulder_flex": (-0.6, 2.6), "shoulder_abduct": (-0.3, 1.6), "shoulder_twist": (-1.0, 1.0),
              "elbow_flex": (0.0, 2.0), "wrist_twist": (-0.8, 0.8), "wrist_flex": (-0.8, 0.8),
              "wrist_deviation": (-0.2, 0.3)}
HUMAN_FORWARD = {"shoulder_flex": (1.25, 1.9), "shoulder_abduct": (-0.15, 0.25), "shoulder_twist": (-0.3, 0.3),
                 "elbow_flex": (0.0, 0.4), "wrist_twist": (-0.3, 0.3), "wrist_flex": (-0.3, 0.3)}
HUMAN_SHELF = {"shoulder_flex": (1.0, 2.1), "shoulder_abduct": (-0.1, 0.35), "shoulder_twist": (-0.4, 0.4),
               "elbow_flex": (0.0, 0.9), "wrist_twist": (-0.3, 0.3), "wrist_flex": (-0.4, 0.4)}
HUMAN_OVER = {"shoulder_flex": (1.45, 2.3), "shoulder_abduct": (-0.1, 0.3), "shoulder_twist": (-0.3, 0.3),
              "elbow_flex": (0.0, 0.5), "wrist_flex": (-0.3, 0.3)}
HUMAN_UNDER = {"shoulder_flex": (0.8, 1.5), "shoulder_abduct": (-0.1, 0.3), "shoulder_twist": (-0.3, 0.3),
               "elbow_flex": (0.0, 0.6), "wrist_flex": (-0.3, 0.3)}
HUMAN_WAIST_WIDE = {"waist_flex": (-0.1, 0.45), "waist_lateral": (-0.25, 0.25), "waist_twist": (-0.45, 0.45)}
BOMB_FORWARD = {"arm_1": (-1.4, 0.2), "arm_2": (-0.15, 0.45), "arm_3": (-0.35, 0.35), "arm_4": (-1.3, 0.6),
                "arm_5": (-0.4, 0.4), "arm_6": (-0.6, 0.6), "arm_7": (-0.8, 0.8)}
BOMB_CARRY = {"arm_1": (-0.4, 0.2), "arm_2": (0.1, 0.5), "arm_3": (-0.2, 0.2), "arm_4": (-0.3, 0.5),
              "arm_6": (-0.4, 0.4)}
BOMB_STOWED = {"arm_1": 1.2, "arm_4": 0.6, "arm_6": 1.0}   # upper arm back, forearm and gripper folded: nothing ahead of x = 0.38 m

_FIGURE_CACHE = {}


def figure(key):
    if key not in _FIGURE_CACHE:
        _FIGURE_CACHE[key] = Figure(os.path.join(ROOT, FIGURES[key]["urdf"]))
    return _FIGURE_CACHE[key]


# ----------------------------------------------------------------------------------------------------------
# Obstacles: primitives of the planning scene, and the distance from a point to one

class Prim:
    def __init__(self, kind, dims, pos, quat=(0.0, 0.0, 0.0, 1.0)):
        self.kind = kind                      # "box" (x y z) or "cylinder" (height, radius), as MoveIt
        self.dims = tuple(r4(d) for d in dims)
        self.pos = tuple(r4(v) for v in pos)
        self.quat = tuple(round(v, 6) for v in quat)
        self.R = quat_matrix(self.quat)

    def distance(self, p):
        """Distance (m) from the point to the solid, 0 inside."""
        d = (p[0] - self.pos[0], p[1] - self.pos[1], p[2] - self.pos[2])
        x, y, z = mat_t_vec(self.R, d)
        if self.kind == "box":
            hx, hy, hz = self.dims[0] / 2, self.dims[1] / 2, self.dims[2] / 2
            ex, ey, ez = max(abs(x) - hx, 0.0), max(abs(y) - hy, 0.0), max(abs(z) - hz, 0.0)
            return math.sqrt(ex * ex + ey * ey + ez * ez)
        h, r = self.dims
        er, ez = max(math.hypot(x, y) - r, 0.0), max(abs(z) - h / 2, 0.0)
        return math.hypot(er, ez)


def box(center, size, yaw=0.0):
    return Prim("box", size, center, yaw_quat(yaw))


def box_between(x0, x1, y0, y1, z0, z1):
    return Prim("box", (x1 - x0, y1 - y0, z1 - z0), ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2))


def drum(x, y, radius, height, z0=0.0):
    return Prim("cylinder", (height, radius), (x, y, z0 + height / 2))


def clearance(spheres, prims):
    """The least gap between the spheres and the primitives (negative: overlap)."""
    best = math.inf
    for p in prims:
        for s in spheres:
            g = p.distance(s) - s[3]
            if g < best:
                best = g
    return best


def horizontal_radius(p):
    return math.hypot(p.dims[0], p.dims[1]) / 2 if p.kind == "box" else p.dims[1]


def floor(x0, x1, y0, y1):
    """The floor: its top 1 cm below z = 0, where soles and tracks stand (as the shipped scenes)."""
    return box_between(x0, x1, y0, y1, -0.11, -0.01)


# ----------------------------------------------------------------------------------------------------------
# A candidate problem and what the families share

class Candidate:
    def __init__(self, figure_key, base_limits):
        self.figure_key = figure_key
        self.base_limits = base_limits        # {joint: (lo, hi)}
        self.objects = []                     # [(id, [Prim])]; the first is the floor
        self.start = {}
        self.goal = {}
        self.params = {}                      # what was drawn, for index.yaml
        self.description = ""

    def obstacles(self):
        return [p for oid, prims in self.objects if oid != "floor" for p in prims]


class Ctx:
    def __init__(self, rng, params, figure_key):
        self.rng = rng
        self.P = params
        self.key = figure_key
        self.spec = FIGURES[figure_key]
        self.fig = figure(figure_key)

    def u(self, lo, hi=None):
        """A uniform draw, rounded as written; u([lo, hi]) or u(lo, hi)."""
        if hi is None:
            lo, hi = lo
        return r4(self.rng.uniform(lo, hi))

    def sample(self, ranges, prefix=""):
        return {prefix + name: self.u(lo, hi) for name, (lo, hi) in ranges.items()}

    def base_T(self, q):
        ox, oy, oz = self.spec["origin"]
        yaw = q.get("base_yaw", 0.0)
        return (axis_matrix((0.0, 0.0, 1.0), yaw),
                (ox + q.get("base_x", 0.0), oy + q.get("base_y", 0.0), oz + q.get("base_z", 0.0)))

    def poses(self, q):
        return self.fig.poses(self.base_T(q), q)

    def body(self, q):
        return self.fig.spheres(self.poses(q))

    def arm(self, side):
        return self.spec["arms"][side]

    def arm_links(self, side):
        return self.fig.subtree_links(self.arm(side)["root"])

    def arm_geometry(self, q, side, poses=None):
        """(spheres of the arm's links, hand tip) in the world at q."""
        a = self.arm(side)
        poses = poses or self.poses(q)
        return self.fig.spheres(poses, self.arm_links(side)), apply(poses[a["tip_link"]], a["tip"])

    def waist(self, ranges=None):
        return self.sample(ranges or self.spec["waist"]) if self.P.get("waist") else {}


def lerp(a, b, t, names):
    return {n: a.get(n, 0.0) + t * (b.get(n, 0.0) - a.get(n, 0.0)) for n in names}


def extent(spheres, axis):
    return min(s[axis] - s[3] for s in spheres), max(s[axis] + s[3] for s in spheres)


def slab(spheres, x0, x1):
    """The spheres that reach into x in [x0, x1]."""
    return [s for s in spheres if s[0] + s[3] > x0 and s[0] - s[3] < x1]


def arms_for(ctx):
    return ["right", "left"][:ctx.P["arms"]]


# ----------------------------------------------------------------------------------------------------------
# human_clutter

def build_human_clutter(ctx):
    P = ctx.P
    c = Candidate("human", {"base_x": (-0.3, 0.3), "base_y": (-0.3, 0.3), "base_z": (-0.3, 0.05)})
    c.objects.append(("floor", [floor(-2, 2, -2, 2)]))
    if P["start"] == "sampled":
        c.start = dict(ctx.sample(HUMAN_WIDE, "r_"), **ctx.sample(HUMAN_WIDE, "l_"))
    c.goal = dict(ctx.sample(HUMAN_WIDE, "r_"), **ctx.sample(HUMAN_WIDE, "l_"))
    if P["waist"]:
        c.goal.update(ctx.sample(HUMAN_WAIST_WIDE))
    S, G = ctx.body(c.start), ctx.body(c.goal)
    names = sorted(set(c.start) | set(c.goal))
    lo, hi = P["size_m"]
    placed = []
    for b in range(P["blockers"]):
        for _ in range(80):
            t = ctx.rng.uniform(0.35, 0.65)
            M = ctx.body(lerp(c.start, c.goal, t, names))
            moving = [m for m, s, g in zip(M, S, G) if math.dist(s[:3], g[:3]) > 0.15]
            if not moving:
                return None
            s = moving[ctx.rng.randrange(len(moving))]
            size = ctx.u(lo, (lo + hi) / 2)
            p = box(s[:3], (size, size, size), ctx.u(-math.pi, math.pi))
            if clearance(S, [p]) >= P["clearance_m"] and clearance(G, [p]) >= P["clearance_m"]:
                placed.append(p)
                break
        else:
            return None
    for n in range(P["obstacles"]):
        for _ in range(80):
            rho, theta, z = ctx.u(P["distance_m"]), ctx.rng.uniform(-math.pi, math.pi), ctx.u(0.6, 1.95)
            x, y = rho * math.cos(theta), rho * math.sin(theta)
            if ctx.rng.random() < 0.5:
                p = box((x, y, z), (ctx.u(lo, hi), ctx.u(lo, hi), ctx.u(lo, hi)), ctx.u(-math.pi, math.pi))
            else:
                p = Prim("cylinder", (ctx.u(lo, 2 * hi), ctx.u(lo / 2, hi / 2)), (x, y, z))
            if clearance(S, [p]) >= P["clearance_m"] and clearance(G, [p]) >= P["clearance_m"]:
                placed.append(p)
                break
        else:
            return None
    for i, p in enumerate(placed):
        kind = "blocker" if i < P["blockers"] else "clutter"
        c.objects.append((f"{kind}_{i}", [p]))
    c.params = {"obstacles": len(placed), "blockers": P["blockers"],
                "cover_clearance_m": r4(min(clearance(S, placed), clearance(G, placed)))}   # of the sphere cover
    c.description = (f"The human among {len(placed)} boxes and cylinders ({P['blockers']} on the arms' straight "
                     f"path), from {'a sampled pose' if c.start else 'rest'} to both arms at sampled joint values.")
    return c


# ----------------------------------------------------------------------------------------------------------
# Apertures (human and bomb robot)

def wall_with_windows(x0, x1, y_range, z_range, windows):
    """A wall x in [x0, x1] over y_range x z_range with rectangular windows (y0, y1, z0, z1), disjoint in y."""
    prims, y = [], y_range[0]
    for wy0, wy1, wz0, wz1 in sorted(windows):
        if wy0 > y:
            prims.append(box_between(x0, x1, y, wy0, *z_range))
        if wz0 > z_range[0]:
            prims.append(box_between(x0, x1, wy0, wy1, z_range[0], wz0))
        if wz1 < z_range[1]:
            prims.append(box_between(x0, x1, wy0, wy1, wz1, z_range[1]))
        y = wy1
    if y < y_range[1]:
        prims.append(box_between(x0, x1, y, y_range[1], *z_range))
    return prims


def place_figure(ctx, c):
    """Start and goal bases: the human stands in place; the bomb robot drives up from back_m behind."""
    if ctx.key == "human":
        return
    P = ctx.P
    c.goal.update({"base_y": ctx.u(-0.15, 0.15)})
    c.start.update({"base_x": -ctx.u(P["back_m"]), "base_y": ctx.u(-0.3, 0.3)})
    if P["yaw"] > 0:
        c.start["base_yaw"] = ctx.u(-P["yaw"], P["yaw"])
    if P["start"] == "stowed":
        for side in ("right", "left"):
            c.start.update({ctx.arm(side)["prefix"] + k: v for k, v in BOMB_STOWED.items()})
    for side in ("right", "left")[P["arms"]:]:   # an arm that does not reach stays out of the way
        c.goal.update({ctx.arm(side)["prefix"] + k: v for k, v in BOMB_STOWED.items()})


def build_aperture(ctx):
    P = ctx.P
    human = ctx.key == "human"
    c = Candidate(ctx.key, {"base_x": (-0.3, 0.3), "base_y": (-0.3, 0.3), "base_z": (-0.3, 0.05)} if human
                  else {"base_x": (-1.8, 0.3), "base_y": (-0.8, 0.8)})
    c.objects.append(("floor", [floor(-2, 2, -2, 2) if human else floor(-2.5, 1.5, -1.8, 1.8)]))
    place_figure(ctx, c)
    c.goal.update(ctx.waist())
    thickness = 0.1
    near = ctx.u(P["wall_distance_m"]) + c.goal.get("base_x", 0.0)
    far = near + thickness
    clear = P["clearance_m"]
    windows, depths = [], []
    for side in arms_for(ctx):
        a = ctx.arm(side)
        width = r4(P["gap_m"] * ctx.rng.uniform(1.0, 1.2))
        height = P["gap_m"]
        for _ in range(300):
            q = dict(c.goal, **ctx.sample(HUMAN_FORWARD if human else BOMB_FORWARD, a["prefix"]))
            spheres, tip = ctx.arm_geometry(q, side)
            depth = tip[0] - far
            if not P["depth_m"][0] <= depth <= P["depth_m"][1]:
                continue
            cut = slab(spheres, near - clear, far + clear)
            (y0, y1), (z0, z1) = extent(cut, 1), extent(cut, 2)
            sy, sz = width - (y1 - y0) - 2 * clear, height - (z1 - z0) - 2 * clear
            if sy < 0 or sz < 0:
                continue
            wy0 = y0 - clear - ctx.rng.uniform(0, sy)
            wz0 = z0 - clear - ctx.rng.uniform(0, sz)
            w = (r4(wy0), r4(wy0 + width), r4(wz0), r4(wz0 + height))
            if any(w[0] < o[1] + 0.06 and o[0] < w[1] + 0.06 for o in windows):
                continue   # windows must leave a post of at least 6 cm between them
            windows.append(w)
            depths.append(r4(depth))
            c.goal = q
            break
        else:
            return None
    z_top = 2.2 if human else 1.8
    c.objects.append(("wall", wall_with_windows(near, far, (-1.5, 1.5), (0.0, z_top), windows)))
    c.params = {"wall_near_face_x_m": r4(near), "wall_thickness_m": thickness,
                "windows_y0_y1_z0_z1_m": [list(w) for w in windows], "depth_m": depths}
    who = "The human" if human else "The bomb robot drives up to a wall and"
    c.description = (f"{who} reaches with {len(windows)} arm{'s' if len(windows) > 1 else ''} through "
                     f"{'a window' if len(windows) == 1 else 'two windows'} of {P['gap_m']:.2f} m in a wall "
                     f"at x = {near:.2f} m, the hand{'s' if len(windows) > 1 else ''} "
                     f"{', '.join('%.2f' % d for d in depths)} m beyond it.")
    return c


# ----------------------------------------------------------------------------------------------------------
# Shelves (human and bomb robot)

def build_shelves(ctx):
    P = ctx.P
    human = ctx.key == "human"
    c = Candidate(ctx.key, {"base_x": (-0.3, 0.3), "base_y": (-0.3, 0.3), "base_z": (-0.3, 0.05)} if human
                  else {"base_x": (-1.8, 0.3), "base_y": (-0.8, 0.8)})
    c.objects.append(("floor", [floor(-2, 2, -2, 2) if human else floor(-2.5, 1.5, -1.8, 1.8)]))
    place_figure(ctx, c)
    c.goal.update(ctx.waist())
    ranges = HUMAN_SHELF if human else BOMB_FORWARD
    board_range = (0.3, 2.0) if human else (0.25, 1.6)
    gap, clear, t = P["gap_m"], P["clearance_m"], 0.02
    width = ctx.u(0.9, 1.2)
    front = None         # the shelf's front (x): set by the first arm, its hand depth_m inside
    near, far = (v + c.goal.get("base_x", 0.0) for v in P["shelf_distance_m"])
    b0 = None            # the top of the goal slot's lower board
    inside = []          # the arms' spheres inside the shelf
    depths = []

    def fits(spheres, tip, lo_top, depth_range, front):
        """The arm's spheres in the shelf if they lie within the slot over lo_top (None: any slot)."""
        depth = tip[0] - front
        if not depth_range[0] <= depth <= depth_range[1]:
            return None
        cut = [s for s in spheres if s[0] + s[3] > front - clear]
        z0, z1 = extent(cut, 2)
        if lo_top is None:
            return cut if z1 - z0 <= gap - 2 * clear else None
        return cut if z0 >= lo_top + clear and z1 <= lo_top + gap - clear else None

    first = None
    for side in arms_for(ctx):
        a = ctx.arm(side)
        arm_ranges = ranges
        if first is not None:   # the second arm into the same slot: near the mirror image of the first
            arm_ranges = {k: (max(lo, first[k] - 0.15), min(hi, first[k] + 0.15)) for k, (lo, hi) in ranges.items()}
        for _ in range(300):
            drawn = ctx.sample(arm_ranges)
            q = dict(c.goal, **{a["prefix"] + k: v for k, v in drawn.items()})
            spheres, tip = ctx.arm_geometry(q, side)
            f = front if front is not None else r4(tip[0] - ctx.u(P["depth_m"]))
            if not near <= f <= far:
                continue
            cut = fits(spheres, tip, b0, P["depth_m"], f)
            if cut is None:
                continue
            front = f
            if b0 is None:
                z0, z1 = extent(cut, 2)
                b0 = r4(z0 - clear - ctx.rng.uniform(0, gap - 2 * clear - (z1 - z0)))
            inside += cut
            depths.append(r4(tip[0] - front))
            c.goal = q
            first = first or drawn
            break
        else:
            return None
    # boards every gap + t, from the slot down and up, within board_range (tops)
    tops = []
    k = 0
    while b0 + k * (gap + t) >= board_range[0]:
        k -= 1
    k += 1
    while b0 + k * (gap + t) <= board_range[1]:
        tops.append(r4(b0 + k * (gap + t)))
        k += 1
    if b0 not in tops or r4(b0 + gap + t) not in tops:
        return None
    slot = tops.index(b0)
    if P["start"] == "other_slot":
        other = slot + 1 if slot + 2 < len(tops) else slot - 1
        if other < 0:
            return None
        a = ctx.arm("right")
        near_goal = {k: (max(lo, first[k] - w), min(hi, first[k] + w))   # the flexing joint moves most
                     for k, (lo, hi) in ranges.items() for w in [0.7 if k == next(iter(ranges)) else 0.35]}
        for _ in range(300):
            q = dict(c.start, **{a["prefix"] + k: v for k, v in ctx.sample(near_goal).items()})
            spheres, tip = ctx.arm_geometry(q, "right")
            cut = fits(spheres, tip, tops[other], (0.04, P["depth_m"][1]), front)
            if cut is not None:
                inside += cut
                c.start = q
                break
        else:
            return None
    y0, y1 = extent(inside, 1)
    width = r4(max(width, y1 - y0 + 2 * clear + 0.1))
    yc = ctx.u(y1 + clear - width / 2, y0 - clear + width / 2)
    depth = r4(max(0.35, max(s[0] + s[3] for s in inside) - front + 0.05))
    top = tops[-1]
    yl, yr = yc - width / 2, yc + width / 2
    boards = [box_between(front, front + depth, yl, yr, z - t, z) for z in tops]
    frame = [box_between(front, front + depth, yl - t, yl, 0.0, top),
             box_between(front, front + depth, yr, yr + t, 0.0, top),
             box_between(front + depth, front + depth + t, yl - t, yr + t, 0.0, top)]
    c.objects.append(("shelf_boards", boards))
    c.objects.append(("shelf_frame", frame))
    c.params = {"shelf_front_x_m": r4(front), "shelf_depth_m": depth, "shelf_width_m": width,
                "shelf_centre_y_m": yc, "board_tops_m": tops, "goal_slot": [tops[slot], r4(tops[slot] + gap)],
                "depth_m": depths}
    if P["start"] == "other_slot":
        c.params["start_slot"] = [tops[other], r4(tops[other] + gap)]
    who = "The human" if human else "The bomb robot drives up to a shelf unit and"
    c.description = (f"{who} reaches with {len(depths)} arm{'s' if len(depths) > 1 else ''} between the boards "
                     f"at {tops[slot]:.2f} and {tops[slot] + gap:.2f} m of a shelf at x = {front:.2f} m, "
                     f"{', '.join('%.2f' % d for d in depths)} m deep"
                     + (f", from the slot at {tops[other]:.2f} m." if P["start"] == "other_slot" else "."))
    return c


# ----------------------------------------------------------------------------------------------------------
# human_low_beam

def build_human_low_beam(ctx):
    P = ctx.P
    c = Candidate("human", {"base_x": (-0.3, 0.3), "base_y": (-0.3, 0.3), "base_z": (-0.3, 0.05)})
    c.objects.append(("floor", [floor(-2, 2, -2, 2)]))
    d, s, clear = ctx.u(P["beam_distance_m"]), P["section_m"], P["clearance_m"]
    x0, x1 = d - s / 2, d + s / 2
    modes = list(P["modes"])
    if modes[0] != modes[1] and ctx.rng.random() < 0.5:
        modes.reverse()
    over_floor, under_ceiling, depths = math.inf, -math.inf, []
    for side, mode in zip(("right", "left"), modes):
        a = ctx.arm(side)
        for _ in range(300):
            q = dict(c.goal, **ctx.sample(HUMAN_OVER if mode == "over" else HUMAN_UNDER, a["prefix"]))
            spheres, tip = ctx.arm_geometry(q, side)
            depth = tip[0] - x1
            if not P["depth_m"][0] <= depth <= P["depth_m"][1]:
                continue
            cut = slab(spheres, x0 - clear, x1 + clear)
            z0, z1 = extent(cut, 2)
            new_floor = min(over_floor, z0 - clear) if mode == "over" else over_floor
            new_ceiling = max(under_ceiling, z1 + clear) if mode == "under" else under_ceiling
            if new_floor - new_ceiling < s:
                continue   # no room for the bar between the arms over it and the arms under it
            over_floor, under_ceiling = new_floor, new_ceiling
            depths.append(r4(depth))
            c.goal = q
            break
        else:
            return None
    # the bar's bottom: between what the arms under it and over it allow
    if math.isinf(under_ceiling):
        bottom = over_floor - s - ctx.rng.uniform(0, 0.1)
    elif math.isinf(over_floor):
        bottom = under_ceiling + ctx.rng.uniform(0, 0.1)
    else:
        bottom = under_ceiling + ctx.rng.uniform(0, over_floor - s - under_ceiling)
    zc = r4(bottom + s / 2)
    if zc - s / 2 < 0.5:
        return None
    pipe = ctx.rng.random() < 0.5
    bar = (Prim("cylinder", (2.4, s / 2), (d, 0.0, zc), PIPE_ALONG_Y) if pipe
           else box((d, 0.0, zc), (s, 2.4, s)))
    posts = [box_between(d - 0.04, d + 0.04, y - 0.04, y + 0.04, 0.0, zc + s / 2) for y in (-1.16, 1.16)]
    c.objects.append(("beam", [bar]))
    c.objects.append(("posts", posts))
    c.params = {"beam_x_m": d, "beam_z_m": zc, "section_m": s, "shape": "pipe" if pipe else "box",
                "modes": {"right": modes[0], "left": modes[1]}, "depth_m": depths}
    c.description = (f"The human before a horizontal {'pipe' if pipe else 'bar'} ({s:.2f} m thick, centre at "
                     f"x = {d:.2f} m, z = {zc:.2f} m), from rest to the right arm reaching {modes[0]} it and the "
                     f"left arm {modes[1]} it, the hands {', '.join('%.2f' % v for v in depths)} m beyond.")
    return c


# ----------------------------------------------------------------------------------------------------------
# The bomb robot in a room: clutter and the doorway under a low lintel

def room(c):
    c.objects.append(("floor", [box_between(-2.0, 5.0, -2.2, 2.2, -0.11, -0.01)]))
    c.objects.append(("outer_walls", [box_between(-2.1, -2.0, -2.3, 2.3, 0.0, 2.4),
                                      box_between(5.0, 5.1, -2.3, 2.3, 0.0, 2.4),
                                      box_between(-2.0, 5.0, 2.2, 2.3, 0.0, 2.4),
                                      box_between(-2.0, 5.0, -2.3, -2.2, 0.0, 2.4)]))


def segment_distance(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    n = ax * ax + ay * ay
    t = 0.0 if n == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / n))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


def polyline_distance(p, pts):
    return min(segment_distance(p, a, b) for a, b in zip(pts, pts[1:]))


def robot_radius(ctx, *qs):
    """The robot's horizontal reach from its base point over the configurations (sphere cover)."""
    out = 0.0
    for q in qs:
        bx, by = q.get("base_x", 0.0), q.get("base_y", 0.0)
        out = max(out, max(math.hypot(s[0] - bx, s[1] - by) + s[3] for s in ctx.body(q)))
    return out


def crate_or_drum(ctx, x, y, size_range=(0.3, 0.8)):
    if ctx.rng.random() < 0.5:
        return box((x, y, 0.0), (ctx.u(size_range), ctx.u(size_range), 1.0), ctx.u(-math.pi, math.pi)), "crate"
    return drum(x, y, ctx.u(size_range[0] / 2, size_range[1] / 2 * 0.9), 1.0), "drum"


def finish_on_floor(p, height):
    """The crate or drum standing on the floor, `height` tall."""
    if p.kind == "box":
        return Prim("box", (p.dims[0], p.dims[1], height), (p.pos[0], p.pos[1], height / 2), p.quat)
    return Prim("cylinder", (height, p.dims[1]), (p.pos[0], p.pos[1], height / 2))


def scatter(ctx, route, half_width, count, keep_out=lambda x, y: False):
    """`count` crates and drums in the room, clear of the route by half_width."""
    placed = []
    for n in range(count):
        for _ in range(100):
            x, y = ctx.u(-1.8, 4.8), ctx.u(-2.0, 2.0)
            p, kind = crate_or_drum(ctx, x, y)
            rho = horizontal_radius(p)
            if polyline_distance((x, y), route) < half_width + rho or keep_out(x, y):
                continue
            placed.append((kind, finish_on_floor(p, ctx.u(0.3, 1.0))))
            break
        else:
            return None
    return placed


def bomb_ends(ctx, c, x_start, x_goal):
    c.start = {"base_x": ctx.u(x_start - 0.2, x_start + 0.2), "base_y": ctx.u(-1.0, 1.0),
               "base_yaw": ctx.u(-0.5, 0.5)}
    c.goal = {"base_x": ctx.u(x_goal - 0.2, x_goal + 0.2), "base_y": ctx.u(-1.0, 1.0),
              "base_yaw": ctx.u(-0.5, 0.5)}
    for side in ("right", "left"):
        c.goal.update(ctx.sample(BOMB_CARRY, ctx.arm(side)["prefix"]))


def build_bomb_clutter(ctx):
    P = ctx.P
    c = Candidate("bomb", {"base_x": (-1.5, 4.5), "base_y": (-1.6, 1.6)})
    room(c)
    bomb_ends(ctx, c, -1.0, 3.6)
    # start and goal on one side of the room; the corridor kept free detours along the other side
    side = 1 if ctx.rng.random() < 0.5 else -1
    c.start["base_y"], c.goal["base_y"] = side * ctx.u(0.2, 1.0), side * ctx.u(0.2, 1.0)
    S, G = (c.start["base_x"], c.start["base_y"]), (c.goal["base_x"], c.goal["base_y"])
    radius = robot_radius(ctx, c.start, c.goal)
    hw = radius + P["margin_m"]
    wy = -side * r4(2.2 - radius - ctx.u(0.05, 0.25))
    w1 = (r4(S[0] + (G[0] - S[0]) * ctx.u(0.2, 0.35)), wy)
    w2 = (r4(S[0] + (G[0] - S[0]) * ctx.u(0.65, 0.8)), wy)
    route = [S, w1, w2, G]
    placed = []
    for b in range(P["blockers"]):
        f = ctx.rng.uniform(0.4, 0.6)
        bx, by = S[0] + f * (G[0] - S[0]), S[1] + f * (G[1] - S[1])
        room_left = polyline_distance((bx, by), route) - hw - 0.05
        if room_left < 0.25:
            return None
        r = min(room_left, 0.55)
        p = drum(bx, by, r, ctx.u(0.6, 1.0)) if ctx.rng.random() < 0.5 else \
            box((bx, by, 0.4), (r * 1.4, r * 1.4, 0.8), ctx.u(-math.pi, math.pi))
        placed.append(("blocker", p))
    more = scatter(ctx, route, hw, P["obstacles"])
    if more is None:
        return None
    placed += more
    for i, (kind, p) in enumerate(placed):
        c.objects.append((f"{kind}_{i}", [p]))
    c.params = {"corridor_m": [list(S), list(w1), list(w2), list(G)], "corridor_half_width_m": r4(hw),
                "obstacles": len(placed)}
    c.description = (f"The bomb robot crosses a room among {len(placed)} crates and drums "
                     f"({P['blockers']} on the straight line), arms to a carrying pose.")
    return c


def build_bomb_low_beam(ctx):
    P = ctx.P
    c = Candidate("bomb", {"base_x": (-1.5, 4.5), "base_y": (-1.6, 1.6)})
    room(c)
    xw = ctx.u(1.2, 1.8)
    bomb_ends(ctx, c, -0.9, xw + 1.8)
    c.start["base_y"] = ctx.u(-0.8, 0.8)
    c.goal["base_y"] = ctx.u(-0.8, 0.8)
    yo = ctx.u(-0.5, 0.5)
    w, h = P["opening_m"], P["lintel_m"]
    x0, x1 = xw - 0.1, xw + 0.1
    c.objects.append(("dividing_wall", [box_between(x0, x1, -2.2, yo - w / 2, 0.0, 2.4),
                                        box_between(x0, x1, yo + w / 2, 2.2, 0.0, 2.4),
                                        box_between(x0, x1, yo - w / 2, yo + w / 2, h, 2.4)]))
    S, G = (c.start["base_x"], c.start["base_y"]), (c.goal["base_x"], c.goal["base_y"])
    hw = robot_radius(ctx, c.start, c.goal) + 0.3
    route = [S, (xw - 0.8, yo), (xw + 0.8, yo), G]
    more = scatter(ctx, route, hw, P["obstacles"], keep_out=lambda x, y: abs(x - xw) < 0.9)
    if more is None:
        return None
    for i, (kind, p) in enumerate(more):
        c.objects.append((f"{kind}_{i}", [p]))
    c.params = {"wall_x_m": xw, "opening_y_m": [r4(yo - w / 2), r4(yo + w / 2)], "lintel_m": h,
                "obstacles": len(more)}
    c.description = (f"The bomb robot (1.39 m high) drives through a {w:.2f} m doorway at x = {xw:.2f} m under "
                     f"its lintel at {h:.2f} m, among {len(more)} crates and drums.")
    return c


FAMILIES = {
    "human_clutter": ("human", build_human_clutter),
    "human_aperture": ("human", build_aperture),
    "human_low_beam": ("human", build_human_low_beam),
    "human_shelves": ("human", build_shelves),
    "bomb_clutter": ("bomb", build_bomb_clutter),
    "bomb_aperture": ("bomb", build_aperture),
    "bomb_shelves": ("bomb", build_shelves),
    "bomb_low_beam": ("bomb", build_bomb_low_beam),
}

# ----------------------------------------------------------------------------------------------------------
# Writing files


def ordered(fig_key, q, base_limits):
    """q's (joint, value) pairs in the figure's order (base joints first), zeros left out."""
    spec, fig = FIGURES[fig_key], figure(fig_key)
    names = [n for n in spec["base_joints"]] + fig.order
    unknown = set(q) - set(names)
    if unknown:
        raise AssertionError(f"unknown joints {sorted(unknown)}")
    out = []
    for n in names:
        v = q.get(n, 0.0)
        if n in fig.joints:
            lo, hi = fig.joints[n].lower, fig.joints[n].upper
        elif n == "base_yaw":
            lo, hi = base_limits.get(n, (-math.pi, math.pi))
        else:
            lo, hi = base_limits[n]
        if not lo <= v <= hi:
            raise AssertionError(f"{n} = {v} outside [{lo}, {hi}]")
        if v != 0:
            out.append((n, v))
    return out


def flow_map(pairs, fmt=f4):
    return "{" + ", ".join(f"{k}: {fmt(v)}" for k, v in pairs) + "}"


def problem_yaml(c, name, header, scene_file, out_dir, start=None, goal=None, fmt=f4):
    spec = FIGURES[c.figure_key]
    rel = lambda p: os.path.relpath(os.path.join(ROOT, p), out_dir)
    start = ordered(c.figure_key, c.start, c.base_limits) if start is None else start
    goal = ordered(c.figure_key, c.goal, c.base_limits) if goal is None else goal
    origin = ", ".join(f4(v) for v in spec["origin"])
    limits = ", ".join(f"{k}: [{f4(lo)}, {f4(hi)}]" for k, (lo, hi) in c.base_limits.items())
    lines = header + [
        "format: anthroplan-problem/1",
        f"name: {name}",
        f"figure: {rel(spec['urdf'])}",
        f"srdf: {rel(spec['srdf'])}",
        "base:",
        f"  type: {spec['base_type']}",
        f"  origin: {{xyz: [{origin}], rpy: [0, 0, 0]}}",
        f"  limits: {{{limits}}}",
        f"scene: {scene_file}",
        f"start: {flow_map(start, fmt)}",
        f"goal: {flow_map(goal, fmt)}",
    ]
    return "\n".join(lines) + "\n"


def scene_yaml(c, name, header):
    lines = header + [f"name: {name}", "world:", "  collision_objects:"]
    for oid, prims in c.objects:
        lines += [f"    - id: {oid}", "      header: {frame_id: world}", "      primitives:"]
        for p in prims:
            lines.append(f"        - {{type: {p.kind}, dimensions: [{', '.join(f4(d) for d in p.dims)}]}}")
        lines.append("      primitive_poses:")
        for p in prims:
            lines.append(f"        - {{position: [{', '.join(f4(v) for v in p.pos)}], "
                         f"orientation: [{', '.join(f6(v) for v in p.quat)}]}}")
    return "\n".join(lines) + "\n"


def wrap(text, prefix="# ", width=110):
    out, line = [], prefix
    for word in text.split():
        if len(line) + len(word) + 1 > width and line != prefix:
            out.append(line.rstrip())
            line = prefix
        line += word + " "
    out.append(line.rstrip())
    return out


def yaml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return f4(v)
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(yaml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {yaml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


# ----------------------------------------------------------------------------------------------------------
# Checking with anthroplan

def anthroplan_check(binary, path):
    """0 valid, 1 invalid; raises on anything else."""
    try:
        proc = subprocess.run([binary, "check", path, "--brief"], capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise GenerationError(f"anthroplan check {path}: {e}")
    if proc.returncode not in (0, 1):
        raise GenerationError(f"anthroplan check {path}: exit {proc.returncode}: {proc.stderr.strip()}")
    # The brief verdict line ("NAME start ok goal ok"): a binary that exits 0 without it checked nothing.
    line = proc.stdout.strip().splitlines()[-1].split() if proc.stdout.strip() else []
    if len(line) < 5 or line[-4] != "start" or line[-2] != "goal" or (proc.returncode == 0) != (line[-3] == line[-1] == "ok"):
        raise GenerationError(f"anthroplan check {path}: no verdict line (\"NAME start ok goal ok\") in its output: "
                              f"is {binary} anthroplan?")
    return proc.returncode


def probe_order(n):
    """1..n-1 by bisection: the midpoint first, then the midpoints of the halves, and so on."""
    order, intervals = [], [(0, n)]
    while intervals:
        following = []
        for lo, hi in intervals:
            mid = (lo + hi) // 2
            if lo < mid < hi:
                order.append(mid)
                following += [(lo, mid), (mid, hi)]
        intervals = following
    return order


def straight_line_blocked(c, binary, out_dir, staging, tag, scene_file):
    """Whether the straight start-goal motion is blocked: the parameters t of the first two samples that one
    `anthroplan check` call found not both valid, or None where every sample (steps of at most PROBE_STEP in
    every joint, midpoint first) is valid."""
    start = dict(ordered(c.figure_key, c.start, c.base_limits))
    goal = dict(ordered(c.figure_key, c.goal, c.base_limits))
    names = [n for n, _ in ordered(c.figure_key, dict(start, **goal), c.base_limits)]
    step = max(abs(goal.get(n, 0.0) - start.get(n, 0.0)) for n in names) if names else 0.0
    n = max(2, math.ceil(step / PROBE_STEP - 1e-9))
    ks = probe_order(n)
    path = os.path.join(staging, f".probe-{tag}.yaml")
    try:
        for i in range(0, len(ks), 2):
            pair = ks[i:i + 2]
            qs = [[(m, round(start.get(m, 0.0) + k / n * (goal.get(m, 0.0) - start.get(m, 0.0)), 6)) for m in names]
                  for k in pair]
            a, b = qs[0], qs[-1]
            with open(path, "w") as f:
                f.write(problem_yaml(c, f"probe-{tag}", [], scene_file, out_dir, start=a, goal=b, fmt=f6))
            if anthroplan_check(binary, path) == 1:
                return [k / n for k in pair]
        return None
    finally:
        if os.path.exists(path):
            os.remove(path)


# ----------------------------------------------------------------------------------------------------------
# Generation

def generate_one(i, sub_seed, a, staging, out_dir):
    fig_key, build = FAMILIES[a.family]
    params = PARAMETERS[a.family][a.difficulty]
    tag = f"{i:04d}"
    problem_file, scene_file = f"{tag}.yaml", f"{tag}.scene.yaml"
    name = f"{a.family}-{a.difficulty}-{tag}"
    rejected = {"screened": 0, "invalid": 0, "trivial": 0}
    for k in range(a.max_attempts):
        if a.abort.is_set():
            raise GenerationError("stopped")
        seed_k = sub_seed + k
        c = build(Ctx(random.Random(seed_k), params, fig_key))
        if c is not None:
            ctx = Ctx(None, params, fig_key)
            obstacles = c.obstacles()
            if clearance(ctx.body(c.start), obstacles) < 0 or clearance(ctx.body(c.goal), obstacles) < 0:
                c = None
        if c is None:
            rejected["screened"] += 1
            continue
        header = wrap(f"Generated by experiments/generate_problems.py (generator {GENERATOR_VERSION}): "
                      f"--family {a.family} --difficulty {a.difficulty} --seed {a.seed}, problem {tag}, "
                      f"sub-seed {seed_k}. Regenerate it; do not edit (see index.yaml).") + wrap(c.description)
        with open(os.path.join(staging, scene_file), "w") as f:
            f.write(scene_yaml(c, name, header + ["# MoveIt planning-scene YAML, metres."]))
        with open(os.path.join(staging, problem_file), "w") as f:
            f.write(problem_yaml(c, name, header, scene_file, out_dir))
        if anthroplan_check(a.anthroplan, os.path.join(staging, problem_file)) == 1:
            rejected["invalid"] += 1
            continue
        blocked = None
        if a.difficulty != "easy":
            blocked = straight_line_blocked(c, a.anthroplan, out_dir, staging, tag, scene_file)
            if blocked is None:
                rejected["trivial"] += 1
                continue
        entry = {"file": problem_file, "scene": scene_file, "name": name, "first_sub_seed": sub_seed,
                 "sub_seed": seed_k, "rejected": rejected,
                 "straight_line": "not tested" if blocked is None else
                 "blocked (an invalid sample among t = " + ", ".join(f4(t) for t in blocked) + ")"}
        entry["parameters"] = c.params
        return entry
    for f in (problem_file, scene_file):
        if os.path.exists(os.path.join(staging, f)):
            os.remove(os.path.join(staging, f))
    raise GenerationError(f"problem {tag}: no acceptable problem in {a.max_attempts} sub-seeds from {sub_seed} "
                          f"(rejected: {rejected['screened']} by the Python screen, {rejected['invalid']} by "
                          f"anthroplan check, {rejected['trivial']} with a free straight line); try another "
                          f"--seed or more --max-attempts")


def index_yaml(a, entries):
    params = PARAMETERS[a.family][a.difficulty]
    lines = [
        "# The problems of one generate_problems.py run. Regenerate with (from the repository root):",
        f"#   experiments/generate_problems.py --family {a.family} --difficulty {a.difficulty} --count {a.count} "
        f"--seed {a.seed} -o DIR",
        "format: anthroplan-generated/1",
        f"generator: experiments/generate_problems.py",
        f"generator_version: {GENERATOR_VERSION}",
        f"family: {a.family}",
        f"figure: {FAMILIES[a.family][0]}",
        f"difficulty: {a.difficulty}",
        f"seed: {a.seed}",
        f"count: {a.count}",
        f"difficulty_parameters: {yaml_value(params)}",
        "checks: anthroplan check (start and goal valid)" + (
            "; straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)"
            if a.difficulty != "easy" else ""),
        "problems:",
    ]
    for e in entries:
        lines.append(f"  - file: {e['file']}")
        for key in ("scene", "name", "first_sub_seed", "sub_seed", "rejected", "straight_line", "parameters"):
            v = e[key]
            lines.append(f"    {key}: " + (f'"{v}"' if key == "straight_line" else yaml_value(v)))
    return "\n".join(lines) + "\n"


def parse_args(argv):
    class Parser(argparse.ArgumentParser):
        def error(self, message):
            raise UsageError(message)

    ap = Parser(prog="generate_problems.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--family")
    ap.add_argument("--difficulty")
    ap.add_argument("--count", type=int)
    ap.add_argument("--seed", type=int)
    ap.add_argument("-o", "--output")
    ap.add_argument("--anthroplan", default=os.path.join(ROOT, "build", "anthroplan"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--max-attempts", type=int, default=60)
    ap.add_argument("--force", action="store_true", help="replace an existing non-empty output directory")
    ap.add_argument("--list", action="store_true", help="print the families and their parameters")
    a = ap.parse_args(argv)
    if a.list:
        others = [o for o, v in (("--family", a.family), ("--difficulty", a.difficulty), ("--count", a.count),
                                 ("--seed", a.seed), ("-o", a.output)) if v is not None]
        if others:
            raise UsageError(f"--list takes no other option (it lists every family), not {', '.join(others)}")
        return a
    missing = [o for o, v in (("--family", a.family), ("--difficulty", a.difficulty), ("--count", a.count),
                              ("--seed", a.seed), ("-o", a.output)) if v is None]
    if missing:
        raise UsageError(f"missing {', '.join(missing)}")
    if a.family not in FAMILIES:
        raise UsageError(f"--family: unknown family '{a.family}' (expected one of {', '.join(FAMILIES)})")
    if a.difficulty not in DIFFICULTIES:
        raise UsageError(f"--difficulty: expected easy, medium or hard, not '{a.difficulty}'")
    if not 1 <= a.count <= 9999:
        raise UsageError(f"--count: expected 1 to 9999, not {a.count}")
    if a.seed < 0:
        raise UsageError(f"--seed: expected a non-negative integer, not {a.seed}")
    if a.jobs < 1:
        raise UsageError(f"--jobs: expected at least 1, not {a.jobs}")
    if a.max_attempts < 1:
        raise UsageError(f"--max-attempts: expected at least 1, not {a.max_attempts}")
    if not (os.path.isfile(a.anthroplan) and os.access(a.anthroplan, os.X_OK)):
        raise UsageError(f"--anthroplan: no executable {a.anthroplan} (build first, or name the binary)")
    a.anthroplan = os.path.abspath(a.anthroplan)
    if not a.output.strip():
        raise UsageError("-o: expected the directory of the set, not an empty path")
    out = os.path.abspath(a.output)
    if os.path.exists(out) and not os.path.isdir(out):
        raise UsageError(f"-o {a.output}: exists and is not a directory")
    if os.path.isdir(out) and os.listdir(out):
        if not a.force:
            raise UsageError(f"-o {a.output}: directory exists and is not empty (--force replaces it)")
        # --force replaces a generated set, never another directory (-o . would be the working directory).
        if not is_generated_set(out):
            raise UsageError(f"-o {a.output}: not a generated set (no index.yaml of format anthroplan-generated/1): "
                             f"--force replaces only a set this program wrote")
        if out == os.path.abspath(os.getcwd()) or os.path.commonpath([out, os.getcwd()]) == out:
            raise UsageError(f"-o {a.output}: the working directory or one above it")
    parent = os.path.dirname(out)
    if os.path.exists(parent) and not os.path.isdir(parent):
        raise UsageError(f"-o {a.output}: {parent} is not a directory")
    a.output = out
    a.abort = threading.Event()
    return a


def is_generated_set(path):
    """Whether `path` holds a set this program wrote: its index.yaml says format anthroplan-generated/1."""
    index = os.path.join(path, "index.yaml")
    try:
        with open(index, encoding="utf-8") as f:
            head = f.read(4096)
    except (OSError, UnicodeDecodeError):
        return False
    return any(line.strip() == "format: anthroplan-generated/1" for line in head.splitlines())


def main(argv):
    try:
        a = parse_args(argv)
    except UsageError as e:
        print(f"generate_problems: {e}\nusage: generate_problems.py --family FAMILY --difficulty easy|medium|hard "
              f"--count N --seed S -o DIR [--anthroplan BIN] [--jobs N] [--max-attempts N] [--force] [--list]",
              file=sys.stderr)
        return 2
    if a.list:
        for fam, levels in PARAMETERS.items():
            print(f"{fam}:  # figure {FAMILIES[fam][0]}")
            for level, params in levels.items():
                print(f"  {level}: {yaml_value(params)}")
        return 0
    figure(FAMILIES[a.family][0])   # parsed once, before the threads
    master = random.Random(a.seed)
    sub_seeds = [master.randrange(1, 2 ** 31) for _ in range(a.count)]
    parent = os.path.dirname(a.output)
    try:
        os.makedirs(parent, exist_ok=True)
    except OSError as e:
        print(f"generate_problems: -o: cannot create {parent}: {e}", file=sys.stderr)
        return 2
    staging = tempfile.mkdtemp(prefix="." + os.path.basename(a.output) + ".tmp-", dir=parent)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(staging, 0o777 & ~umask)   # mkdtemp's 0700 would be the set's mode once renamed
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            futures = [pool.submit(generate_one, i, s, a, staging, a.output) for i, s in enumerate(sub_seeds)]
            try:
                entries = [f.result() for f in futures]
            except BaseException:
                a.abort.set()           # the other problems stop at their next attempt
                for f in futures:
                    f.cancel()
                raise
        with open(os.path.join(staging, "index.yaml"), "w") as f:
            f.write(index_yaml(a, entries))
        old = None
        if os.path.isdir(a.output):
            old = tempfile.mkdtemp(prefix="." + os.path.basename(a.output) + ".old-", dir=parent)
            os.rename(a.output, os.path.join(old, "set"))
        os.rename(staging, a.output)
        staging = None
        if old:
            shutil.rmtree(old)
    except GenerationError as e:
        print(f"generate_problems: {a.family} {a.difficulty} seed {a.seed}: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("generate_problems: interrupted; nothing written", file=sys.stderr)
        return 130
    finally:
        if staging and os.path.isdir(staging):
            shutil.rmtree(staging)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BrokenPipeError:  # the output's reader stopped early (| head): not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(0)

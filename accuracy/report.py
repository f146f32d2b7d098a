#!/usr/bin/python3
"""npm run accuracy: RotLab against three.js, gl-matrix, GLM, Eigen and scipy,
each measured against a 50-digit mpmath reference evaluated on the same double
inputs, on random rotations and next to the singularities. Writes
docs/accuracy.md and build/accuracy/results.json.

Usage: /usr/bin/python3 accuracy/report.py [--quick] [--no-docs] [--module DIR]
(npm run accuracy first runs bench/setup.sh accuracy, which builds the wasm
module and build/accuracy/peers_native.) --module DIR measures another build
of the wasm module (DIR/rotlab_core.{js,wasm}) and writes only to
build/accuracy/<DIR's name>/.
"""
import json
import math
import os
import random
import subprocess
import sys
import time
import warnings
from multiprocessing import Pool

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference as R  # noqa: E402
from reference import mp, mpf  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "build", "accuracy")

SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = SEQS + [s.lower() for s in SEQS]
LIBS = [("rotlab", "RotLab"), ("three", "three.js"), ("glmatrix", "gl-matrix"), ("glm", "GLM"), ("eigen", "Eigen"), ("scipy", "scipy")]
LIB_NAME = dict(LIBS)
DECADES = list(range(4, 13))  # 1e-4 ... 1e-12

# What each op takes and gives; the error measure follows the output kind.
OPS = [
    ("quatFromEuler", "Euler → quaternion", "quat"),
    ("matrixFromEuler", "Euler → matrix", "matrix"),
    ("eulerFromQuat", "quaternion → Euler", "euler"),
    ("eulerFromMatrix", "matrix → Euler", "euler"),
    ("matrixFromQuat", "quaternion → matrix", "matrix"),
    ("quatFromMatrix", "matrix → quaternion", "quat"),
    ("quatFromAxisAngle", "axis-angle → quaternion", "quat"),
    ("matrixFromAxisAngle", "axis-angle → matrix", "matrix"),
    ("axisAngleFromQuat", "quaternion → axis-angle", "axisAngle"),
    ("axisAngleFromMatrix", "matrix → axis-angle", "axisAngle"),
    ("quatFromRotvec", "rotation vector → quaternion", "quat"),
    ("matrixFromRotvec", "rotation vector → matrix", "matrix"),
    ("rotvecFromQuat", "quaternion → rotation vector", "rotvec"),
    ("rotvecFromMatrix", "matrix → rotation vector", "rotvec"),
    ("slerp", "slerp", "quat"),
    ("rotateVector", "rotate vector", "vector"),
]
OP_LABEL = {o: l for o, l, _ in OPS}
OP_KIND = {o: k for o, _, k in OPS}

CLASS_LABEL = {
    "random": "random",
    "small": "angles 1e-12 … 1e-4",
    "nearPi": "π − 1e-4 … π − 1e-12",
    "halfTurn": "exact half turns",
    "gimbal": "gimbal lock, ± 1e-10 and exact",
    "near": "q0 ≈ q1 (1e-12 … 1e-4 apart, and equal)",
    "negative": "q0·q1 < 0 (random, and q1 ≈ −q0)",
}

# ---------------------------------------------------------------------------
# Cases: every input is a double; the exact rotation it was rounded from only
# chooses the neighbourhood, the reference is evaluated on the doubles.


class Gen:
    def __init__(self, seed, scale):
        self.r = random.Random(seed)
        self.scale = scale
        self.cases = []

    def add(self, op, seq, x, cls, desc):
        x = [float(v) for v in x]
        self.cases.append({"id": len(self.cases), "op": op, "seq": seq or "-", "x": x, "cls": cls, "desc": desc})

    def n(self, k):
        return max(1, int(round(k * self.scale)))

    # exact (mp) random things
    def unit3(self):
        return R.normalize([mpf(self.r.gauss(0, 1)) for _ in range(3)])

    def unit4(self):
        return R.normalize([mpf(self.r.gauss(0, 1)) for _ in range(4)])

    def angle(self, lo=-1.0, hi=1.0):
        return mpf(self.r.uniform(lo, hi)) * mp.pi


def fmt_axis(u):
    return "(" + ", ".join(f"{float(c):.3g}" for c in u) + ")"


def half_turn_axes(g, k):
    s2, s3 = 1 / mp.sqrt(2), 1 / mp.sqrt(3)
    fixed = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (s2, s2, 0), (0, s2, -s2), (s3, s3, s3), (-s3, s3, s3)]
    return [tuple(mpf(c) for c in a) for a in fixed] + [g.unit3() for _ in range(k)]


def exact_rotations(g, cls, k_random):
    """(quaternion, description) of exact rotations in one class."""
    out = []
    if cls == "random":
        for _ in range(g.n(k_random)):
            out.append((g.unit4(), "random rotation"))
    elif cls in ("small", "nearPi"):
        for d in DECADES:
            for _ in range(g.n(12)):
                u = g.unit3()
                th = mpf(10) ** (-d) if cls == "small" else mp.pi - mpf(10) ** (-d)
                s = mp.sin(th / 2)
                name = f"1e-{d}" if cls == "small" else f"π − 1e-{d}"
                out.append(((mp.cos(th / 2), s * u[0], s * u[1], s * u[2]), f"angle {name} about {fmt_axis(u)}"))
    elif cls == "halfTurn":
        for u in half_turn_axes(g, g.n(33)):
            out.append(((mpf(0), u[0], u[1], u[2]), f"half turn about {fmt_axis(u)}"))
    return out


def matrix_doubles(q):
    r = R.matrix_from_quat(q)
    return [r[i][j] for i in range(3) for j in range(3)]


def singular_middle(seq):
    return [mpf(0), mp.pi] if seq[0].upper() == seq[2].upper() else [-mp.pi / 2, mp.pi / 2]


def middle_name(v):
    return {0: "0", 1: "π", 0.5: "π/2", -0.5: "−π/2"}[round(float(v / mp.pi), 1)]


def generate(scale):
    g = Gen(20240601, scale)
    deltas = [(mpf(0), ""), (mpf("1e-10"), " + 1e-10"), (mpf("-1e-10"), " − 1e-10")]

    # Euler angles in.
    for op in ("quatFromEuler", "matrixFromEuler"):
        for seq in SEQS:
            proper = seq[0].upper() == seq[2].upper()
            for _ in range(g.n(16)):
                mid = g.angle(0, 1) if proper else g.angle(-0.5, 0.5)
                g.add(op, seq, [g.angle(), mid, g.angle()], "random", f"{seq}, random angles")
            for d in DECADES:
                e = [mpf(10) ** (-d) * mpf(g.r.uniform(0.5, 1)) * g.r.choice((-1, 1)) for _ in range(3)]
                g.add(op, seq, e, "small", f"{seq}, angles ±1e-{d}")
                e = [(mp.pi - mpf(10) ** (-d) * mpf(g.r.uniform(0.5, 1))) * g.r.choice((-1, 1)) for _ in range(3)]
                g.add(op, seq, e, "nearPi", f"{seq}, angles ±(π − 1e-{d})")
            for s in singular_middle(seq):
                for dv, dn in deltas:
                    for _ in range(g.n(2)):
                        g.add(op, seq, [g.angle(), s + dv, g.angle()], "gimbal", f"{seq}, middle {middle_name(s)}{dn}")

    # Euler angles out.
    for op in ("eulerFromQuat", "eulerFromMatrix"):
        for seq in SEQS:
            make = (lambda q: q) if op == "eulerFromQuat" else matrix_doubles
            for cls, k in (("random", 16), ("small", 0), ("nearPi", 0), ("halfTurn", 0)):
                rots = exact_rotations(g, cls, k)
                if cls in ("small", "nearPi"):
                    rots = rots[:: max(1, len(rots) // 9)]  # one per decade and sequence
                if cls == "halfTurn":
                    rots = rots[:4]
                for q, desc in rots:
                    g.add(op, seq, make(q), cls, f"{seq}, {desc}")
            for s in singular_middle(seq):
                for dv, dn in deltas:
                    for _ in range(g.n(2)):
                        a, c = g.angle(), g.angle()
                        q = R.quat_from_euler(seq, [a, s + dv, c])
                        g.add(op, seq, make(q), "gimbal", f"{seq}, middle {middle_name(s)}{dn}, first {float(a):.3g}, third {float(c):.3g}")

    # A rotation in, in each representation.
    for cls in ("random", "small", "nearPi", "halfTurn"):
        rots = exact_rotations(g, cls, 300)
        for q, desc in rots:
            u, th = R.axis_angle_from_quat(q)
            if cls == "halfTurn":
                th = mp.pi
            g.add("matrixFromQuat", None, q, cls, desc)
            g.add("quatFromMatrix", None, matrix_doubles(q), cls, desc)
            g.add("axisAngleFromQuat", None, q, cls, desc)
            g.add("axisAngleFromMatrix", None, matrix_doubles(q), cls, desc)
            g.add("rotvecFromQuat", None, q, cls, desc)
            g.add("rotvecFromMatrix", None, matrix_doubles(q), cls, desc)
            g.add("quatFromAxisAngle", None, list(u) + [th], cls, desc)
            g.add("matrixFromAxisAngle", None, list(u) + [th], cls, desc)
            g.add("quatFromRotvec", None, [c * th for c in u], cls, desc)
            g.add("matrixFromRotvec", None, [c * th for c in u], cls, desc)
            v = [mpf(g.r.gauss(0, 1)) for _ in range(3)]
            g.add("rotateVector", None, list(q) + v, cls, desc)

    # slerp.
    def rot(u, th):
        s = mp.sin(th / 2)
        return (mp.cos(th / 2), s * u[0], s * u[1], s * u[2])

    for _ in range(g.n(300)):
        q0, q1 = g.unit4(), g.unit4()
        cls = "negative" if sum(a * b for a, b in zip(q0, q1)) < 0 else "random"
        g.add("slerp", None, list(q0) + list(q1) + [g.r.random()], cls, "random pair" if cls == "random" else "random pair, q0·q1 < 0")
    for d in DECADES:
        for _ in range(g.n(12)):
            q0 = g.unit4()
            q1 = R.qmul(q0, rot(g.unit3(), mpf(10) ** (-d)))
            t = g.r.random()
            g.add("slerp", None, list(q0) + list(q1) + [t], "near", f"q1 = q0 turned by 1e-{d}, t = {t:.3g}")
            q1 = R.qmul(q0, rot(g.unit3(), mpf(10) ** (-d)))
            g.add("slerp", None, list(q0) + [-c for c in q1] + [t], "negative", f"q1 = −(q0 turned by 1e-{d}), t = {t:.3g}")
    for _ in range(g.n(12)):
        q0 = g.unit4()
        t = g.r.random()
        g.add("slerp", None, list(q0) + list(q0) + [t], "near", f"q1 = q0, t = {t:.3g}")
    return g.cases


def write_cases(cases, path):
    with open(path, "w") as f:
        for c in cases:
            f.write(f"{c['id']} {c['op']} {c['seq']} " + " ".join(repr(v) for v in c["x"]) + "\n")


def read_outputs(path, outs):
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) < 2:
                continue
            cid, lib = int(parts[0]), parts[1]
            if len(parts) > 2 and parts[2] == "ERR":
                outs.setdefault(cid, {})[lib] = ("ERR", " ".join(parts[3:]))
            else:
                outs.setdefault(cid, {})[lib] = [float(v) for v in parts[2:]]


# ---------------------------------------------------------------------------
# scipy, vectorised per op (and sequence).

def wxyz(q):
    return q[:, [3, 0, 1, 2]]


def xyzw(q):
    return q[:, [1, 2, 3, 0]]


def run_scipy(cases, outs):
    groups = {}
    for c in cases:
        groups.setdefault((c["op"], c["seq"]), []).append(c)
    warnings.simplefilter("ignore")
    for (op, seq), cs in groups.items():
        x = np.array([c["x"] for c in cs])
        y = None
        if op == "quatFromEuler":
            y = wxyz(Rotation.from_euler(seq, x).as_quat())
        elif op == "matrixFromEuler":
            y = Rotation.from_euler(seq, x).as_matrix().reshape(-1, 9)
        elif op == "eulerFromQuat":
            y = Rotation.from_quat(xyzw(x)).as_euler(seq)
        elif op == "eulerFromMatrix":
            y = Rotation.from_matrix(x.reshape(-1, 3, 3)).as_euler(seq)
        elif op == "matrixFromQuat":
            y = Rotation.from_quat(xyzw(x)).as_matrix().reshape(-1, 9)
        elif op == "quatFromMatrix":
            y = wxyz(Rotation.from_matrix(x.reshape(-1, 3, 3)).as_quat())
        elif op == "quatFromRotvec":
            y = wxyz(Rotation.from_rotvec(x).as_quat())
        elif op == "matrixFromRotvec":
            y = Rotation.from_rotvec(x).as_matrix().reshape(-1, 9)
        elif op == "rotvecFromQuat":
            y = Rotation.from_quat(xyzw(x)).as_rotvec()
        elif op == "rotvecFromMatrix":
            y = Rotation.from_matrix(x.reshape(-1, 3, 3)).as_rotvec()
        elif op == "rotateVector":
            y = Rotation.from_quat(xyzw(x[:, :4])).apply(x[:, 4:7])
        elif op == "slerp":
            y = []
            for row in x:
                s = Slerp([0, 1], Rotation.from_quat(xyzw(np.array([row[:4], row[4:8]]))))
                y.append(wxyz(s([row[8]]).as_quat())[0])
            y = np.array(y)
        if y is not None:
            for c, v in zip(cs, y):
                outs.setdefault(c["id"], {})["scipy"] = [float(t) for t in v]


# ---------------------------------------------------------------------------
# Reference and errors, one case at a time (in worker processes).

HALF_TURN_TOL = mpf("1e-14")  # axis sign free when the reference angle is this close to π


def deg_input(x):
    """The radians gl-matrix's quat.fromEuler works with, given x * 180 / Math.PI degrees."""
    return [mpf(v * 180 / math.pi) * mp.pi / 180 for v in x]


def axis_angle_error(out, u, th):
    o = [mpf(v) for v in out]
    # (u, a) is the rotation (-u, 2 pi - a): a library whose angle is in
    # [0, 2 pi) (GLM, gl-matrix) is compared in RotLab's range [0, pi].
    a = o[3] % (2 * mp.pi)
    if a > mp.pi:
        o = [-o[0], -o[1], -o[2], 2 * mp.pi - a]
    else:
        o[3] = a
    angle_err = abs(o[3] - th) / th if th > 0 else abs(o[3])
    if th == 0:
        return angle_err
    d = R.norm([a - b for a, b in zip(o[:3], u)])
    if mp.pi - th <= HALF_TURN_TOL:
        d = min(d, R.norm([a + b for a, b in zip(o[:3], u)]))
    return max(angle_err, d)


def rotvec_error(out, u, th):
    o = [mpf(v) for v in out]
    ref = [c * th for c in u]
    d = R.norm([a - b for a, b in zip(o, ref)])
    if th > 0 and mp.pi - th <= HALF_TURN_TOL:
        d = min(d, R.norm([a + b for a, b in zip(o, ref)]))
    return d / th if th > 0 else d


def errors(item):
    c, outs = item
    op, seq, x = c["op"], c["seq"], c["x"]
    kind = OP_KIND[op]

    # The reference: a unit quaternion (and what the output kind needs).
    def ref_quat(x_in):
        if op in ("quatFromEuler", "matrixFromEuler"):
            return R.quat_from_euler(seq, x_in)
        if op in ("eulerFromQuat", "matrixFromQuat", "axisAngleFromQuat", "rotvecFromQuat"):
            return R.normalize([mpf(v) for v in x_in])
        if op in ("eulerFromMatrix", "quatFromMatrix", "axisAngleFromMatrix", "rotvecFromMatrix"):
            return R.quat_from_matrix([x_in[0:3], x_in[3:6], x_in[6:9]])
        if op in ("quatFromAxisAngle", "matrixFromAxisAngle"):
            return R.quat_from_axis_angle(x_in[:3], x_in[3])
        if op in ("quatFromRotvec", "matrixFromRotvec"):
            return R.quat_from_rotvec(x_in)
        if op == "slerp":
            return R.slerp(x_in[:4], x_in[4:8], x_in[8])
        if op == "rotateVector":
            return R.normalize([mpf(v) for v in x_in[:4]])
        raise ValueError(op)

    qref = ref_quat(x)
    extra = {}
    if op == "rotateVector":
        vref = R.rotate(x[:4], x[4:7])
        vlen = R.norm([mpf(v) for v in x[4:7]])
    if kind in ("axisAngle", "rotvec"):
        u, th = R.axis_angle_from_quat(qref)
    if kind == "matrix":
        mref = R.matrix_from_quat(qref)

    result = {}
    for lib, y in outs.items():
        if lib == "rotlab-batch":  # compared with rotlab's numbers, not the reference
            continue
        if isinstance(y, tuple):  # the call threw
            result[lib] = {"err": float("inf"), "note": y[1]}
            continue
        if any(not math.isfinite(v) for v in y):
            result[lib] = {"err": float("inf"), "note": "not finite"}
            continue
        q = qref
        if lib == "glmatrix" and op == "quatFromEuler":
            q = R.quat_from_euler(seq, deg_input(x))
        if op == "slerp" and lib == "glm-mix":
            q = R.slerp(x[:4], x[4:8], x[8], shortest=False)
        if kind == "quat":
            e = R.quat_error(y, q)
        elif kind == "matrix":
            e = R.matrix_error(y, mref)
        elif kind == "euler":
            e = R.rotation_distance(R.quat_from_euler(seq, y), q)
        elif kind == "axisAngle":
            e = axis_angle_error(y, u, th)
        elif kind == "rotvec":
            e = rotvec_error(y, u, th)
        elif kind == "vector":
            e = R.norm([mpf(a) - b for a, b in zip(y, vref)]) / vlen
        result[lib] = {"err": float(e)}
    return c["id"], result


# ---------------------------------------------------------------------------
# The report.

def fmt(e):
    if e is None:
        return "N/A"
    if e == float("inf"):
        return "fails"
    if e < 1e-40:
        return "0"
    return f"{e:.1e}"


def summarise(cases, errs):
    rows = {}
    for c in cases:
        key = (c["op"], c["cls"])
        row = rows.setdefault(key, {})
        for lib, r in errs[c["id"]].items():
            row.setdefault(lib, []).append((r["err"], c["id"]))
    table = []
    for op, _, _ in OPS:
        for cls in CLASS_LABEL:
            if (op, cls) not in rows:
                continue
            row = rows[(op, cls)]
            cells = {}
            for lib, v in row.items():
                es = sorted(e for e, _ in v)
                worst = max(v, key=lambda t: t[0])
                cells[lib] = {"n": len(v), "median": es[len(es) // 2] if len(es) % 2 else 0.5 * (es[len(es) // 2 - 1] + es[len(es) // 2]),
                              "worst": worst[0], "worstCase": worst[1]}
            # Against each peer on the cases both have: RotLab's worst there,
            # the peer's, and RotLab's worst input among them.
            vs = {}
            for lib, _ in LIBS[1:]:
                if lib not in row:
                    continue
                pe = dict((i, e) for e, i in row[lib])
                re = [(e, i) for e, i in row.get("rotlab", []) if i in pe]
                if not re:
                    continue
                rw = max(re)
                vs[lib] = {"rotlabWorst": rw[0], "rotlabWorstCase": rw[1], "peerThere": pe[rw[1]], "peerWorst": max(pe.values()), "n": len(re)}
            table.append({"op": op, "cls": cls, "cells": cells, "vs": vs})
    return table


def not_best(table):
    """(row, peer, comparison) where the peer's worst error is below RotLab's
    worst on the cases both handle, the largest ratio first."""
    out = []
    for row in table:
        for lib, v in row["vs"].items():
            if v["peerWorst"] < v["rotlabWorst"]:
                ratio = v["rotlabWorst"] / v["peerWorst"] if v["peerWorst"] > 0 else float("inf")
                out.append((row, lib, v, ratio))
    out.sort(key=lambda t: -t[3])
    return out


def describe(case):
    x = case["x"]
    nums = ", ".join(f"{v:.17g}" for v in x)
    return f"{case['desc']} (case {case['id']}: {nums})"


def contract_floor(case, angles):
    """For Euler angles returned with the third angle 0 (contract v1.2's rule
    within 2^-50 of gimbal lock; v1 had it in the whole 1e-7 band): the least
    error any first and middle angle can reach with the third 0 and the middle
    in the contract's range, by a local search in 50 digits from the returned
    ones (or None)."""
    seq = case["seq"]
    if angles[2] != 0:
        return None
    proper = seq[0].upper() == seq[2].upper()
    lo, hi = (mpf(0), mp.pi) if proper else (-mp.pi / 2, mp.pi / 2)
    x, seqs = case["x"], seq
    if case["op"] == "eulerFromQuat":
        q = R.normalize([mpf(v) for v in x])
    else:
        q = R.quat_from_matrix([x[0:3], x[3:6], x[6:9]])

    def err(a, b):
        return R.rotation_distance(R.quat_from_euler(seqs, [a, min(max(b, lo), hi), mpf(0)]), q)

    a, b = mpf(angles[0]), mpf(angles[1])
    best, step = err(a, b), mpf("1e-8")
    while step > mpf("1e-24"):
        moved = False
        for da, db in ((step, 0), (-step, 0), (0, step), (0, -step), (step, step), (-step, -step), (step, -step), (-step, step)):
            e = err(a + da, b + db)
            if e < best:
                a, b, best, moved = a + da, b + db, e, True
                break
        if not moved:
            step /= 2
    return float(best)


def write_markdown(table, cases, meta, path):
    by_id = {c["id"]: c for c in cases}
    L = []
    A = L.append
    A("# Accuracy")
    A("")
    A("Written by `npm run accuracy` (accuracy/report.py); do not edit by hand.")
    A(f"Last run: {meta['date']} UTC, {meta['cases']} cases, {meta['seconds']:.0f} s.")
    A("")
    A("Every library gets the same double inputs; its outputs are compared with the exact result for those doubles, "
      "computed with mpmath at 50 significant digits (accuracy/reference.py). Each cell is **median / worst** error over the "
      "cases of the row that the library supports (N/A: no function for this conversion or these sequences). "
      "Bold: the smallest worst error of the row (ties all bold).")
    A("")
    A("Errors, by output:")
    A("")
    A("- quaternion: ‖q − q_ref‖ with the sign of q chosen to make it smallest (q and −q are the same rotation); q_ref is a unit quaternion, so a result that is not unit counts;")
    A("- matrix: Frobenius norm ‖M − M_ref‖;")
    A("- Euler angles: the angle (rad) of the rotation between the rotation the returned angles produce (evaluated exactly) and the reference, so any valid split at gimbal lock and any angle range is right;")
    A("- axis-angle: the larger of the relative angle error |θ − θ_ref| / θ_ref and the axis error ‖u − u_ref‖ (with u_ref's sign free within 1e-14 of π);")
    A("- rotation vector: ‖r − r_ref‖ / ‖r_ref‖ (sign free within 1e-14 of π);")
    A("- rotated vector: ‖v − v_ref‖ / ‖v‖.")
    A("")
    A("Reference inputs: a quaternion is normalised first, an axis too; a matrix stands for its nearest rotation (polar factor, by Newton's iteration in 50 digits), since a rounded rotation matrix is orthogonal only to about 1e-16. Exact half turns: the quaternion (0, u) and the rounded 2uuᵀ − I (whose nearest rotation is then a half turn only to about 1e-16; hence the 1e-14 above); an axis-angle input with angle `Math.PI` (π − 1.2e-16).")
    A("")
    b = meta["batch"]
    A(f"The batch functions (`rl.batch`: Euler → quaternion, quaternion → Euler, quaternion → matrix, matrix → quaternion, slerp, rotate vectors) were run on the same cases: "
      + (f"they return exactly (bit for bit) what the single-item functions return on all {b['cases']} of them, so the RotLab column holds for both."
         if b["differ"] == 0 else f"**they differ from the single-item functions on {b['differ']} of {b['cases']} cases** (e.g. cases {b['examples']}); the RotLab column is the single-item functions."))
    A("")
    hdr = " | ".join(name for _, name in LIBS)
    A(f"| conversion | inputs | {hdr} |")
    A("| --- | --- | " + " | ".join("---" for _ in LIBS) + " |")
    for row in table:
        cells = row["cells"]
        worsts = [cells[l]["worst"] for l, _ in LIBS if l in cells]
        best = min(worsts)
        out = []
        for lib, _ in LIBS:
            if lib not in cells:
                out.append("N/A")
                continue
            cl = cells[lib]
            s = f"{fmt(cl['median'])} / {fmt(cl['worst'])}"
            if cl["worst"] <= best:
                s = f"**{s}**"
            out.append(s)
        A(f"| {OP_LABEL[row['op']]} | {CLASS_LABEL[row['cls']]} ({cells['rotlab']['n']}) | " + " | ".join(out) + " |")
    A("")
    A("In brackets: the number of cases in the row (RotLab's; a peer with fewer sequences has fewer).")
    A("")

    # RotLab not the most accurate.
    A("## Rows where RotLab is not the most accurate")
    A("")
    bad = not_best(table)
    if bad:
        A("A peer's worst error is below RotLab's, both taken over the cases the peer supports (for GLM's single Euler sequence, say, RotLab's `xyz` cases only). "
          "Largest ratio first; *material* marks a ratio above 2 (the rest differ by about an ulp, where which library wins a worst case is partly luck of rounding). "
          "The input is RotLab's worst case among them, with the peer's error on that same input. "
          "*contract* marks a row whose worst input RotLab returns with the third angle 0: the contract (api.md, v1.2) has it so where the rotation is within 2⁻⁵⁰ rad of gimbal lock "
          "(the split is not unique to working precision there; in the rest of the 1e-7 band the angles reproduce the rotation), "
          "and a rotation that is not exactly locked then cannot be reproduced exactly by any first and middle angle; the least error they can reach (a local search in 50 digits, the middle angle in the contract's range) is given, and RotLab's is that. "
          "The peers return three free angles there.")
        A("")
        A("| conversion | inputs | peer | peer worst | RotLab worst | ratio | RotLab's worst input (peer's error there) |")
        A("| --- | --- | --- | --- | --- | --- | --- |")
        floors = meta.get("floors", {})
        for row, lib, v, ratio in bad:
            mark = " *material*" if ratio > 2 else ""
            floor = floors.get(str(v["rotlabWorstCase"]))
            if ratio > 2 and floor is not None and floor >= 0.99 * v["rotlabWorst"]:
                mark = f" *contract* (least possible with the third angle 0: {fmt(floor)})"
            A(f"| {OP_LABEL[row['op']]} | {CLASS_LABEL[row['cls']]} | {LIB_NAME[lib]} | {fmt(v['peerWorst'])} | {fmt(v['rotlabWorst'])} | {ratio:.2g}{mark} | {describe(by_id[v['rotlabWorstCase']])} ({fmt(v['peerThere'])}) |")
    else:
        A("None: on every row RotLab's worst error is the smallest or tied.")
    A("")
    med = []
    for row in table:
        cells = row["cells"]
        r = cells["rotlab"]
        better = [f"{name} {fmt(cells[lib]['median'])}" for lib, name in LIBS[1:] if lib in cells and cells[lib]["median"] < r["median"]]
        if better:
            med.append(f"| {OP_LABEL[row['op']]} | {CLASS_LABEL[row['cls']]} | {fmt(r['median'])} | {', '.join(better)} |")
    if med:
        A("Rows where a peer's median error is below RotLab's:")
        A("")
        A("| conversion | inputs | RotLab median | lower medians |")
        A("| --- | --- | --- | --- |")
        L.extend(med)
        A("")

    # GLM mix.
    A("## GLM `mix`")
    A("")
    A("`glm::mix(q0, q1, t)` is GLM's oriented spherical interpolation: unlike `glm::slerp` it does not negate q1 when q0·q1 < 0 and so takes the longer arc there by design. It is measured against the exact oriented interpolation (no negation), all slerp cases:")
    A("")
    A("| inputs | median / worst | worst input |")
    A("| --- | --- | --- |")
    for row in table:
        if row["op"] == "slerp" and "glm-mix" in row["cells"]:
            cl = row["cells"]["glm-mix"]
            A(f"| {CLASS_LABEL[row['cls']]} | {fmt(cl['median'])} / {fmt(cl['worst'])} | {describe(by_id[cl['worstCase']])} |")
    A("")

    # Worst inputs.
    A("## Worst cases")
    A("")
    A("For each row, each library's worst input (all the numbers of every case are in build/accuracy/results.json; the case number finds it there).")
    A("")
    for row in table:
        A(f"**{OP_LABEL[row['op']]}, {CLASS_LABEL[row['cls']]}**")
        A("")
        for lib, name in LIBS:
            if lib in row["cells"]:
                cl = row["cells"][lib]
                A(f"- {name}: {fmt(cl['worst'])} at {describe(by_id[cl['worstCase']])}")
        A("")

    A("## What each library is asked")
    A("")
    A("| conversion | RotLab | three.js | gl-matrix | GLM | Eigen | scipy |")
    A("| --- | --- | --- | --- | --- | --- | --- |")
    for op, fns in FUNCTIONS.items():
        A(f"| {OP_LABEL[op]} | " + " | ".join(fns) + " |")
    A("")
    A("Sequences: RotLab and scipy all 24; three.js, gl-matrix the 6 intrinsic Tait–Bryan orders they name (three's `'XYZ'` is Rx Ry Rz, gl-matrix's `'xyz'` is qx qy qz); "
      "GLM's `eulerAngleXYZ`/`extractEulerAngleXYZ` family the 12 intrinsic sequences, its quaternion constructor from a vec3 and `eulerAngles` extrinsic `xyz`; "
      "Eigen the 12 intrinsic sequences (`eulerAngles(a0, a1, a2)`, and the product of three `AngleAxisd` the other way). "
      "gl-matrix's `quat.fromEuler` takes degrees: it is given x·180/π (in double) and measured against the exact rotation for those degrees. "
      "Layouts (x,y,z,w quaternions, column-major matrices, three's Matrix4) are converted exactly; no library's numbers are changed.")
    A("")
    A(f"Versions: {meta['versions']}.")
    A("")
    A("## Rerun")
    A("")
    A("```sh")
    A("npm run accuracy                              # installs what is missing, builds, runs, writes this page")
    A("/usr/bin/python3 accuracy/report.py --quick   # fewer cases, docs untouched")
    A("```")
    A("")
    A("accuracy/report.py makes the cases, runs accuracy/peers.cjs (RotLab through the wasm module's contract functions, three.js, gl-matrix) and build/accuracy/peers_native (accuracy/peers_native.cpp: GLM, Eigen), calls scipy itself, and evaluates the reference in parallel processes.")
    A("")
    with open(path, "w") as f:
        f.write("\n".join(L))


FUNCTIONS = {
    "quatFromEuler": ["`quatFromEuler`", "`Quaternion.setFromEuler`", "`quat.fromEuler` (degrees)", "`dquat(dvec3)` (xyz)", "`AngleAxisd` product", "`from_euler().as_quat()`"],
    "matrixFromEuler": ["`matrixFromEuler`", "`Matrix4.makeRotationFromEuler`", "N/A", "`eulerAngleXYZ` …", "`AngleAxisd` product", "`from_euler().as_matrix()`"],
    "eulerFromQuat": ["`eulerFromQuat`", "`Euler.setFromQuaternion`", "N/A", "`eulerAngles` (xyz)", "`toRotationMatrix().eulerAngles`", "`from_quat().as_euler()`"],
    "eulerFromMatrix": ["`eulerFromMatrix`", "`Euler.setFromRotationMatrix`", "N/A", "`extractEulerAngleXYZ` …", "`eulerAngles`", "`from_matrix().as_euler()`"],
    "matrixFromQuat": ["`matrixFromQuat`", "`Matrix4.makeRotationFromQuaternion`", "`mat3.fromQuat`", "`mat3_cast`", "`toRotationMatrix`", "`from_quat().as_matrix()`"],
    "quatFromMatrix": ["`quatFromMatrix`", "`Quaternion.setFromRotationMatrix`", "`quat.fromMat3`", "`quat_cast`", "`Quaterniond(Matrix3d)`", "`from_matrix().as_quat()`"],
    "quatFromAxisAngle": ["`quatFromAxisAngle`", "`Quaternion.setFromAxisAngle`", "`quat.setAxisAngle`", "`angleAxis`", "`Quaterniond(AngleAxisd)`", "N/A"],
    "matrixFromAxisAngle": ["`matrixFromAxisAngle`", "`Matrix4.makeRotationAxis`", "`mat4.fromRotation`", "`rotate(dmat4(1), …)`", "`AngleAxisd.toRotationMatrix`", "N/A"],
    "axisAngleFromQuat": ["`axisAngleFromQuat`", "N/A", "`quat.getAxisAngle`", "`axis`, `angle`", "`AngleAxisd(Quaterniond)`", "N/A"],
    "axisAngleFromMatrix": ["`axisAngleFromMatrix`", "N/A", "N/A", "N/A", "`AngleAxisd(Matrix3d)`", "N/A"],
    "quatFromRotvec": ["`quatFromRotvec`", "N/A", "N/A", "N/A", "N/A", "`from_rotvec().as_quat()`"],
    "matrixFromRotvec": ["`matrixFromRotvec`", "N/A", "N/A", "N/A", "N/A", "`from_rotvec().as_matrix()`"],
    "rotvecFromQuat": ["`rotvecFromQuat`", "N/A", "N/A", "N/A", "N/A", "`from_quat().as_rotvec()`"],
    "rotvecFromMatrix": ["`rotvecFromMatrix`", "N/A", "N/A", "N/A", "N/A", "`from_matrix().as_rotvec()`"],
    "slerp": ["`slerp`", "`Quaternion.slerpQuaternions`", "`quat.slerp`", "`slerp` (and `mix`, below)", "`Quaterniond.slerp`", "`Slerp([0, 1], …)(t)`"],
    "rotateVector": ["`rotateVector`", "`Vector3.applyQuaternion`", "`vec3.transformQuat`", "`dquat * dvec3`", "`Quaterniond * Vector3d`", "`from_quat().apply()`"],
}


def versions():
    def pkg(name):
        try:
            with open(os.path.join(ROOT, "node_modules", name, "package.json")) as f:
                return json.load(f)["version"]
        except OSError:
            return "?"

    def dpkg(name):
        try:
            return subprocess.run(["dpkg-query", "-W", "-f=${Version}", name], capture_output=True, text=True).stdout or "?"
        except OSError:
            return "?"

    import mpmath
    return (f"three.js {pkg('three')}, gl-matrix {pkg('gl-matrix')}, GLM {dpkg('libglm-dev')}, Eigen {dpkg('libeigen3-dev')}, "
            f"scipy {scipy.__version__}, numpy {np.__version__}, mpmath {mpmath.__version__}, Node {subprocess.run(['node', '--version'], capture_output=True, text=True).stdout.strip()}; "
            f"RotLab: the wasm module (Emscripten {dpkg('emscripten')})")


def main():
    global BUILD
    quick = "--quick" in sys.argv
    docs = "--no-docs" not in sys.argv and not quick
    native_dir = BUILD
    if "--module" in sys.argv:
        # Another build of the wasm module: results go to build/accuracy/<its name>/.
        module = os.path.abspath(sys.argv[sys.argv.index("--module") + 1])
        os.environ["ROTLAB_MODULE"] = module
        name = os.path.basename(module.rstrip("/"))
        if name == "wasm":  # build/variants/NAME/wasm
            name = os.path.basename(os.path.dirname(module.rstrip("/")))
        BUILD = os.path.join(BUILD, name)
        docs = False
    t0 = time.time()
    os.makedirs(BUILD, exist_ok=True)
    cases = generate(0.25 if quick else 3.0)
    print(f"accuracy: {len(cases)} cases")
    cases_file = os.path.join(BUILD, "cases.txt")
    write_cases(cases, cases_file)
    js_out, native_out = os.path.join(BUILD, "out_js.txt"), os.path.join(BUILD, "out_native.txt")
    p1 = subprocess.Popen(["node", os.path.join(ROOT, "accuracy", "peers.cjs"), cases_file, js_out])
    p2 = subprocess.Popen([os.path.join(native_dir, "peers_native"), cases_file, native_out])
    outs = {}
    run_scipy(cases, outs)
    if p1.wait() != 0 or p2.wait() != 0:
        sys.exit("accuracy: a peer program failed")
    read_outputs(js_out, outs)
    read_outputs(native_out, outs)
    print(f"accuracy: outputs in {time.time() - t0:.0f} s; evaluating the reference")
    errs = {}
    with Pool(os.cpu_count()) as pool:
        for cid, r in pool.imap_unordered(errors, [(c, outs.get(c["id"], {})) for c in cases], chunksize=32):
            errs[cid] = r
    table = summarise(cases, errs)
    # rl.batch against the single-item functions, number for number.
    batch = {"cases": 0, "differ": []}
    for c in cases:
        o = outs.get(c["id"], {})
        if "rotlab-batch" in o:
            batch["cases"] += 1
            a, b = o["rotlab-batch"], o.get("rotlab")
            if isinstance(a, tuple) or isinstance(b, tuple) or a != b:
                batch["differ"].append(c["id"])
    meta = {"date": time.strftime("%Y-%m-%d %H:%M", time.gmtime()), "cases": len(cases), "seconds": time.time() - t0, "versions": versions(),
            "batch": {"cases": batch["cases"], "differ": len(batch["differ"]), "examples": batch["differ"][:5]}}

    # Console summary: each row's worst per library.
    w = 34
    print(f"\n{'conversion, inputs':<{w}} " + " ".join(f"{name:>10}" for _, name in LIBS) + "   (worst error)")
    for row in table:
        print(f"{(OP_LABEL[row['op']] + ', ' + row['cls'])[:w]:<{w}} " + " ".join(f"{fmt(row['cells'][l]['worst']) if l in row['cells'] else 'N/A':>10}" for l, _ in LIBS))
    bad = not_best(table)
    by_id = {c["id"]: c for c in cases}
    floors = {}
    for row, lib, v, ratio in bad:
        cid = v["rotlabWorstCase"]
        y = outs.get(cid, {}).get("rotlab")
        if ratio > 2 and OP_KIND[row["op"]] == "euler" and isinstance(y, list) and str(cid) not in floors:
            f = contract_floor(by_id[cid], y)
            if f is not None:
                floors[str(cid)] = f
    meta["floors"] = floors
    print(f"\naccuracy: rl.batch gives exactly the single-item results on {batch['cases'] - len(batch['differ'])} of {batch['cases']} cases"
          + (f" (differs at cases {batch['differ'][:5]})" if batch["differ"] else ""))
    print(f"accuracy: {len(bad)} (row, peer) pairs where a peer's worst error is below RotLab's (same cases), {sum(1 for b in bad if b[3] > 2)} by more than 2x:")
    for row, lib, v, ratio in bad:
        if ratio > 2:
            floor = floors.get(str(v["rotlabWorstCase"]))
            note = f" (third angle 0 by the contract; least possible {fmt(floor)})" if floor is not None and floor >= 0.99 * v["rotlabWorst"] else ""
            print(f"  {OP_LABEL[row['op']]}, {row['cls']}: {LIB_NAME[lib]} {fmt(v['peerWorst'])} < RotLab {fmt(v['rotlabWorst'])} at case {v['rotlabWorstCase']}{note}")

    with open(os.path.join(BUILD, "results.json"), "w") as f:
        json.dump({"meta": meta, "table": table, "cases": cases, "errors": {str(k): v for k, v in errs.items()}}, f)
    if docs:
        os.makedirs(os.path.join(ROOT, "docs"), exist_ok=True)
        write_markdown(table, cases, meta, os.path.join(ROOT, "docs", "accuracy.md"))
        print("accuracy: wrote docs/accuracy.md")
    else:
        write_markdown(table, cases, meta, os.path.join(BUILD, "accuracy.md"))
        print(f"accuracy: wrote {os.path.relpath(os.path.join(BUILD, 'accuracy.md'), ROOT)}")
    print(f"accuracy: {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()

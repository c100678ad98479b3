#!/usr/bin/python3
"""The everyday corpus: robot arms and rotations in whole degrees, each as a whole quatcalc
process (start-up included), timed, and each value checked against an independent
double-precision computation in numpy/SciPy (homogeneous DH matrices, Hamilton products written
out, SciPy's Rotation for Euler angles, scipy.linalg.expm/logm for ScLERP). Prints a table;
asserts nothing (a value off by more than 1e-12 is marked WRONG).

    bench/everyday.py QUATCALC [RUNS]
"""
import json
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.linalg import expm, logm
from scipy.spatial.transform import Rotation

QC = sys.argv[1]
RUNS = int(sys.argv[2]) if len(sys.argv) > 2 else 7
DEG = np.pi / 180


def quat(axis, deg):
    axis = np.array(axis, float)
    axis /= np.linalg.norm(axis)
    h = deg * DEG / 2
    return np.concatenate([[np.cos(h)], np.sin(h) * axis])


def qmul(p, q):
    a, v = p[0], p[1:]
    b, u = q[0], q[1:]
    return np.concatenate([[a * b - v @ u], a * u + b * v + np.cross(v, u)])


def qrot(q, x):
    qc = np.concatenate([[q[0]], -q[1:]])
    return qmul(qmul(q, np.concatenate([[0], x])), qc)[1:]


def rmat(q):
    return Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()


def dh(theta, d, a, alpha):
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])


UR5 = [(0.089159, 0, np.pi / 2), (0, -0.425, 0), (0, -0.39225, 0), (0.10915, 0, np.pi / 2), (0.09465, 0, -np.pi / 2),
       (0.0823, 0, 0)]
UR5_QC = ["0.089159, 0, π/2", "0, -0.425, 0", "0, -0.39225, 0", "0.10915, 0, π/2", "0.09465, 0, -π/2", "0.0823, 0, 0"]
PUMA = [(0, 0, np.pi / 2), (0, 0.4318, 0), (0.15005, 0.0203, -np.pi / 2), (0.4318, 0, np.pi / 2), (0, 0, -np.pi / 2),
        (0, 0, 0)]
PUMA_QC = ["0, 0, π/2", "0, 0.4318, 0", "0.15005, 0.0203, -π/2", "0.4318, 0, π/2", "0, 0, -π/2", "0, 0, 0"]


def chain(table, table_qc, joints):
    m = np.eye(4)
    for (d, a, alpha), th in zip(table, joints):
        m = m @ dh(th * DEG, d, a, alpha)
    text = " * ".join(f"dh({th}°, {row})" for th, row in zip(joints, table_qc))
    return m, text


def cases():
    out = []
    for name, table, tq, joints in [("UR5", UR5, UR5_QC, [17, -23, 41, 12, -77, 5]),
                                     ("UR5", UR5, UR5_QC, [90, -45, 30, 0, 60, -120]),
                                     ("PUMA 560", PUMA, PUMA_QC, [10, -35, 62, 7, 44, -13])]:
        m, text = chain(table, tq, joints)
        out.append((f"{name} {joints} tool point", f"T = {text}; F(T, [0, 0, 0])",
                    np.concatenate([[1, 0, 0], m[:3, 3]]), lambda v: np.concatenate([v[:3], v[5:]])))
        out.append((f"{name} {joints} matrix", f"matrix({text})", m, None))
    for axes, angles in [([[0, 0, 1], [1, 0, 0]], [37, 23]), ([[1, 2, 3], [3, 2, 1]], [1, 7]),
                         ([[1, 1, 0], [0, 1, 1], [1, 0, 1]], [13, 29, 41]),
                         ([[1, 2, 2], [2, -1, 0], [0, 0, 1], [1, 1, 1]], [11, 57, 89, 3])]:
        q = np.array([1.0, 0, 0, 0])
        for a, t in zip(axes, angles):
            q = qmul(q, quat(a, t))
        text = " * ".join(f"rot({a}, {t}°)" for a, t in zip(axes, angles))
        out.append((f"{len(axes)} rotations {angles}", text, q, None))
        out.append((f"R of a point, {len(axes)} rotations", f"R({text}, [1, -2, 3])", qrot(q, np.array([1, -2, 3])),
                    None))
        out.append((f"matrix of {len(axes)} rotations", f"matrix({text})", rmat(q), None))
    for seq in ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]:
        for s in (seq, seq.lower()):
            angles = [37, 23, 41] if s[0].lower() != s[2].lower() else [37, 63, 41]
            out.append((f"euler round trip {s}", f'euler(fromeuler("{s}", {angles[0]}°, {angles[1]}°, {angles[2]}°), "{s}")',
                        np.array(angles) * DEG, None))
    for t in ["0.37", "0.5", "0.123"]:
        q0, q1 = quat([1, 0, 0], 37), quat([0, 1, 0], 71)
        rel = qmul(np.concatenate([[q0[0]], -q0[1:]]), q1)
        ang = np.arctan2(np.linalg.norm(rel[1:]), rel[0])
        tt = float(t)
        powr = np.concatenate([[np.cos(tt * ang)], np.sin(tt * ang) * rel[1:] / np.linalg.norm(rel[1:])])
        out.append((f"slerp t = {t}", f"slerp(rot([1, 0, 0], 37°), rot([0, 1, 0], 71°), {t})", qmul(q0, powr), None))
    # ScLERP between two degree poses, against expm/logm of the homogeneous matrices
    m0 = np.eye(4)
    m0[:3, :3] = rmat(quat([0, 0, 1], 30))
    m0[:3, 3] = [1, 2, 0]
    m1 = np.eye(4)
    m1[:3, :3] = rmat(quat([1, 1, 0], 80))
    m1[:3, 3] = [0.5, -1, 2]
    for t in ["0.25", "0.6"]:
        m = m0 @ expm(float(t) * logm(np.linalg.inv(m0) @ m1)).real
        out.append((f"sclerp t = {t}",
                    f"matrix(sclerp(trans([1, 2, 0]) * rot([0, 0, 1], 30°), trans([0.5, -1, 2]) * rot([1, 1, 0], 80°), {t}))",
                    m, None))
    return out


def values(obj):
    v = obj["value"]
    return np.array(v, float).flatten()


def main():
    rows = []
    for name, expr, ref, pick in cases():
        times = []
        for _ in range(RUNS):
            t0 = time.perf_counter()
            p = subprocess.run([QC, "--format", "json", "-e", expr], capture_output=True, text=True)
            times.append((time.perf_counter() - t0) * 1000)
        lines = [json.loads(line) for line in p.stdout.splitlines()]
        last = lines[-1] if lines else {"error": p.stderr.strip()}
        if "error" in last:
            rows.append((name, statistics.median(times), max(times), "-", float("inf"), last["error"]))
            continue
        got = values(last)
        if pick is not None:
            got = pick(got)
        err = float(np.max(np.abs(got - np.array(ref, float).flatten())))
        rows.append((name, statistics.median(times), max(times), "exact" if last["exact"] else "ball", err,
                     last["text"][:60]))
    print(f"{'case':44} {'median ms':>9} {'max ms':>7} {'kind':>5} {'max |err|':>10}  text")
    for name, med, mx, kind, err, text in rows:
        flag = "" if err <= 1e-12 else "  WRONG"
        print(f"{name:44} {med:9.1f} {mx:7.1f} {kind:>5} {err:10.1e}  {text}{flag}")
    meds = [r[1] for r in rows]
    print(f"\n{len(rows)} cases: median {statistics.median(meds):.1f} ms, slowest median {max(meds):.1f} ms, "
          f"slowest run {max(r[2] for r in rows):.1f} ms; {sum(r[4] <= 1e-12 for r in rows)} within 1e-12 "
          f"of numpy/SciPy")


main()

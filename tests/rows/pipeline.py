"""--rows in a pipeline: random poses and points written as CSV by this script, transformed by
quatcalc (F of a pose made from the columns), read back with the csv module and compared with
numpy's rotation matrix R(q) x + t to 1e-12; in the lecture's order and scalar-last (xyzw);
and URDF origins against numpy's Rz(yaw) Ry(pitch) Rx(roll)."""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np

quatcalc = sys.argv[1]
rng = np.random.default_rng(23)


def matrix(w, x, y, z):
    # the rotation matrix of a unit quaternion, written out (Shoemake 1985)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


failures = 0
with tempfile.TemporaryDirectory() as tmp:
    n = 200
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    t = rng.uniform(-5, 5, size=(n, 3))
    p = rng.uniform(-5, 5, size=(n, 3))
    for order in ("wxyz", "xyzw"):
        path = os.path.join(tmp, "poses-" + order + ".csv")
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            qcols = ["qw", "qx", "qy", "qz"] if order == "wxyz" else ["qx", "qy", "qz", "qw"]
            w.writerow(qcols + ["tx", "ty", "tz", "px", "py", "pz"])
            for i in range(n):
                qi = list(q[i]) if order == "wxyz" else [q[i][1], q[i][2], q[i][3], q[i][0]]
                w.writerow([repr(float(v)) for v in qi + list(t[i]) + list(p[i])])
        # the quaternion as a tuple in the session's order, so the statement differs by order
        tup = "(qw, qx, qy, qz)" if order == "wxyz" else "(qx, qy, qz, qw)"
        program = f"T = trans([tx, ty, tz]) * {tup}; vec(dual(F(T, [px, py, pz])))"
        for mode in ([], ["--approx"]):
            r = subprocess.run([quatcalc, "--rows", path, "--order", order, "--format", "csv"] + mode +
                               ["-e", program], capture_output=True, text=True, timeout=100)
            if r.returncode != 0:
                print("quatcalc failed:", r.returncode, r.stderr)
                sys.exit(1)
            rows = list(csv.reader(r.stdout.splitlines()))
            if rows[0] != ["x", "y", "z"] or len(rows) != n + 1:
                print("unexpected header or row count:", rows[0], len(rows))
                sys.exit(1)
            got = np.array([[float(c) for c in row] for row in rows[1:]])
            want = np.array([matrix(*q[i]) @ p[i] + t[i] for i in range(n)])
            err = np.max(np.abs(got - want))
            print(order, mode or ["exact"], "max |quatcalc - numpy| =", err)
            if not err < 1e-12:
                failures += 1
        # a pose out, ROS-style under xyzw: x, y, z, qx, qy, qz, qw
        if order == "xyzw":
            r = subprocess.run([quatcalc, "--rows", path, "--order", order, "--format", "csv", "-e",
                                f"trans([tx, ty, tz]) * {tup}"], capture_output=True, text=True, timeout=100)
            rows = list(csv.reader(r.stdout.splitlines()))
            if rows[0] != ["x", "y", "z", "qx", "qy", "qz", "qw"]:
                print("pose header:", rows[0])
                sys.exit(1)
            got = np.array([[float(c) for c in row] for row in rows[1:]])
            want = np.hstack([t, q[:, 1:], q[:, :1]])
            err = np.max(np.abs(got - want))
            print("pose as x,y,z,qx,qy,qz,qw: max error", err)
            if not err < 1e-12:
                failures += 1
    # URDF's origin(xyz, rpy): numpy's Rz(yaw) Ry(pitch) Rx(roll), as the URDF specification
    # states the fixed-axis roll, pitch, yaw, and the translation in the last column
    rpy = rng.uniform(-np.pi, np.pi, size=(n, 3))
    path = os.path.join(tmp, "origins.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["x", "y", "z", "roll", "pitch", "yaw"])
        for i in range(n):
            w.writerow([repr(float(v)) for v in list(t[i]) + list(rpy[i])])
    r = subprocess.run([quatcalc, "--rows", path, "--format", "csv", "--approx", "-e",
                        "matrix(origin([x, y, z], [roll, pitch, yaw]))"], capture_output=True, text=True, timeout=100)
    rows = list(csv.reader(r.stdout.splitlines()))
    if r.returncode != 0 or rows[0] != ["m%d%d" % (i, j) for i in range(4) for j in range(4)]:
        print("origin:", r.returncode, r.stderr, rows[:1])
        sys.exit(1)

    def rx(a):
        return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])

    def ry(a):
        return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])

    def rz(a):
        return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])

    got = np.array([[float(c) for c in row] for row in rows[1:]]).reshape(n, 4, 4)
    err = 0.0
    for i in range(n):
        want = np.eye(4)
        want[:3, :3] = rz(rpy[i][2]) @ ry(rpy[i][1]) @ rx(rpy[i][0])
        want[:3, 3] = t[i]
        err = max(err, np.max(np.abs(got[i] - want)))
    print("origin(xyz, rpy) against Rz Ry Rx: max error", err)
    if not err < 1e-12:
        failures += 1
sys.exit(1 if failures else 0)

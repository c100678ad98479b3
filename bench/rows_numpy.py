"""The numpy side of bench/rows: the same work as quatcalc's --rows, as a user would write it.
  rows_numpy.py poses IN.csv OUT.csv   each pose (qw,qx,qy,qz,tx,ty,tz) applied to (px,py,pz)
  rows_numpy.py ur5 IN.csv OUT.csv     UR5 forward kinematics of each joint set (j1..j6, degrees)
  rows_numpy.py make-poses N OUT.csv / make-joints N OUT.csv   write the inputs"""
import sys

import numpy as np

what, a, b = sys.argv[1], sys.argv[2], sys.argv[3]
if what == "make-poses":
    rng = np.random.default_rng(7)
    n = int(a)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    data = np.hstack([q, rng.uniform(-5, 5, size=(n, 6))])
    np.savetxt(b, data, delimiter=",", header="qw,qx,qy,qz,tx,ty,tz,px,py,pz", comments="", fmt="%.17g")
elif what == "make-joints":
    rng = np.random.default_rng(7)
    data = rng.integers(-180, 180, size=(int(a), 6))
    np.savetxt(b, data, delimiter=",", header="j1,j2,j3,j4,j5,j6", comments="", fmt="%d")
elif what == "poses":
    d = np.loadtxt(a, delimiter=",", skiprows=1)
    w, x, y, z = d[:, 0], d[:, 1], d[:, 2], d[:, 3]
    r = np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                  np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
                  np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], 1)
    out = np.einsum("nij,nj->ni", r, d[:, 7:10]) + d[:, 4:7]
    np.savetxt(b, out, delimiter=",", header="x,y,z", comments="", fmt="%.17g")
elif what == "ur5":
    # standard DH of the UR5: d, a, alpha per joint
    d_ = np.array([0.089159, 0, 0, 0.10915, 0.09465, 0.0823])
    a_ = np.array([0, -0.425, -0.39225, 0, 0, 0])
    al = np.array([np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0])
    th = np.radians(np.loadtxt(a, delimiter=",", skiprows=1))
    n = th.shape[0]
    t = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
    for k in range(6):
        c, s = np.cos(th[:, k]), np.sin(th[:, k])
        ca, sa = np.cos(al[k]), np.sin(al[k])
        m = np.zeros((n, 4, 4))
        m[:, 0, 0], m[:, 0, 1], m[:, 0, 2], m[:, 0, 3] = c, -s * ca, s * sa, a_[k] * c
        m[:, 1, 0], m[:, 1, 1], m[:, 1, 2], m[:, 1, 3] = s, c * ca, -c * sa, a_[k] * s
        m[:, 2, 1], m[:, 2, 2], m[:, 2, 3] = sa, ca, d_[k]
        m[:, 3, 3] = 1
        t = t @ m
    np.savetxt(b, t[:, :3, 3], delimiter=",", header="x,y,z", comments="", fmt="%.17g")

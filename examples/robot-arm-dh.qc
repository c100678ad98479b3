# The UR5 arm from its published Denavit–Hartenberg table (Universal Robots; standard DH:
# each link is Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α), lengths in metres), posed with
# θ = (0, -π/2, 0, -π/2, 0, 0): the arm stands upright. The chain of six links is one product of
# dual quaternions, and F of the chain maps the tool's origin into the base frame.
#
# Checked independently: the product of the six 4×4 homogeneous DH matrices, computed by hand
# with exact fractions (every angle is a multiple of π/2, so each cos and sin is 0 or ±1), gives
# the tool at (0, -0.19145, 1.001059) — z = d1 + |a2| + |a3| + d5, y = -(d4 + d6) — with the
# rotation rows (-1, 0, 0), (0, 0, -1), (0, -1, 0).

link1 = dh(0,     0.089159, 0,        π/2)
link2 = dh(-π/2,  0,        -0.425,   0)
link3 = dh(0,     0,        -0.39225, 0)
link4 = dh(-π/2,  0.10915,  0,        π/2)
link5 = dh(0,     0.09465,  0,        -π/2)
link6 = dh(0,     0.0823,   0,        0)
tool = link1 * link2 * link3 * link4 * link5 * link6

F(tool, [0, 0, 0])   # expect: (1, 0, 0, (0, -3829/20000, 1001059/1000000))
matrix(real(tool))   # expect: [[-1, 0, 0],
                     # expect:  [0, 0, -1],
                     # expect:  [0, -1, 0]]

# the same pose as a dual quaternion, from the homogeneous matrix and directly
frommatrix(matrix(tool))   # expect: (0, (0, 1/√2, -1/√2), 1192509√2/4000000, (-809609√2/4000000, 0, 0))
tool                       # expect: (0, (0, 1/√2, -1/√2), 1192509√2/4000000, (-809609√2/4000000, 0, 0))

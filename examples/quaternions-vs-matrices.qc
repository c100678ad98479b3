# The lecture's claims about quaternions against rotation matrices and Euler angles, each as a
# line a teacher can run.

p = rot([0, 0, 1], π/2)      # 90° about z
r = rot([1, 0, 0], π/2)      # 90° about x

# Less memory: four numbers against nine, for the same rotation.
p                            # expect: (1/√2, (0, 0, 1/√2))
matrix(p)                    # expect: [[0, -1, 0],
                             # expect:  [1, 0, 0],
                             # expect:  [0, 0, 1]]

# Composition: one quaternion product (16 multiplications) gives what the matrix product
# (27 multiplications) gives.
matrix(p * r)                # expect: [[0, 0, 1],
                             # expect:  [1, 0, 0],
                             # expect:  [0, 1, 0]]
matrix(p) * matrix(r)        # expect: [[0, 0, 1],
                             # expect:  [1, 0, 0],
                             # expect:  [0, 1, 0]]

# An easy inverse: the conjugate of a unit quaternion, the transpose of its matrix.
inv(p)                       # expect: (1/√2, (0, 0, -1/√2))
conj(p)                      # expect: (1/√2, (0, 0, -1/√2))

# Cheap normalisation: divide four numbers by their norm; a drifted matrix needs
# re-orthogonalising instead.
unit(2 * p)                  # expect: (1/√2, (0, 0, 1/√2))

# No gimbal lock: with the Euler sequence ZYX at a pitch of 90°, yaw and roll turn about the
# same axis and only their difference survives; the quaternion keeps the rotation whole.
q = fromeuler("ZYX", π/4, π/2, π/6)
euler(q, "ZYX")              # expect: (π/12, π/2, 0)    # expect warning: gimbal lock: the first and third axes line up, so only the sum or the difference of their angles is determined; the third angle is set to 0

# Easy interpolation (Slerp): a third and two thirds of the way from 1 to p turn by 30° and
# 60°, with unit norm on the way: an animation at constant angular speed.
s = slerp(1, p, 1/3)
s                            # expect: (√(2+√3)/2, (0, 0, √(2-√3)/2))
angle(s)                     # expect: π/6
angle(slerp(1, p, 2/3)) # expect: π/3
norm(s)                      # expect: 1
R(s, [1, 0, 0])              # expect: (√3/2, 1/2, 0)

# Poses as robotics users hold them: a translation and a rotation, matrices indexed by their
# homogeneous columns, URDF origins and scalar-last quaternions. Every value below is derived
# by hand in its comment, not by quatcalc.
T = pose(rot([0, 0, 1], π/2), [1, 2, 3])
# T = trans(t) q: x ↦ R_q(x) + t; R_z(90°) takes (1, 0, 0) to (0, 1, 0), plus t is (1, 3, 3)
vec(dual(F(T, [1, 0, 0])))       # expect: (1, 3, 3)
translation(T)                   # expect: (1, 2, 3)
rotation(T)                      # expect: (1/√2, (0, 0, 1/√2))
M = matrix(T)
# a 4×4 times the homogeneous point [x, y, z, 1]: the same (1, 3, 3), then 1
transpose(M * [1, 0, 0, 1])      # expect: [[1, 3, 3, 1]]
# the inverse of [R | t] is [Rᵀ | −Rᵀ t]: Rᵀ = R_z(−90°), −Rᵀ (1, 2, 3) = (−2, 1, −3)
translation(frommatrix(inv(M)))  # expect: (-2, 1, -3)
inv(T) == frommatrix(inv(M))     # expect: true
# the inverse of a dual quaternion is the transform's inverse
inv(trans([1, 2, 3]))            # expect: (1, 0, 0, (-1/2, -1, -3/2))
# KITTI's 3×4 [R | t]
translation(frommatrix([[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3]]))   # expect: (1, 2, 3)
# URDF: rpy = (π/2, 0, π/2) is Rz(π/2) Rx(π/2), whose columns are the images of x, y, z:
# Rx(π/2) takes y to z and z to −y; Rz(π/2) then takes x to y, z stays:
# x ↦ x ↦ y, y ↦ z ↦ z, z ↦ −y ↦ x, so the rotation matrix is [[0, 0, 1], [1, 0, 0], [0, 1, 0]]
R(rotation(origin([0, 0, 0], [π/2, 0, π/2])), [1, 0, 0])   # expect: (0, 1, 0)
R(rotation(origin([0, 0, 0], [π/2, 0, π/2])), [0, 1, 0])   # expect: (0, 0, 1)
R(rotation(origin([0, 0, 0], [π/2, 0, π/2])), [0, 0, 1])   # expect: (1, 0, 0)
F(origin([1, 2, 3], [0, 0, π/2]), [1, 0, 0])     # expect: (1, 0, 0, (1, 3, 3))
# scalar-last: fromxyzw and xyzw convert one quaternion; :order xyzw turns every tuple around
fromxyzw(0, 0, 1, 0)             # expect: (0, (0, 0, 1))
xyzw(rot([0, 0, 1], π))          # expect: (x: 0, y: 0, z: 1, w: 0)
:order xyzw
(0, 0, 1, 0)                     # expect: (0, 0, 1, 0)
(0, 0, 1, 0).w                   # expect: 0
(0, 0, 1, 0).z                   # expect: 1
rot([0, 0, 1], π/2)              # expect: (0, 0, 1/√2, 1/√2)
:order wxyz
# a quaternion that is not unit: F, R and matrix all use it normalised (with a warning)
vec(dual(F(trans([1, 2, 3]) * (0.707, 0, 0, 0.707), [1, 0, 0])))   # expect: (1, 3, 3) # expect warning: F: the quaternion is not unit (‖q‖ = 0.999849); it is used normalised

# A robot arm from Denavit–Hartenberg links: a chain is a product of dual quaternions
# a planar arm of two links of length 1, joints at π/2 and −π/2
# step:   1. Rot_z(θ) = (cos(θ/2), (0, 0, sin(θ/2)), 0, 0) = (1/√2, (0, 0, 1/√2), 0, 0)
# step:   2. Trans_z(d) = (1, 0, 0, (0, 0, d/2)) = (1, (0, 0, 0), 0, 0)
# step:   3. Trans_x(a) = (1, 0, 0, (a/2, 0, 0)) = (1, 0, 0, (1/2, 0, 0))
# step:   4. Rot_x(α) = (cos(α/2), (sin(α/2), 0, 0), 0, 0) = (1, (0, 0, 0), 0, 0)
# step:   5. Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α) = (1/√2, (0, 0, 1/√2), 0, (1/(2√2), 1/(2√2), 0))
# step:   6. l₁ = (1/√2, (0, 0, 1/√2), 0, (1/(2√2), 1/(2√2), 0))
# step:   1. Rot_z(θ) = (cos(θ/2), (0, 0, sin(θ/2)), 0, 0) = (1/√2, (0, 0, -1/√2), 0, 0)
# step:   2. Trans_z(d) = (1, 0, 0, (0, 0, d/2)) = (1, (0, 0, 0), 0, 0)
# step:   3. Trans_x(a) = (1, 0, 0, (a/2, 0, 0)) = (1, 0, 0, (1/2, 0, 0))
# step:   4. Rot_x(α) = (cos(α/2), (sin(α/2), 0, 0), 0, 0) = (1, (0, 0, 0), 0, 0)
# step:   5. Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α) = (1/√2, (0, 0, -1/√2), 0, (1/(2√2), -1/(2√2), 0))
# step:   6. l₂ = (1/√2, (0, 0, -1/√2), 0, (1/(2√2), -1/(2√2), 0))
l1 = dh(π/2, 0, 1, 0)
l2 = dh(-π/2, 0, 1, 0)
l1                           # expect: (1/√2, (0, 0, 1/√2), 0, (1/(2√2), 1/(2√2), 0))
# step:   1. l1 = (q, q_ε) = (1/√2, (0, 0, 1/√2), 0, (1/(2√2), 1/(2√2), 0))
# step:   2. l2 = (t, t_ε) = (1/√2, (0, 0, -1/√2), 0, (1/(2√2), -1/(2√2), 0))
# step:   3. q t = (1, (0, 0, 0))
# step:   4. q t_ε + q_ε t = (0, (1/2, 1/2, 0))
# step:   5. l1 * l2 = (q, q_ε)(t, t_ε) = (q t, q t_ε + q_ε t) = (1, 0, 0, (1/2, 1/2, 0))
# step:   6. arm = (1, 0, 0, (1/2, 1/2, 0))
arm = l1 * l2
arm                          # expect: (1, 0, 0, (1/2, 1/2, 0))
# where the tool is: the image of the origin of the last frame
# step:   1. (1, 0, 0, [0, 0, 0]) = (1, (0, 0, 0), 0, 0)
# step:   2. arm̄ = (1, 0, 0, (1/2, 1/2, 0))
# step:   3. arm (1, 0, 0, [0, 0, 0]) = (1, 0, 0, (1/2, 1/2, 0))
# step:   4. arm (1, 0, 0, [0, 0, 0]) arm̄ = (1, 0, 0, (1, 1, 0))
# step:   5. F(arm, [0, 0, 0]) = arm (1, 0, 0, [0, 0, 0]) arm̄ = (1, 0, 0, (1, 1, 0))
F(arm, [0, 0, 0])            # expect: (1, 0, 0, (1, 1, 0))
# the same chain as 4×4 homogeneous matrices
# step:   1. matrix(q̌) = [R t; 0 1] = [[1, 0, 0, 1],
# step:                                [0, 1, 0, 1],
# step:                                [0, 0, 1, 0],
# step:                                [0, 0, 0, 1]]
matrix(arm)                  # expect: [[1, 0, 0, 1],
                             # expect:  [0, 1, 0, 1],
                             # expect:  [0, 0, 1, 0],
                             # expect:  [0, 0, 0, 1]]
# step:   1. matrix(q̌) = [R t; 0 1] = [[0, -1, 0, 0],
# step:                                [1, 0, 0, 1],
# step:                                [0, 0, 1, 0],
# step:                                [0, 0, 0, 1]]
# step:   2. matrix(q̌) = [R t; 0 1] = [[0, 1, 0, 0],
# step:                                [-1, 0, 0, -1],
# step:                                [0, 0, 1, 0],
# step:                                [0, 0, 0, 1]]
# step:   3. matrix(l1) * matrix(l2) = (A B)ᵢⱼ = Σₖ Aᵢₖ Bₖⱼ = [[1, 0, 0, 1],
# step:                                                        [0, 1, 0, 1],
# step:                                                        [0, 0, 1, 0],
# step:                                                        [0, 0, 0, 1]]
# step:   4. matrix(q̌) = [R t; 0 1] = [[1, 0, 0, 1],
# step:                                [0, 1, 0, 1],
# step:                                [0, 0, 1, 0],
# step:                                [0, 0, 0, 1]]
matrix(l1) * matrix(l2) == matrix(arm) # expect: true

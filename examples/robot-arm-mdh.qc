# Two arms in both Denavit–Hartenberg conventions. Standard: dh(θ, d, a, α) is
# Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α). Modified (Craig): mdh(α, a, θ, d) is
# Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d), with α and a those of the link before. Rot_x and Trans_x
# commute, so a standard table becomes a modified one by moving α and a down one row, and the
# chains are then equal (the last row's a and α, here 0, would be a tool link dh(0, 0, a, α)).

# ---- UR5 (Universal Robots' standard table, metres), posed θ = (0, -π/2, 0, -π/2, 0, 0) ----
ur5 = dh(0, 0.089159, 0, π/2) * dh(-π/2, 0, -0.425, 0) * dh(0, 0, -0.39225, 0) *
      dh(-π/2, 0.10915, 0, π/2) * dh(0, 0.09465, 0, -π/2) * dh(0, 0.0823, 0, 0)
ur5m = mdh(0, 0, 0, 0.089159) * mdh(π/2, 0, -π/2, 0) * mdh(0, -0.425, 0, 0) *
       mdh(0, -0.39225, -π/2, 0.10915) * mdh(π/2, 0, 0, 0.09465) * mdh(-π/2, 0, 0, 0.0823)
ur5m == ur5          # expect: true
# By hand, as in robot-arm-dh.qc (every angle a multiple of π/2): the tool is at
# z = d1 + |a2| + |a3| + d5 = 1.001059, y = -(d4 + d6) = -0.19145, and turned by the rows
# (-1, 0, 0), (0, 0, -1), (0, -1, 0).
F(ur5m, [0, 0, 0])   # expect: (1, 0, 0, (0, -3829/20000, 1001059/1000000))
matrix(real(ur5m))   # expect: [[-1, 0, 0],
                     # expect:  [0, 0, -1],
                     # expect:  [0, -1, 0]]

# At a pose with no right angles the two conventions still agree, and both agree with the product
# of Craig's homogeneous link matrices, written out entry by entry (Craig, eq. 3.6):
#   [[cθ, -sθ, 0, a], [sθ cα, cθ cα, -sα, -sα d], [sθ sα, cθ sα, cα, cα d], [0, 0, 0, 1]]
A(al, a, th, d) = [[cos(th), -sin(th), 0, a],
                   [sin(th)*cos(al), cos(th)*cos(al), -sin(al), -sin(al)*d],
                   [sin(th)*sin(al), cos(th)*sin(al), cos(al), cos(al)*d],
                   [0, 0, 0, 1]]
q = [30, -60, 45]°       # joints 1 to 3
r = [90, -30, 120]°      # joints 4 to 6
ur5 = dh(q.x, 0.089159, 0, π/2) * dh(q.y, 0, -0.425, 0) * dh(q.z, 0, -0.39225, 0) *
      dh(r.x, 0.10915, 0, π/2) * dh(r.y, 0.09465, 0, -π/2) * dh(r.z, 0.0823, 0, 0)
ur5m = mdh(0, 0, q.x, 0.089159) * mdh(π/2, 0, q.y, 0) * mdh(0, -0.425, q.z, 0) *
       mdh(0, -0.39225, r.x, 0.10915) * mdh(π/2, 0, r.y, 0.09465) * mdh(-π/2, 0, r.z, 0.0823)
ur5m == ur5                                                                  # expect: true
matrix(ur5m) == A(0, 0, q.x, 0.089159) * A(π/2, 0, q.y, 0) * A(0, -0.425, q.z, 0) *
                A(0, -0.39225, r.x, 0.10915) * A(π/2, 0, r.y, 0.09465) * A(-π/2, 0, r.z, 0.0823)   # expect: true
# A chain cut after link 3 needs link 3's a and α, which the modified table keeps for link 4:
ur5m3 = mdh(0, 0, q.x, 0.089159) * mdh(π/2, 0, q.y, 0) * mdh(0, -0.425, q.z, 0)
ur5m3 == dh(q.x, 0.089159, 0, π/2) * dh(q.y, 0, -0.425, 0) * dh(q.z, 0, -0.39225, 0)   # expect: false
ur5m3 * dh(0, 0, -0.39225, 0) == dh(q.x, 0.089159, 0, π/2) * dh(q.y, 0, -0.425, 0) * dh(q.z, 0, -0.39225, 0)   # expect: true

# ---- PUMA 560 (Corke's standard table, metres: a2 = 0.4318, a3 = 0.0203, d3 = 0.15005,
# d4 = 0.4318), at the zero pose ----
puma = dh(0, 0, 0, π/2) * dh(0, 0, 0.4318, 0) * dh(0, 0.15005, 0.0203, -π/2) *
       dh(0, 0.4318, 0, π/2) * dh(0, 0, 0, -π/2) * dh(0, 0, 0, 0)
pumam = mdh(0, 0, 0, 0) * mdh(π/2, 0, 0, 0) * mdh(0, 0.4318, 0, 0.15005) *
        mdh(-π/2, 0.0203, 0, 0.4318) * mdh(π/2, 0, 0, 0) * mdh(-π/2, 0, 0, 0)
pumam == puma        # expect: true
# By hand: links 4 to 6 put the tool at (0, 0, d4); Rot_x(-90°) (x, y, z) ↦ (x, z, -y) and
# link 3's translations give (a3, d4, d3); link 2 adds a2 along x; Rot_x(90°) (x, y, z) ↦
# (x, -z, y) gives (a2 + a3, -d3, d4) = (0.4521, -0.15005, 0.4318). The four Rot_x cancel: no turn.
F(pumam, [0, 0, 0])  # expect: (1, 0, 0, (4521/10000, -3001/20000, 2159/5000))
pumam == trans([0.4521, -0.15005, 0.4318])    # expect: true

# Craig's own modified table of the PUMA 560 (α: 0, -90°, 0, -90°, 90°, -90°; a: 0, 0, a2, a3,
# 0, 0; d: 0, 0, d3, d4, 0, 0) against his closed form of the tool position (eq. 3.14):
#   x = c1 (a2 c2 + a3 c23 - d4 s23) - d3 s1,  y = s1 (a2 c2 + a3 c23 - d4 s23) + d3 c1,
#   z = -a3 s23 - a2 s2 - d4 c23.
# At θ = (90°, -90°, 60°, …): c1 = 0, s1 = 1, c2 = 0, s2 = -1, c23 = √3/2, s23 = -1/2, so
#   x = -d3, y = a3 √3/2 + d4/2, z = a3/2 + a2 - d4 √3/2.
craig = mdh(0, 0, 90°, 0) * mdh(-90°, 0, -90°, 0) * mdh(0, 0.4318, 60°, 0.15005) *
        mdh(-90°, 0.0203, 10°, 0.4318) * mdh(90°, 0, 20°, 0) * mdh(-90°, 0, 30°, 0)
F(craig, [0, 0, 0]) == point([-0.15005, 0.0203*√3/2 + 0.4318/2, 0.0203/2 + 0.4318 - 0.4318*√3/2])   # expect: true

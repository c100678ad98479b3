# The lesson after the lecture: a product is a matrix, and the rotation between two directions
# p q as matrices: the left matrix of p times q, or the right matrix of q times p (the lecture's
# comparison of quaternions with matrices, made exact)
# step:   1. p = (a, v) = (1, (2, 3, 4))
# step:   2. q = (b, u) = (5, (6, 7, 8))
# step:   3. ⟨v, u⟩ = 65
# step:   4. v × u = (-4, 8, -4)
# step:   5. a b - ⟨v, u⟩ = -60
# step:   6. a u + b v + v × u = (12, 30, 24)
# step:   7. p q = (a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = (-60, (12, 30, 24))
p = (1, (2, 3, 4))
q = (5, (6, 7, 8))
p q                          # expect: (-60, (12, 30, 24))
# step:   1. L(p) = [[a, -b, -c, -d], [b, a, -d, c], [c, d, a, -b], [d, -c, b, a]] = [[1, -2, -3, -4],
# step:                                                                               [2, 1, -4, 3],
# step:                                                                               [3, 4, 1, -2],
# step:                                                                               [4, -3, 2, 1]]
# step:   2. lmatrix(p) q = (M q)ᵢ = Σⱼ Mᵢⱼ qⱼ = (-60, (12, 30, 24))
lmatrix(p) q                 # expect: (-60, (12, 30, 24))
# step:   1. R(q) = [[a, -b, -c, -d], [b, a, d, -c], [c, -d, a, b], [d, c, -b, a]] = [[5, -6, -7, -8],
# step:                                                                               [6, 5, 8, -7],
# step:                                                                               [7, -8, 5, 6],
# step:                                                                               [8, 7, -6, 5]]
# step:   2. rmatrix(q) p = (M q)ᵢ = Σⱼ Mᵢⱼ qⱼ = (-60, (12, 30, 24))
rmatrix(q) p                 # expect: (-60, (12, 30, 24))
# L(p) for p = (a, b, c, d): its columns are p, p i, p j, p k
# step:   1. L(p) = [[a, -b, -c, -d], [b, a, -d, c], [c, d, a, -b], [d, -c, b, a]] = [[0, -1, 0, 0],
# step:                                                                               [1, 0, 0, 0],
# step:                                                                               [0, 0, 0, -1],
# step:                                                                               [0, 0, 1, 0]]
lmatrix(i) == [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, -1], [0, 0, 1, 0]]   # expect: true
# the shortest rotation taking x's direction to y's: a quarter turn about z
# step:   1. ‖u‖ ‖w‖ = 1
# step:   2. ⟨u, w⟩ = 0
# step:   3. u × w = (0, 0, 1)
# step:   4. (‖u‖ ‖w‖ + ⟨u, w⟩, u × w) = (1, (0, 0, 1))
# step:   5. q = unit((‖u‖ ‖w‖ + ⟨u, w⟩, u × w)) = (1/√2, (0, 0, 1/√2))
# step:   6. r = (1/√2, (0, 0, 1/√2))
u = [1, 0, 0]
w = [0, 1, 0]
r = fromvectors(u, w)
r                            # expect: (1/√2, (0, 0, 1/√2))
# step:   1. (0, u) = (0, (1, 0, 0))
# step:   2. r⁻¹ = r̄ / ‖r‖² = (1/√2, (0, 0, -1/√2))
# step:   3. r u = (0, (1/√2, 1/√2, 0))
# step:   4. r u r⁻¹ = (0, (0, 1, 0))
# step:   5. R_r(u) = r u r⁻¹ = (0, 1, 0)
R(r, u)                      # expect: (0, 1, 0)
# against u, a half turn about an axis at right angles to it
# step:   1. ‖u‖ ‖(-u)‖ = 1
# step:   2. ⟨u, (-u)⟩ = -1
# step:   3. u × (-u) = (0, 0, 0)
# step:   4. w = unit(u × e) (v against u: a half turn about w, at right angles to u) = (0, 0, 1)
# step:   5. (0, w) = (0, (0, 0, 1))
fromvectors(u, -u)           # expect: (0, (0, 0, 1))
# step:   1. ‖u‖ ‖(-u)‖ = 1
# step:   2. ⟨u, (-u)⟩ = -1
# step:   3. u × (-u) = (0, 0, 0)
# step:   4. w = unit(u × e) (v against u: a half turn about w, at right angles to u) = (0, 0, 1)
# step:   5. (0, w) = (0, (0, 0, 1))
# step:   6. (0, u) = (0, (1, 0, 0))
# step:   7. fromvectors(u, -u)⁻¹ = fromvectors(u, -u)̄ / ‖fromvectors(u, -u)‖² = (0, (0, 0, -1))
# step:   8. fromvectors(u, -u) u = (0, (0, 1, 0))
# step:   9. fromvectors(u, -u) u fromvectors(u, -u)⁻¹ = (0, (-1, 0, 0))
# step:   10. R_fromvectors(u, -u)(u) = fromvectors(u, -u) u fromvectors(u, -u)⁻¹ = (-1, 0, 0)
R(fromvectors(u, -u), u)     # expect: (-1, 0, 0)

# The multiplication table of 1, i, j, k, and why the order of a product matters
# Hamilton (1843): i² = j² = k² = i j k = −1. Row times column, as on the lecture's slide 2:
#
#      ×  │  1    i    j    k
#    ─────┼────────────────────
#      1  │  1    i    j    k
#      i  │  i   −1    k   −j
#      j  │  j   −k   −1    i
#      k  │  k    j   −i   −1
#
# in sum notation, as the table writes them
:notation sum
# step:   1. i i (multiplication table) = -1
i * i                        # expect: -1
# step:   1. j j (multiplication table) = -1
j * j                        # expect: -1
# step:   1. k k (multiplication table) = -1
k * k                        # expect: -1
# step:   1. i j (multiplication table) = k
i * j                        # expect: k
# step:   1. j k (multiplication table) = i
j * k                        # expect: i
# step:   1. k i (multiplication table) = j
k * i                        # expect: j
# the other order gives the opposite sign: quaternions do not commute
# step:   1. j i (multiplication table) = -k
j * i                        # expect: -k
# step:   1. k j (multiplication table) = -i
k * j                        # expect: -i
# step:   1. i k (multiplication table) = -j
i * k                        # expect: -j
# step:   1. i j (multiplication table) = k
# step:   2. k k (multiplication table) = -1
i * j * k                    # expect: -1
:notation pair
# two general quaternions in pair form: (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u)
# step:   1. p = (a, v) = (1, (2, 3, 4))
# step:   2. q = (b, u) = (5, (6, 7, 8))
# step:   3. ⟨v, u⟩ = 65
# step:   4. v × u = (-4, 8, -4)
# step:   5. a b - ⟨v, u⟩ = -60
# step:   6. a u + b v + v × u = (12, 30, 24)
# step:   7. p * q = (a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = (-60, (12, 30, 24))
p = (1, [2, 3, 4])
q = (5, [6, 7, 8])
p * q                        # expect: (-60, (12, 30, 24))
# step:   1. q = (a, v) = (5, (6, 7, 8))
# step:   2. p = (b, u) = (1, (2, 3, 4))
# step:   3. ⟨v, u⟩ = 65
# step:   4. v × u = (4, -8, 4)
# step:   5. a b - ⟨v, u⟩ = -60
# step:   6. a u + b v + v × u = (20, 14, 32)
# step:   7. q * p = (a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = (-60, (20, 14, 32))
q * p                        # expect: (-60, (20, 14, 32))
# the products differ by twice the cross product: pq − qp = (0, 2 v × u)
# step:   1. p = (a, v) = (1, (2, 3, 4))
# step:   2. q = (b, u) = (5, (6, 7, 8))
# step:   3. ⟨v, u⟩ = 65
# step:   4. v × u = (-4, 8, -4)
# step:   5. a b - ⟨v, u⟩ = -60
# step:   6. a u + b v + v × u = (12, 30, 24)
# step:   7. p * q = (a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = (-60, (12, 30, 24))
# step:   8. q = (a, v) = (5, (6, 7, 8))
# step:   9. p = (b, u) = (1, (2, 3, 4))
# step:   10. ⟨v, u⟩ = 65
# step:   11. v × u = (4, -8, 4)
# step:   12. a b - ⟨v, u⟩ = -60
# step:   13. a u + b v + v × u = (20, 14, 32)
# step:   14. q * p = (a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = (-60, (20, 14, 32))
# step:   15. p * q = (a, v) = (-60, (12, 30, 24))
# step:   16. q * p = (b, u) = (-60, (20, 14, 32))
# step:   17. p * q - q * p = (a, v) - (b, u) = (a - b, v - u) = (0, (-8, 16, -8))
p * q - q * p                # expect: (0, (-8, 16, -8))
# step:   1. [2, 3, 4] = v = (2, 3, 4)
# step:   2. [6, 7, 8] = u = (6, 7, 8)
# step:   3. ([2, 3, 4] × [6, 7, 8]) = v × u = (-4, 8, -4)
# step:   4. s = 2
# step:   5. s v = (s v₁, s v₂, s v₃) = (-8, 16, -8)
2 * ([2, 3, 4] × [6, 7, 8])  # expect: (-8, 16, -8)

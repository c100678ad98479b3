# Slerp versus the linear interpolation of matrices
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π/4
# step:   4. cos(θ/2) = 1/√2
# step:   5. sin(θ/2) = 1/√2
# step:   6. rot([0, 0, 1], π/2) = (cos(θ/2), sin(θ/2) v̂) = (1/√2, (0, 0, 1/√2))
# step:   7. p = (1/√2, (0, 0, 1/√2))
# step:   1. cos Ω = ⟨q₀, q₁⟩ = 1/√2
# step:   2. q₀⁻¹ q₁ = (1/√2, (0, 0, 1/√2))
# step:   3. Ω = π/4
# step:   4. w₀ = sin((1 - t)Ω) / sin Ω = 1/√2
# step:   5. w₁ = sin(t Ω) / sin Ω = (√3-1)/2
# step:   6. slerp = q₀ (q₀⁻¹ q₁)ᵗ = w₀ q₀ + w₁ q₁ = (√(2+√3)/2, (0, 0, √(2-√3)/2))
# step:   7. s = (√(2+√3)/2, (0, 0, √(2-√3)/2))
p = rot([0, 0, 1], π/2)
# slerp turns at constant speed: a third of the way is a third of the angle
s = slerp(1, p, 1/3)
s                            # expect: (√(2+√3)/2, (0, 0, √(2-√3)/2))
# step:   1. angle(q) = π/6
angle(s)                     # expect: π/6
# step:   1. ‖s‖² = 1
# step:   2. ‖s‖ = √(a² + ⟨v, v⟩) = 1
norm(s)                      # expect: 1
# step:   1. cos Ω = ⟨q₀, q₁⟩ = 1/√2
# step:   2. q₀⁻¹ q₁ = (1/√2, (0, 0, 1/√2))
# step:   3. Ω = π/4
# step:   4. w₀ = sin((1 - t)Ω) / sin Ω = √(4-2√2)/2
# step:   5. w₁ = sin(t Ω) / sin Ω = √(4-2√2)/2
# step:   6. slerp = q₀ (q₀⁻¹ q₁)ᵗ = w₀ q₀ + w₁ q₁ = (√(2+√2)/2, (0, 0, √(2-√2)/2))
slerp(1, p, 1/2)             # expect: (√(2+√2)/2, (0, 0, √(2-√2)/2))
# halfway between the matrices of 1 and p is no rotation matrix: its columns are not unit
# step:   1. 0*i = (0, (0, 0, 0))
# step:   2. 1 = (a, v) = 1
# step:   3. 0*i = (b, u) = (0, (0, 0, 0))
# step:   4. 1 + 0*i = (a, v) + (b, u) = (a + b, v + u) = (1, (0, 0, 0))
# step:   5. ‖q‖² = a² + b² + c² + d² = 1
# step:   6. (a² + b² - c² - d², 2(b c - a d), 2(b d + a c)) / ‖q‖² = (1, 0, 0)
# step:   7. (2(b c + a d), a² - b² + c² - d², 2(c d - a b)) / ‖q‖² = (0, 1, 0)
# step:   8. (2(b d - a c), 2(c d + a b), a² - b² - c² + d²) / ‖q‖² = (0, 0, 1)
# step:   9. R = matrix(q) = [[1, 0, 0],
# step:                       [0, 1, 0],
# step:                       [0, 0, 1]]
# step:   10. ‖q‖² = a² + b² + c² + d² = 1
# step:   11. (a² + b² - c² - d², 2(b c - a d), 2(b d + a c)) / ‖q‖² = (0, -1, 0)
# step:   12. (2(b c + a d), a² - b² + c² - d², 2(c d - a b)) / ‖q‖² = (1, 0, 0)
# step:   13. (2(b d - a c), 2(c d + a b), a² - b² - c² + d²) / ‖q‖² = (0, 0, 1)
# step:   14. R = matrix(q) = [[0, -1, 0],
# step:                        [1, 0, 0],
# step:                        [0, 0, 1]]
# step:   15. A + B = [[1, -1, 0],
# step:                [1, 1, 0],
# step:                [0, 0, 2]]
# step:   16. s = 2
# step:   17. x / s = [[1/2, -1/2, 0],
# step:                [1/2, 1/2, 0],
# step:                [0, 0, 1]]
# step:   18. M = [[1/2, -1/2, 0],
# step:            [1/2, 1/2, 0],
# step:            [0, 0, 1]]
M = (matrix(1 + 0*i) + matrix(p)) / 2
M                            # expect: [[1/2, -1/2, 0],
                             # expect:  [1/2, 1/2, 0],
                             # expect:  [0, 0, 1]]
# step:   1. det(M) = 1/2
det(M)                       # expect: 1/2
# normalised linear interpolation is a rotation again, but not at constant speed
# step:   1. nlerp(q0, q1, t) = (√(986+68√2)/34, (0, 0, √(170-68√2)/34))
# step:   2. angle(q) = ≈0.510990747297044
angle(nlerp(1, p, 1/3))      # expect: ≈0.510990747297044

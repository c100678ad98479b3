# Slerp versus the linear interpolation of matrices
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π/4
# step:   4. cos θ/2 = 1/√2
# step:   5. sin θ/2 = 1/√2
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (1/√2, (0, 0, 1/√2))
p = rot([0, 0, 1], π/2)
# slerp turns at constant speed: a third of the way is a third of the angle
# step:   1. cos Ω = ⟨q₀, q₁⟩ = 1/√2
# step:   2. q₀⁻¹ q₁ = (1/√2, (0, 0, 1/√2))
# step:   3. Ω = π/4
# step:   4. w₀ = sin((1 − t)Ω) / sin Ω = 1/√2
# step:   5. w₁ = sin(t Ω) / sin Ω = (√3-1)/2
# step:   6. slerp = q₀ (q₀⁻¹ q₁)ᵗ = w₀ q₀ + w₁ q₁ = (√(2+√3)/2, (0, 0, √(2-√3)/2))
s = slerp(1, p, 1/3)
s                            # expect: (√(2+√3)/2, (0, 0, √(2-√3)/2))
# step:   1. angle(q) = π/6
angle(s)                     # expect: π/6
# step:   1. ‖q‖² = a² + ⟨v, v⟩ = 1
# step:   2. ‖q‖ = √(a² + ⟨v, v⟩) = 1
norm(s)                      # expect: 1
# step:   1. cos Ω = ⟨q₀, q₁⟩ = 1/√2
# step:   2. q₀⁻¹ q₁ = (1/√2, (0, 0, 1/√2))
# step:   3. Ω = π/4
# step:   4. w₀ = sin((1 − t)Ω) / sin Ω = √(4-2√2)/2
# step:   5. w₁ = sin(t Ω) / sin Ω = √(4-2√2)/2
# step:   6. slerp = q₀ (q₀⁻¹ q₁)ᵗ = w₀ q₀ + w₁ q₁ = (√(2+√2)/2, (0, 0, √(2-√2)/2))
slerp(1, p, 1/2)             # expect: (√(2+√2)/2, (0, 0, √(2-√2)/2))
# halfway between the matrices of 1 and p is no rotation matrix: its columns are not unit
# step:   1. s = 0
# step:   2. s (a, v) = (s a, s v) = (0, (0, 0, 0))
# step:   3. (a, v) = 1
# step:   4. (b, u) = (0, (0, 0, 0))
# step:   5. (a, v) + (b, u) = (a + b, v + u) = (1, (0, 0, 0))
# step:   6. ‖q‖² = a² + b² + c² + d² = 1
# step:   7. (a² + b² − c² − d², 2(bc − ad), 2(bd + ac)) / ‖q‖² = (1, 0, 0)
# step:   8. (2(bc + ad), a² − b² + c² − d², 2(cd − ab)) / ‖q‖² = (0, 1, 0)
# step:   9. (2(bd − ac), 2(cd + ab), a² − b² − c² + d²) / ‖q‖² = (0, 0, 1)
# step:   10. R = matrix(q) = [[1, 0, 0],
# step:                        [0, 1, 0],
# step:                        [0, 0, 1]]
# step:   11. ‖q‖² = a² + b² + c² + d² = 1
# step:   12. (a² + b² − c² − d², 2(bc − ad), 2(bd + ac)) / ‖q‖² = (0, -1, 0)
# step:   13. (2(bc + ad), a² − b² + c² − d², 2(cd − ab)) / ‖q‖² = (1, 0, 0)
# step:   14. (2(bd − ac), 2(cd + ab), a² − b² − c² + d²) / ‖q‖² = (0, 0, 1)
# step:   15. R = matrix(q) = [[0, -1, 0],
# step:                        [1, 0, 0],
# step:                        [0, 0, 1]]
# step:   16. A + B = [[1, -1, 0],
# step:                [1, 1, 0],
# step:                [0, 0, 2]]
# step:   17. s = 2
# step:   18. x / s = [[1/2, -1/2, 0],
# step:                [1/2, 1/2, 0],
# step:                [0, 0, 1]]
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

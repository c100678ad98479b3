# The worked steps of the operations the lessons do not show, golden-tested under --steps too
# (quatcalc --steps examples/worked-steps.qc).
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π/4
# step:   4. cos(θ/2) = 1/√2
# step:   5. sin(θ/2) = 1/√2
# step:   6. rot([0, 0, 1], π/2) = (cos(θ/2), sin(θ/2) v̂) = (1/√2, (0, 0, 1/√2))
# step:   7. p = (1/√2, (0, 0, 1/√2))
# step:   1. ‖q‖ = 2
# step:   2. q / ‖q‖ = (1/2, (1/2, 1/2, 1/2))
q = (1, [1, 1, 1])
p = rot([0, 0, 1], π/2)
unit(q)                      # expect: (1/2, (1/2, 1/2, 1/2))
# step:   1. ‖[3, 0, 4]‖ = √⟨v, v⟩ = 5
norm([3, 0, 4])              # expect: 5
# step:   1. ⟨v, u⟩ = v₁u₁ + v₂u₂ + v₃u₃ = 32
dot([1, 2, 3], [4, 5, 6])    # expect: 32
# step:   1. v × u = (v₂u₃ - v₃u₂, v₃u₁ - v₁u₃, v₁u₂ - v₂u₁) = (0, 0, 1)
cross([1, 0, 0], [0, 1, 0])  # expect: (0, 0, 1)
# step:   1. p̄ = (1/√2, (0, 0, -1/√2))
# step:   2. ‖p‖² = 1
# step:   3. p⁻¹ = p̄ / ‖p‖² = (1/√2, (0, 0, -1/√2))
# step:   4. q p⁻¹ = (√2, (0, √2, 0))
# step:   5. q / p = q / p = q p⁻¹ = (√2, (0, √2, 0))
q / p                        # expect: (√2, (0, √2, 0))
# step:   1. q = (a, v) = (1, (1, 1, 1))
# step:   2. p = (b, u) = (1/√2, (0, 0, 1/√2))
# step:   3. q - p = (a, v) - (b, u) = (a - b, v - u) = ((2-√2)/2, (1, 1, (2-√2)/2))
q - p                        # expect: ((2-√2)/2, (1, 1, (2-√2)/2))
# step:   1. q̄ = (2, (0, 0, 0))
# step:   2. ‖q‖² = 4
# step:   3. q⁻¹ = q̄ / ‖q‖² = (1/2, (0, 0, 0))
# step:   4. q⁻¹ = (q⁻¹, -q⁻¹ q_ε q⁻¹) = (1/2, 0, 0, (-1/4, 0, 0))
inv((2, [0, 0, 0], 0, [1, 0, 0])) # expect: (1/2, 0, 0, (-1/4, 0, 0))
# step:   1. ‖v‖ = π/2
# step:   2. exp((a, v)) = exp(a) (cos ‖v‖, sin ‖v‖ v̂) = (0, (0, 0, 1))
exp((0, [0, 0, π/2]))        # expect: (0, (0, 0, 1))
# step:   1. ‖q‖ = √(a² + ⟨v, v⟩) = 1
# step:   2. φ = acos(a / ‖q‖) = π/2
# step:   3. log q = (ln ‖q‖, φ v̂) = (0, (0, 0, π/2))
log(k)                       # expect: (0, (0, 0, π/2))
# step:   1. Rot_x(α) = (cos(α/2), (sin(α/2), 0, 0), 0, 0) = (1/√2, (1/√2, 0, 0), 0, 0)
# step:   2. Trans_x(a) = (1, 0, 0, (a/2, 0, 0)) = (1, 0, 0, (1/2, 0, 0))
# step:   3. Rot_z(θ) = (cos(θ/2), (0, 0, sin(θ/2)), 0, 0) = (1, (0, 0, 0), 0, 0)
# step:   4. Trans_z(d) = (1, 0, 0, (0, 0, d/2)) = (1, (0, 0, 0), 0, 0)
# step:   5. Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d) = (1/√2, (1/√2, 0, 0), -1/(2√2), (1/(2√2), 0, 0))
mdh(π/2, 1, 0, 0)            # expect: (1/√2, (1/√2, 0, 0), -1/(2√2), (1/(2√2), 0, 0))
# step:   1. (A B)ᵢⱼ = Σₖ Aᵢₖ Bₖⱼ = [[2, 1],
# step:                              [4, 3]]
[[1, 2], [3, 4]] * [[0, 1], [1, 0]] # expect: [[2, 1],
                                    # expect:  [4, 3]]
# step:   1. ‖q‖² = a² + b² + c² + d² = 1
# step:   2. (a² + b² - c² - d², 2(b c - a d), 2(b d + a c)) / ‖q‖² = (0, -1, 0)
# step:   3. (2(b c + a d), a² - b² + c² - d², 2(c d - a b)) / ‖q‖² = (1, 0, 0)
# step:   4. (2(b d - a c), 2(c d + a b), a² - b² - c² + d²) / ‖q‖² = (0, 0, 1)
# step:   5. R = matrix(q) = [[0, -1, 0],
# step:                       [1, 0, 0],
# step:                       [0, 0, 1]]
# step:   6. matrix(p) * [1, 0, 0] = (M x)ᵢ = Σⱼ Mᵢⱼ xⱼ = (0, 1, 0)
matrix(p) * [1, 0, 0]        # expect: (0, 1, 0)

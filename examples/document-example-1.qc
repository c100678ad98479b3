# Example 1 of the lecture "Zastosowanie algebry kwaternionów" (A. Mielczarek, 2014):
# rotate the point x = (1, 0, 0) about the axis v = (1/√2, 0, 1/√2) by θ = π/2,
# with R_q(x) = q x q⁻¹ and q = (cos θ/2, sin θ/2 v̂). Every step prints as the document has it.

# step:   1. sin(theta/2) * v = (1/2, 0, 1/2)
# step:   2. q = (1/√2, (1/2, 0, 1/2))
v = [1/√2, 0, 1/√2]          # the axis; already a unit vector
theta = π/2

# q = (cos(π/4), sin(π/4) v) = (1/√2, (0.5, 0, 0.5))
q = (cos(theta/2), sin(theta/2) * v)
q                            # expect: (1/√2, (1/2, 0, 1/2))
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (1/√2, 0, 1/√2)
# step:   3. θ/2 = π/4
# step:   4. cos(θ/2) = 1/√2
# step:   5. sin(θ/2) = 1/√2
# step:   6. rot(v, theta) = (cos(θ/2), sin(θ/2) v̂) = (1/√2, (1/2, 0, 1/2))
rot(v, theta)                # expect: (1/√2, (1/2, 0, 1/2))

# q⁻¹ = q̄ / ‖q‖², and for a unit quaternion the conjugate itself
# step:   1. ‖q‖² = 1
# step:   2. ‖q‖ = √(a² + ⟨v, v⟩) = 1
norm(q)                      # expect: 1
# step:   1. q̄ = (1/√2, (-1/2, 0, -1/2))
# step:   2. ‖q‖² = 1
# step:   3. q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))
inv(q)                       # expect: (1/√2, (-1/2, 0, -1/2))
# step:   1. q̄ = (a, -v) = (1/√2, (-1/2, 0, -1/2))
conj(q)                      # expect: (1/√2, (-1/2, 0, -1/2))

# the point as the quaternion (0, x)
# step:   1. q = (a₁, v₁) = (1/√2, (1/2, 0, 1/2))
# step:   2. x = (a₂, v₂) = (0, (1, 0, 0))
# step:   3. ⟨v₁, v₂⟩ = 1/2
# step:   4. v₁ × v₂ = (0, 1/2, 0)
# step:   5. a₁ a₂ - ⟨v₁, v₂⟩ = -1/2
# step:   6. a₁ v₂ + a₂ v₁ + v₁ × v₂ = (1/√2, 1/2, 0)
# step:   7. q * x = (a₁, v₁)(a₂, v₂) = (a₁ a₂ - ⟨v₁, v₂⟩, a₁ v₂ + a₂ v₁ + v₁ × v₂) = (-1/2, (1/√2, 1/2, 0))
x = (0, [1, 0, 0])
q * x                        # expect: (-1/2, (1/√2, 1/2, 0))
# step:   1. q = (a₁, v₁) = (1/√2, (1/2, 0, 1/2))
# step:   2. x = (a₂, v₂) = (0, (1, 0, 0))
# step:   3. ⟨v₁, v₂⟩ = 1/2
# step:   4. v₁ × v₂ = (0, 1/2, 0)
# step:   5. a₁ a₂ - ⟨v₁, v₂⟩ = -1/2
# step:   6. a₁ v₂ + a₂ v₁ + v₁ × v₂ = (1/√2, 1/2, 0)
# step:   7. q * x = (a₁, v₁)(a₂, v₂) = (a₁ a₂ - ⟨v₁, v₂⟩, a₁ v₂ + a₂ v₁ + v₁ × v₂) = (-1/2, (1/√2, 1/2, 0))
# step:   8. q̄ = (1/√2, (-1/2, 0, -1/2))
# step:   9. ‖q‖² = 1
# step:   10. q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))
# step:   11. q * x = (a₁, v₁) = (-1/2, (1/√2, 1/2, 0))
# step:   12. inv(q) = (a₂, v₂) = (1/√2, (-1/2, 0, -1/2))
# step:   13. ⟨v₁, v₂⟩ = -1/(2√2)
# step:   14. v₁ × v₂ = (-1/4, 1/(2√2), 1/4)
# step:   15. a₁ a₂ - ⟨v₁, v₂⟩ = 0
# step:   16. a₁ v₂ + a₂ v₁ + v₁ × v₂ = (1/2, 1/√2, 1/2)
# step:   17. q * x * inv(q) = (a₁, v₁)(a₂, v₂) = (a₁ a₂ - ⟨v₁, v₂⟩, a₁ v₂ + a₂ v₁ + v₁ × v₂) = (0, (1/2, 1/√2, 1/2))
q * x * inv(q)               # expect: (0, (1/2, 1/√2, 1/2))

# the same as a function of the vector
# step:   1. (0, [1, 0, 0]) = (0, (1, 0, 0))
# step:   2. q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))
# step:   3. q [1, 0, 0] = (-1/2, (1/√2, 1/2, 0))
# step:   4. q [1, 0, 0] q⁻¹ = (0, (1/2, 1/√2, 1/2))
# step:   5. R_q([1, 0, 0]) = q [1, 0, 0] q⁻¹ = (1/2, 1/√2, 1/2)
R(q, [1, 0, 0])              # expect: (1/2, 1/√2, 1/2)

# Composition of rotations, and the double cover: q and −q are the same rotation
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π/4
# step:   4. cos θ/2 = 1/√2
# step:   5. sin θ/2 = 1/√2
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (1/√2, (0, 0, 1/√2))
a = rot([0, 0, 1], π/2)
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (1, 0, 0)
# step:   3. θ/2 = π/4
# step:   4. cos θ/2 = 1/√2
# step:   5. sin θ/2 = 1/√2
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (1/√2, (1/√2, 0, 0))
b = rot([1, 0, 0], π/2)
# first b, then a: R_a(R_b(x)) = R_{ab}(x), one product of quaternions
# step:   1. x̌ = (0, x) = (0, (0, 1, 0))
# step:   2. q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/√2, 0, 0))
# step:   3. q x = (0, (0, 1/√2, 1/√2))
# step:   4. q x q⁻¹ = (0, (0, 0, 1))
# step:   5. R_q(x) = q x q⁻¹ = (0, 0, 1)
# step:   6. x̌ = (0, x) = (0, (0, 0, 1))
# step:   7. q⁻¹ = q̄ / ‖q‖² = (1/√2, (0, 0, -1/√2))
# step:   8. q x = (-1/√2, (0, 0, 1/√2))
# step:   9. q x q⁻¹ = (0, (0, 0, 1))
# step:   10. R_q(x) = q x q⁻¹ = (0, 0, 1)
R(a, R(b, [0, 1, 0]))        # expect: (0, 0, 1)
# step:   1. (a, v) = (1/√2, (0, 0, 1/√2))
# step:   2. (b, u) = (1/√2, (1/√2, 0, 0))
# step:   3. ⟨v, u⟩ = 0
# step:   4. v × u = (0, 1/2, 0)
# step:   5. ab − ⟨v, u⟩ = 1/2
# step:   6. a u + b v + v × u = (1/2, 1/2, 1/2)
# step:   7. (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) = (1/2, (1/2, 1/2, 1/2))
# step:   8. x̌ = (0, x) = (0, (0, 1, 0))
# step:   9. q⁻¹ = q̄ / ‖q‖² = (1/2, (-1/2, -1/2, -1/2))
# step:   10. q x = (-1/2, (-1/2, 1/2, 1/2))
# step:   11. q x q⁻¹ = (0, (0, 0, 1))
# step:   12. R_q(x) = q x q⁻¹ = (0, 0, 1)
R(a * b, [0, 1, 0])          # expect: (0, 0, 1)
# step:   1. (a, v) = (1/√2, (0, 0, 1/√2))
# step:   2. (b, u) = (1/√2, (1/√2, 0, 0))
# step:   3. ⟨v, u⟩ = 0
# step:   4. v × u = (0, 1/2, 0)
# step:   5. ab − ⟨v, u⟩ = 1/2
# step:   6. a u + b v + v × u = (1/2, 1/2, 1/2)
# step:   7. (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) = (1/2, (1/2, 1/2, 1/2))
a * b                        # expect: (1/2, (1/2, 1/2, 1/2))
# −q turns every point as q does: the two signs in q x q⁻¹ cancel
# step:   1. x̌ = (0, x) = (0, (1, 0, 0))
# step:   2. q⁻¹ = q̄ / ‖q‖² = (-1/√2, (0, 0, 1/√2))
# step:   3. q x = (0, (-1/√2, -1/√2, 0))
# step:   4. q x q⁻¹ = (0, (0, 1, 0))
# step:   5. R_q(x) = q x q⁻¹ = (0, 1, 0)
R(-a, [1, 0, 0])             # expect: (0, 1, 0)
# step:   1. x̌ = (0, x) = (0, (1, 0, 0))
# step:   2. q⁻¹ = q̄ / ‖q‖² = (1/√2, (0, 0, -1/√2))
# step:   3. q x = (0, (1/√2, 1/√2, 0))
# step:   4. q x q⁻¹ = (0, (0, 1, 0))
# step:   5. R_q(x) = q x q⁻¹ = (0, 1, 0)
R(a, [1, 0, 0])              # expect: (0, 1, 0)
-a ~= a                      # expect: true
-a == a                      # expect: false
# a full turn about any axis is −1, not 1; two full turns are 1
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π
# step:   4. cos θ/2 = -1
# step:   5. sin θ/2 = 0
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (-1, (0, 0, 0))
rot([0, 0, 1], 2π)           # expect: (-1, (0, 0, 0))
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = 2π
# step:   4. cos θ/2 = 1
# step:   5. sin θ/2 = 0
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (1, (0, 0, 0))
rot([0, 0, 1], 4π)           # expect: (1, (0, 0, 0))
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π
# step:   4. cos θ/2 = -1
# step:   5. sin θ/2 = 0
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (-1, (0, 0, 0))
# step:   7. x̌ = (0, x) = (0, (1, 2, 3))
# step:   8. q⁻¹ = q̄ / ‖q‖² = (-1, (0, 0, 0))
# step:   9. q x = (0, (-1, -2, -3))
# step:   10. q x q⁻¹ = (0, (1, 2, 3))
# step:   11. R_q(x) = q x q⁻¹ = (1, 2, 3)
R(rot([0, 0, 1], 2π), [1, 2, 3]) # expect: (1, 2, 3)

# Rotation by q x q⁻¹, and why the angle is halved
# The lecture's Example 1: turn x = (1, 0, 0) about v = (1/√2, 0, 1/√2) by θ = π/2.
v = [1/√2, 0, 1/√2]
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (1/√2, 0, 1/√2)
# step:   3. θ/2 = π/4
# step:   4. cos θ/2 = 1/√2
# step:   5. sin θ/2 = 1/√2
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (1/√2, (1/2, 0, 1/2))
q = rot(v, π/2)
q                            # expect: (1/√2, (1/2, 0, 1/2))
x = (0, [1, 0, 0])
# step:   1. (a, v) = (1/√2, (1/2, 0, 1/2))
# step:   2. (b, u) = (0, (1, 0, 0))
# step:   3. ⟨v, u⟩ = 1/2
# step:   4. v × u = (0, 1/2, 0)
# step:   5. ab − ⟨v, u⟩ = -1/2
# step:   6. a u + b v + v × u = (1/√2, 1/2, 0)
# step:   7. (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) = (-1/2, (1/√2, 1/2, 0))
q * x                        # expect: (-1/2, (1/√2, 1/2, 0))
# step:   1. (a, v) = (1/√2, (1/2, 0, 1/2))
# step:   2. (b, u) = (0, (1, 0, 0))
# step:   3. ⟨v, u⟩ = 1/2
# step:   4. v × u = (0, 1/2, 0)
# step:   5. ab − ⟨v, u⟩ = -1/2
# step:   6. a u + b v + v × u = (1/√2, 1/2, 0)
# step:   7. (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) = (-1/2, (1/√2, 1/2, 0))
# step:   8. q̄ = (a, −v) = (1/√2, (-1/2, 0, -1/2))
# step:   9. ‖q‖² = a² + ⟨v, v⟩ = 1
# step:   10. q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))
# step:   11. (a, v) = (-1/2, (1/√2, 1/2, 0))
# step:   12. (b, u) = (1/√2, (-1/2, 0, -1/2))
# step:   13. ⟨v, u⟩ = -1/(2√2)
# step:   14. v × u = (-1/4, 1/(2√2), 1/4)
# step:   15. ab − ⟨v, u⟩ = 0
# step:   16. a u + b v + v × u = (1/2, 1/√2, 1/2)
# step:   17. (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) = (0, (1/2, 1/√2, 1/2))
q * x * inv(q)               # expect: (0, (1/2, 1/√2, 1/2))
# step:   1. x̌ = (0, x) = (0, (1, 0, 0))
# step:   2. q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))
# step:   3. q x = (-1/2, (1/√2, 1/2, 0))
# step:   4. q x q⁻¹ = (0, (1/2, 1/√2, 1/2))
# step:   5. R_q(x) = q x q⁻¹ = (1/2, 1/√2, 1/2)
R(q, [1, 0, 0])              # expect: (1/2, 1/√2, 1/2)
# one product alone is no rotation: q x leaves the pure quaternions (its scalar part is −1/2)
# each of the two products turns by θ/2, and together they turn by θ: so q holds θ/2
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π/4
# step:   4. cos θ/2 = 1/√2
# step:   5. sin θ/2 = 1/√2
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (1/√2, (0, 0, 1/√2))
p = rot([0, 0, 1], π/2)
p                            # expect: (1/√2, (0, 0, 1/√2))
# step:   1. x̌ = (0, x) = (0, (1, 0, 0))
# step:   2. q⁻¹ = q̄ / ‖q‖² = (1/√2, (0, 0, -1/√2))
# step:   3. q x = (0, (1/√2, 1/√2, 0))
# step:   4. q x q⁻¹ = (0, (0, 1, 0))
# step:   5. R_q(x) = q x q⁻¹ = (0, 1, 0)
R(p, [1, 0, 0])              # expect: (0, 1, 0)
# q with the whole angle in it would turn twice as far
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π/2
# step:   4. cos θ/2 = 0
# step:   5. sin θ/2 = 1
# step:   6. q = (cos θ/2, sin θ/2 v̂) = (0, (0, 0, 1))
# step:   7. x̌ = (0, x) = (0, (1, 0, 0))
# step:   8. q⁻¹ = q̄ / ‖q‖² = (0, (0, 0, -1))
# step:   9. q x = (0, (0, 1, 0))
# step:   10. q x q⁻¹ = (0, (-1, 0, 0))
# step:   11. R_q(x) = q x q⁻¹ = (-1, 0, 0)
R(rot([0, 0, 1], π), [1, 0, 0]) # expect: (-1, 0, 0)
# the axis itself does not move
# step:   1. x̌ = (0, x) = (0, (1/√2, 0, 1/√2))
# step:   2. q⁻¹ = q̄ / ‖q‖² = (1/√2, (-1/2, 0, -1/2))
# step:   3. q x = (-1/√2, (1/2, 0, 1/2))
# step:   4. q x q⁻¹ = (0, (1/√2, 0, 1/√2))
# step:   5. R_q(x) = q x q⁻¹ = (1/√2, 0, 1/√2)
R(q, [1/√2, 0, 1/√2])        # expect: (1/√2, 0, 1/√2)

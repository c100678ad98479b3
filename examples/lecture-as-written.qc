# The lecture's Examples 1 and 2 typed exactly as it prints them: Greek letters, ⁻¹ and ², the
# minus sign −, ‖q‖ and ⟨v, u⟩, and its juxtapositions sin(θ/2) v and (1, 0, 0, T/2)(1, 0, 0, x).
# (Two names side by side, the lecture's "q x", stay an error: write q*x.)

# Example 1: rotate x = (1, 0, 0) about v = (1/√2, 0, 1/√2) by θ = π/2
v = (1/√2, 0, 1/√2)
θ = π/2
x = (0, (1, 0, 0))
q = (cos(θ/2), sin(θ/2) v)
q                            # expect: (1/√2, (1/2, 0, 1/2))
q⁻¹                          # expect: (1/√2, (-1/2, 0, -1/2))
q*x                          # expect: (-1/2, (1/√2, 1/2, 0))
q*x*q⁻¹                      # expect: (0, (1/2, 1/√2, 1/2))
‖q‖                          # expect: 1
q⁻¹ == conj(q)/‖q‖²          # expect: true

# the lecture's formulas, as it writes them
i²                           # expect: (-1, (0, 0, 0))
(1, −v) == conj((1, v))      # expect: true
⟨v, v⟩                       # expect: 1
(2, v)(3, (0, 1, 0)) == (2*3 − ⟨v, (0, 1, 0)⟩, 2 (0, 1, 0) + 3 v + v × (0, 1, 0))   # expect: true

# Example 2: translate x = (3, 1, 0) by T = (0, 2, 4): F = (1, 0, 0, T/2)(1, 0, 0, x)(1, 0, 0, T/2)
x = (3, 1, 0)
T = (0, 2, 4)
(1, 0, 0, T/2)(1, 0, 0, x)   # expect: (1, 0, 0, (3, 2, 2))
(1, 0, 0, T/2)(1, 0, 0, x)(1, 0, 0, T/2)   # expect: (1, 0, 0, (3, 3, 4))

# the names the lecture gives the parts of a dual quaternion
a = 1; aε = 0; vε = (3, 1, 0)
(a, 0, aε, vε)               # expect: (1, 0, 0, (3, 1, 0))

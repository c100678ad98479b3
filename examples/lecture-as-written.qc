# Every example of the lecture typed as its slides write it: Greek letters, ⁻¹ and ², the minus
# sign −, ‖q‖ and ⟨v, u⟩, the bar of a conjugate (q̄, q̌̄), and products written side by side
# (q x q⁻¹, a₀ + a₁ i, sin(θ/2) v, (1, 0, 0, T/2)(1, 0, 0, x)), with the slides' values.

# slide 1: q = a₀ + a₁ i + a₂ j + a₃ k
sym a₀ a₁ a₂ a₃
q = a₀ + a₁ i + a₂ j + a₃ k
q                            # expect: (a₀, (a₁, a₂, a₃))
‖q‖² == a₀² + a₁² + a₂² + a₃²   # expect: true

# slide 2: the multiplication table
i i == −1                    # expect: true
i j == k                     # expect: true
j i == −k                    # expect: true
j k == i                     # expect: true
k j == −i                    # expect: true
k i == j                     # expect: true
i k == −j                    # expect: true

# slide 3: the pair form (a, v) and its operations, in letters
sym a b
sym v u : vector
(a, v) + (b, u) == (a + b, v + u)                          # expect: true
(a, v)(b, u) == (a b − ⟨v, u⟩, a u + b v + v × u)           # expect: true
‖(a, v)‖² == a² + ⟨v, v⟩                                   # expect: true
(a, v)̄ == (a, −v)                                          # expect: true

# slide 5, Example 1: rotate x = (1, 0, 0) about v = (1/√2, 0, 1/√2) by θ = π/2
v = (1/√2, 0, 1/√2)
θ = π/2
x = (0, (1, 0, 0))
q = (cos(θ/2), sin(θ/2) v)
q                            # expect: (1/√2, (1/2, 0, 1/2))
q⁻¹                          # expect: (1/√2, (-1/2, 0, -1/2))
q̄                            # expect: (1/√2, (-1/2, 0, -1/2))
q⁻¹ == q̄ / ‖q‖²              # expect: true
q x                          # expect: (-1/2, (1/√2, 1/2, 0))
q x q⁻¹                      # expect: (0, (1/2, 1/√2, 1/2))
R_q(x)                       # expect error: unknown function 'R_q'; the subscript is the first argument: write R(q, x)
R(q, x)                      # expect: (0, (1/2, 1/√2, 1/2))

# slide 7: the product of dual quaternions q̌ť = q t + ε(q t_ε + q_ε t), and the conjugate
sym c d
sym w z : vector
q̌ = (a, v, c, w)
ť = (b, u, d, z)
q̌ ť == (a b − ⟨v, u⟩, a u + b v + v × u, a d + c b − ⟨v, z⟩ − ⟨w, u⟩, a z + d v + c u + b w + v × z + w × u)   # expect: true
q̌̄ == (a, −v, −c, w)         # expect: true

# slide 9, Example 2: translate x = (3, 1, 0) by T = (0, 2, 4)
x = (3, 1, 0)
T = (0, 2, 4)
q̌ = (1, 0, 0, T/2)
x̌ = (1, 0, 0, x)
F = (1, 0, 0, T/2)(1, 0, 0, x)(1, 0, 0, T/2)
F                            # expect: (1, 0, 0, (3, 3, 4))
(1, 0, 0, T/2)(1, 0, 0, x)   # expect: (1, 0, 0, (3, 2, 2))
(1, 0, 0, x + T/2)(1, 0, 0, T/2)   # expect: (1, 0, 0, (3, 3, 4))
q̌ x̌ q̌̄                        # expect: (1, 0, 0, (3, 3, 4))
F(q̌, x)                      # expect: (1, 0, 0, (3, 3, 4))

# slide 8: for a rotation q̌_R = (q, 0), F is R_q
q = (cos(θ/2), sin(θ/2) (1/√2, 0, 1/√2))
q̌ = (q, 0)
x̌ = (1, 0, 0, (1, 0, 0))
q̌ x̌ q̌̄                        # expect: (1, 0, 0, (1/2, 1/√2, 1/2))

# the ASCII spellings --format ascii prints read back
theta == θ                   # expect: true
|T| == ‖T‖                   # expect: true
<T, x> == ⟨T, x⟩             # expect: true
q^-1 == q⁻¹                  # expect: true
q' == q̄                      # expect: true

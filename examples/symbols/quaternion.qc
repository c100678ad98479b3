# A quaternion of symbols, q = (q₀, (q₁, q₂, q₃)): its norm, conjugate, inverse, rotation matrix
# and rotation, first for any q, then for a unit q (:assume unit q).
sym q : quaternion
sym x y z

norm(q)^2                    # expect: q₀² + q₁² + q₂² + q₃²
norm(q)                      # expect: √(q₀² + q₁² + q₂² + q₃²)
conj(q)                      # expect: (q₀, (-q₁, -q₂, -q₃))
# q⁻¹ = q̄ / ‖q‖²: a fraction, one component a line when the tuple is long
inv(q)                       # expect: (q₀/(q₀² + q₁² + q₂² + q₃²),
                             # expect:  (-q₁/(q₀² + q₁² + q₂² + q₃²),
                             # expect:   -q₂/(q₀² + q₁² + q₂² + q₃²),
                             # expect:   -q₃/(q₀² + q₁² + q₂² + q₃²)))
q * inv(q)                   # expect: (1, (0, 0, 0))
# the (1, 1) entry of the rotation matrix of any q ≠ 0
matrix(q) * [1, 0, 0]        # expect: ((q₀² + q₁² - q₂² - q₃²)/(q₀² + q₁² + q₂² + q₃²),
                             # expect:  2(q₀q₃ + q₁q₂)/(q₀² + q₁² + q₂² + q₃²),
                             # expect:  2(q₁q₃ - q₀q₂)/(q₀² + q₁² + q₂² + q₃²))

# a unit quaternion: ‖q‖² = 1 is now part of the reduction, as cos² + sin² = 1 is
:assume unit q
norm2(q)                     # expect: 1
inv(q) == conj(q)            # expect: true
matrix(q)                    # expect: [[1 - 2(q₂² + q₃²), 2(q₁q₂ - q₀q₃), 2(q₀q₂ + q₁q₃)],
                             # expect:  [2(q₀q₃ + q₁q₂), 1 - 2(q₁² + q₃²), 2(q₂q₃ - q₀q₁)],
                             # expect:  [2(q₁q₃ - q₀q₂), 2(q₀q₁ + q₂q₃), 1 - 2(q₁² + q₂²)]]
R(q, [1, 0, 0])              # expect: (1 - 2(q₂² + q₃²), 2(q₀q₃ + q₁q₂), 2(q₁q₃ - q₀q₂))
R(q, [x, y, z]) == matrix(q) * [x, y, z]   # expect: true
# R_q(x) = q x q⁻¹ of a point in symbols: the rotation matrix's rows, gathered by x, y, z
R(q, [x, y, z])              # expect: ((1 - 2(q₂² + q₃²)) x + 2(q₁q₂ - q₀q₃) y + 2(q₀q₂ + q₁q₃) z,
                             # expect:  2(q₀q₃ + q₁q₂) x + (1 - 2(q₁² + q₃²)) y + 2(q₂q₃ - q₀q₁) z,
                             # expect:  2(q₁q₃ - q₀q₂) x + 2(q₀q₁ + q₂q₃) y + (1 - 2(q₁² + q₂²)) z)

# where a formula needs a sign or a branch, it says so
euler(q, "ZYX")              # expect error: euler needs numbers: q₂ is a symbol
angle(q)                     # expect error: angle needs numbers: q₀ is a symbol

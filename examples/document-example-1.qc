# Example 1 of the lecture "Zastosowanie algebry kwaternionów" (A. Mielczarek, 2014):
# rotate the point x = (1, 0, 0) about the axis v = (1/√2, 0, 1/√2) by θ = π/2,
# with R_q(x) = q x q⁻¹ and q = (cos θ/2, sin θ/2 v̂). Every step prints as the document has it.

v = [1/√2, 0, 1/√2]          # the axis; already a unit vector
theta = π/2

# q = (cos(π/4), sin(π/4) v) = (1/√2, (0.5, 0, 0.5))
q = (cos(theta/2), sin(theta/2) * v)
q                            # expect: (1/√2, (1/2, 0, 1/2))
rot(v, theta)                # expect: (1/√2, (1/2, 0, 1/2))

# q⁻¹ = q̄ / ‖q‖², and for a unit quaternion the conjugate itself
norm(q)                      # expect: 1
inv(q)                       # expect: (1/√2, (-1/2, 0, -1/2))
conj(q)                      # expect: (1/√2, (-1/2, 0, -1/2))

# the point as the quaternion (0, x)
x = (0, [1, 0, 0])
q * x                        # expect: (-1/2, (1/√2, 1/2, 0))
q * x * inv(q)               # expect: (0, (1/2, 1/√2, 1/2))

# the same as a function of the vector
R(q, [1, 0, 0])              # expect: (1/2, 1/√2, 1/2)

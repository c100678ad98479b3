# A rotation by a symbolic angle t: cos(t/2) and sin(t/2) are atoms, with cos² + sin² = 1.
sym t
sym x y z

q = rot([0, 0, 1], t)
q                            # expect: (cos(t/2), (0, 0, sin(t/2)))
norm(q)                      # expect: 1
cos(t/2)^2 + sin(t/2)^2      # expect: 1
# R_q(x) about z, in cos t/2 and sin t/2 (cos t = 1 − 2 sin²(t/2), sin t = 2 cos(t/2) sin(t/2))
R(q, [x, y, z])              # expect: ((1 - 2sin(t/2)²) x - 2cos(t/2) sin(t/2) y,
                             # expect:  2cos(t/2) sin(t/2) x + (1 - 2sin(t/2)²) y,
                             # expect:  z)

# subs puts numbers in, and the atoms are computed again: t = π/2 turns x into y
subs(R(q, [x, y, z]), t, π/2)                 # expect: (-y, x, z)
subs(R(q, [x, y, z]), t, π/3, x, 1, y, 0)     # expect: (1/2, √3/2, z)
subs(R(q, [1, 0, 0]), "t", π)                 # expect: (-1, 0, 0)

# the other built-ins for symbols
sym a b
expand(2*(a + b)^2)          # expect: 2a² + 4a b + 2b²
2*(a + b)^2                  # expect: 2(a² + 2a b + b²)
factor(a^2 - b^2)            # expect: (a + b)(a - b)
factor((a^2 - b^2)/(2*a + 2*b))   # expect: (a - b)/2
coeff((a + b)^3, a, 2)       # expect: 3b
coeff((a + b)^3, b)          # expect: 3a²

# a name that is assigned is no longer a symbol
a = 2
a*b                          # expect: 2b
:vars                        # expect: sym t
                             # expect: sym x
                             # expect: sym y
                             # expect: sym z
                             # expect: sym b
                             # expect: a = 2
                             # expect: q = (cos(t/2), (0, 0, sin(t/2)))

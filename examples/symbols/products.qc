# The lecture's product formula, derived in symbols: declare a b as scalars and v u as vectors,
# (v₁, v₂, v₃) and (u₁, u₂, u₃), and multiply the quaternions (a, v) and (b, u).
sym a b
sym v u : vector

# (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u), componentwise
(a, v)*(b, u)                # expect: (a b - v₁u₁ - v₂u₂ - v₃u₃,
                             # expect:  (a u₁ + b v₁ + v₂u₃ - v₃u₂,
                             # expect:   a u₂ + b v₂ - v₁u₃ + v₃u₁,
                             # expect:   a u₃ + b v₃ + v₁u₂ - v₂u₁))

# the product does not commute: only the cross product term is left, 2 v × u
(a, v)*(b, u) - (b, u)*(a, v)   # expect: (0, (2(v₂u₃ - v₃u₂), 2(v₃u₁ - v₁u₃), 2(v₁u₂ - v₂u₁)))
2*(v × u)                       # expect: (2(v₂u₃ - v₃u₂), 2(v₃u₁ - v₁u₃), 2(v₁u₂ - v₂u₁))
(a, v)*(b, u) - (b, u)*(a, v) == (0, 2*(v × u))   # expect: true

# i² = −1 and friends hold for the symbols' coefficients alike
(0, v)*(0, v)                # expect: (-v₁² - v₂² - v₃², (0, 0, 0))

# in sum notation, a + x i + y j + z k
:notation sum
(a, v)                       # expect: a + v₁ i + v₂ j + v₃ k
(a, v)*(0, [0, 0, 1])        # expect: -v₃ + v₂ i - v₁ j + a k
:notation pair

# the same in the other formats
:format ascii
(a, v)*(b, u) - (b, u)*(a, v)   # expect: (0, (2*(v2*u3 - v3*u2), 2*(v3*u1 - v1*u3), 2*(v1*u2 - v2*u1)))
a^2*b/3                         # expect: a^2*b/3
:format latex
a^2*b/3                         # expect: \frac{a^{2} b}{3}
expand(v)                       # expect: \left(v_{1}, v_{2}, v_{3}\right)
v                               # expect: v
:format json
a*b - dot(v, u)                 # expect: {"type": "scalar", "text": "a b - v₁u₁ - v₂u₂ - v₃u₃", "exact": true, "symbolic": true, "value": null, "index": 20}

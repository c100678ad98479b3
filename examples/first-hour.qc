# A newcomer's first hour: checking results with ==, reading components, the cross product of the
# lecture's i, j, k, and angles in degrees. Every expected value below is worked out by hand in
# the comment before it.

# Turning a quarter about x and then a quarter about y is a third of a turn about (1, 1, 1):
# (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) with a = b = 1/√2, v = (1/√2, 0, 0),
# u = (0, 1/√2, 0) gives (1/2, (1/2, 1/2, 1/2)) = (cos 60°, sin 60° (1, 1, 1)/√3).
p = rot([1, 0, 0], 90°)
r = rot([0, 1, 0], 90°)
p*r                                 # expect: (1/2, (1/2, 1/2, 1/2))
p*r == rot([1, 1, 1], 120°)         # expect: true
p*r != rot([1, 1, 1], 120°)         # expect: false
r*p == p*r                          # expect: false

# Comparison is after promotion: i j = k (Hamilton), and the scalar 2 is the quaternion (2, 0).
i*j == k                            # expect: true
2 == (2, 0)                         # expect: true
[1, 2, 3] == (0, [1, 2, 3])         # expect: true

# q and −q are the same rotation: turning by 450° is cos 225° = −1/√2, sin 225° = −1/√2,
# that is −rot(z, 90°). Not equal, but ~= says "the same rotation".
rot([0, 0, 1], 450°) == rot([0, 0, 1], 90°)    # expect: false
rot([0, 0, 1], 450°) ~= rot([0, 0, 1], 90°)    # expect: true
rot([0, 0, 1], 90°) ~= rot([0, 0, 1], -90°)    # expect: false

# Components by name: x, y, z of a vector; w (the scalar part), x, y, z of a quaternion, in the
# order of the tuple (w, x, y, z); the fields of a record.
x = R(p*r, [1, 0, 0])               # the third of a turn takes x to y
x                                   # expect: (0, 1, 0)
x.y                                 # expect: 1
(p*r).w                             # expect: 1/2
(p*r).z                             # expect: 1/2
screw(rot([0, 0, 1], π/2) * trans([0, 0, 2])).displacement   # expect: 2
x.w                                 # expect error: a vector has the components x, y and z, not 'w'

# The lecture identifies i, j, k with e1, e2, e3, so × and dot take pure quaternions:
# e1 × e2 = e3, and ⟨e1, e2⟩ = 0. A quaternion with a scalar part has no cross product.
i × j                               # expect: (0, (0, 0, 1))
j × [0, 0, 1]                       # expect: (0, (1, 0, 0))
dot(i, j)                           # expect: 0
dot(i + 2j, [0, 3, 0])              # expect: 6
(1 + i) × j                         # expect error: × needs two vectors or pure quaternions (0, v), got a quaternion whose scalar part is not 0

# Degrees on a vector of joint angles apply to each component: 90° = π/2, 45° = π/4.
[90, 0, 45]°                        # expect: (π/2, 0, π/4)
[90, 0, 45]° == [π/2, 0, π/4]       # expect: true

# (a, 0): a 0 in the vector slot is the zero vector, as in (a, v, aε, vε).
(2, 0)                              # expect: (2, (0, 0, 0))
(2, 0) * i                          # expect: (0, (2, 0, 0))

# A line ending in an operator goes on: this is one statement, 1 + 2 = 3.
1 +
  2                                 # expect: 3

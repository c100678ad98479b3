# Example 2 of the lecture: translate the point x = (3, 1, 0) by T = (0, 2, 4) with dual
# quaternions, F(x̌) = q̌ x̌ q̌̄, where x̌ = (1, 0, 0, x) and q̌ = (1, 0, 0, T/2).

x = [3, 1, 0]
T = [0, 2, 4]

xd = (1, 0, 0, x)            # the point x̌ = (1, 0, 0, x)
xd                           # expect: (1, 0, 0, (3, 1, 0))
point(x)                     # expect: (1, 0, 0, (3, 1, 0))

qT = (1, 0, 0, T/2)          # the translation q̌ = (1, 0, 0, T/2)
qT                           # expect: (1, 0, 0, (0, 1, 2))
trans(T)                     # expect: (1, 0, 0, (0, 1, 2))

# the document's conjugate (a, −v, −aε, vε) leaves a pure translation as it is
conj(qT)                     # expect: (1, 0, 0, (0, 1, 2))

# (1, 0, 0, T/2)(1, 0, 0, x) = (1, 0, 0, x + T/2)
qT * xd                      # expect: (1, 0, 0, (3, 2, 2))
# … (1, 0, 0, T/2) = (1, 0, 0, x + T) = (1, 0, 0, (3, 3, 4))
qT * xd * conj(qT)           # expect: (1, 0, 0, (3, 3, 4))
F(qT, x)                     # expect: (1, 0, 0, (3, 3, 4))

# written with ε: q̌ = 1 + ε T/2 as a quaternion, ε² = 0
(1 + ε*(0, T/2)) * (1 + ε*(0, x)) * (1 + ε*(0, T/2))   # expect: (1, 0, 0, (3, 3, 4))
ε * ε                        # expect: (0, (0, 0, 0), 0, 0)

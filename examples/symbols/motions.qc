# Dual quaternions in symbols: the product formula of the lecture, the conjugate
# (a, −v, −aε, vε), and the transform F of a point under a translation.
sym p pe q qe : quaternion

# (p + ε pε)(q + ε qε) = p q + ε (p qε + pε q)
(p, pe)*(q, qe)              # expect: (p₀q₀ - p₁q₁ - p₂q₂ - p₃q₃,
                             # expect:  (p₀q₁ + p₁q₀ + p₂q₃ - p₃q₂,
                             # expect:   p₀q₂ - p₁q₃ + p₂q₀ + p₃q₁,
                             # expect:   p₀q₃ + p₁q₂ - p₂q₁ + p₃q₀),
                             # expect:  p₀qe₀ - p₁qe₁ - p₂qe₂ - p₃qe₃ + pe₀q₀ - pe₁q₁ - pe₂q₂ - pe₃q₃,
                             # expect:  (p₀qe₁ + p₁qe₀ + p₂qe₃ - p₃qe₂ + pe₀q₁ + pe₁q₀ + pe₂q₃ - pe₃q₂,
                             # expect:   p₀qe₂ - p₁qe₃ + p₂qe₀ + p₃qe₁ + pe₀q₂ - pe₁q₃ + pe₂q₀ + pe₃q₁,
                             # expect:   p₀qe₃ + p₁qe₂ - p₂qe₁ + p₃qe₀ + pe₀q₃ + pe₁q₂ - pe₂q₁ + pe₃q₀))
(p, pe)*(q, qe) == (p*q, p*qe + pe*q)   # expect: true

# the document's conjugate of q̌ = (a, v, aε, vε)
sym a ae
sym v ve : vector
# a vector whose components are one expression in vector symbols prints by their names
conj((a, v, ae, ve))         # expect: (a, -v, -ae, ve)
expand(conj((a, v, ae, ve))) # expect: (a, (-v₁, -v₂, -v₃), -ae, (ve₁, ve₂, ve₃))
sym Q : dual
conj(Q)                      # expect: (Q₀, (-Q₁, -Q₂, -Q₃), -Qε₀, (Qε₁, Qε₂, Qε₃))

# F(trans(T), point(x)) = (1, 0, 0, x + T): the translation moves the point by T
sym x T : vector
F(trans(T), point(x))        # expect: (1, 0, 0, x + T)
expand(F(trans(T), point(x)))   # expect: (1, 0, 0, (x₁ + T₁, x₂ + T₂, x₃ + T₃))
F(trans(T), point(x)) == point(x + T)   # expect: true

# The lecture's advantages slide, measured: quaternions against matrices
# every count is taken by quatcalc while it runs the formulas (mul, add, div, sqrt, trig)
# less memory: 4 numbers against 9, and 8 against 12 or 16 for rigid motions
compare("storage")           # expect: (quaternion: 4, matrix: 9, dual: 8, matrix3x4: 12, matrix4x4: 16)
# composing two rotations: the quaternion product against the 3×3 matrix product
compare("compose")           # expect: (quaternion: (mul: 16, add: 12), matrix: (mul: 27, add: 18))
# step:   1. ‖v‖ = √⟨v, v⟩ = 1
# step:   2. v̂ = v / ‖v‖ = (0, 0, 1)
# step:   3. θ/2 = π/4
# step:   4. cos(θ/2) = 1/√2
# step:   5. sin(θ/2) = 1/√2
# step:   6. rot([0, 0, 1], π/2) = (cos(θ/2), sin(θ/2) v̂) = (1/√2, (0, 0, 1/√2))
# step:   7. ‖v‖ = √⟨v, v⟩ = 1
# step:   8. v̂ = v / ‖v‖ = (1, 0, 0)
# step:   9. θ/2 = π/4
# step:   10. cos(θ/2) = 1/√2
# step:   11. sin(θ/2) = 1/√2
# step:   12. rot([1, 0, 0], π/2) = (cos(θ/2), sin(θ/2) v̂) = (1/√2, (1/√2, 0, 0))
# step:   13. rot([0, 0, 1], π/2) = (a, v) = (1/√2, (0, 0, 1/√2))
# step:   14. rot([1, 0, 0], π/2) = (b, u) = (1/√2, (1/√2, 0, 0))
# step:   15. ⟨v, u⟩ = 0
# step:   16. v × u = (0, 1/2, 0)
# step:   17. a b - ⟨v, u⟩ = 1/2
# step:   18. a u + b v + v × u = (1/2, 1/2, 1/2)
# step:   19. (a, v)(b, u) = (a b - ⟨v, u⟩, a u + b v + v × u) = (1/2, (1/2, 1/2, 1/2))
cost(rot([0, 0, 1], π/2) * rot([1, 0, 0], π/2)) # expect: (mul: 28, add: 16, div: 8, sqrt: 2, trig: 4)
# rotating a vector costs more with quaternions (the slide's disadvantage): q x q⁻¹ with its
# inverse, the same expanded for a unit q, M x, and the cost of making M from q
compare("rotate")            # expect: (sandwich: (mul: 36, add: 27, div: 4), expanded: (mul: 18, add: 12), matrix: (mul: 9, add: 6), tomatrix: (mul: 20, add: 18))
# an easy inverse: the conjugate and the transpose are free, a general inverse is not
compare("invert")            # expect: (conj: 0, transpose: 0, quaternion: (mul: 4, add: 3, div: 4), matrix: (mul: 21, add: 11, div: 9))
# renormalising a drifted rotation: divide by the norm against Gram–Schmidt
compare("normalize")         # expect: (quaternion: (mul: 4, add: 3, div: 4, sqrt: 1), matrix: (mul: 27, add: 21, div: 9, sqrt: 3))
# a six-link chain: five products of dual quaternions against five of 4×4 matrices
compare("chain")             # expect: (dual: (mul: 240, add: 200), matrix: (mul: 320, add: 240))

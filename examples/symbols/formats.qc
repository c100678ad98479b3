# The formulas of examples/symbols in the other three formats: ascii (v1, a^2, a*b), LaTeX
# (v_{1}, a^{2}) and JSON, whose "text" is the unicode form on one line, "symbolic": true and
# "value": null.
sym a b ae
sym v u ve x T : vector
sym q : quaternion
:assume unit q
:format ascii
(a, v)*(b, u)                   # expect: (a*b - v1*u1 - v2*u2 - v3*u3,
                                # expect:  (a*u1 + b*v1 + v2*u3 - v3*u2,
                                # expect:   a*u2 + b*v2 - v1*u3 + v3*u1,
                                # expect:   a*u3 + b*v3 + v1*u2 - v2*u1))
(a, v)*(b, u) - (b, u)*(a, v)   # expect: (0, (2*(v2*u3 - v3*u2), 2*(v3*u1 - v1*u3), 2*(v1*u2 - v2*u1)))
matrix(q)                       # expect: [[1 - 2*(q2^2 + q3^2), 2*(q1*q2 - q0*q3), 2*(q0*q2 + q1*q3)],
                                # expect:  [2*(q0*q3 + q1*q2), 1 - 2*(q1^2 + q3^2), 2*(q2*q3 - q0*q1)],
                                # expect:  [2*(q1*q3 - q0*q2), 2*(q0*q1 + q2*q3), 1 - 2*(q1^2 + q2^2)]]
inv(q)                          # expect: (q0, (-q1, -q2, -q3))
F(trans(T), point(x))           # expect: (1, 0, 0, x + T)
conj((a, v, ae, ve))            # expect: (a, -v, -ae, ve)
:format latex
(a, v)*(b, u)                   # expect: \begin{aligned}&\bigl(a b - v_{1} u_{1} - v_{2} u_{2} - v_{3} u_{3}, \\ &\kern0.5em \bigl(a u_{1} + b v_{1} + v_{2} u_{3} - v_{3} u_{2}, \\ &\kern1em a u_{2} + b v_{2} - v_{1} u_{3} + v_{3} u_{1}, \\ &\kern1em a u_{3} + b v_{3} + v_{1} u_{2} - v_{2} u_{1}\bigr)\bigr)\end{aligned}
(a, v)*(b, u) - (b, u)*(a, v)   # expect: \left(0, \left(2 \left(v_{2} u_{3} - v_{3} u_{2}\right), 2 \left(v_{3} u_{1} - v_{1} u_{3}\right), 2 \left(v_{1} u_{2} - v_{2} u_{1}\right)\right)\right)
matrix(q)                       # expect: \begin{pmatrix}1 - 2 \left(q_{2}^{2} + q_{3}^{2}\right) & 2 \left(q_{1} q_{2} - q_{0} q_{3}\right) & 2 \left(q_{0} q_{2} + q_{1} q_{3}\right) \\[3pt] 2 \left(q_{0} q_{3} + q_{1} q_{2}\right) & 1 - 2 \left(q_{1}^{2} + q_{3}^{2}\right) & 2 \left(q_{2} q_{3} - q_{0} q_{1}\right) \\[3pt] 2 \left(q_{1} q_{3} - q_{0} q_{2}\right) & 2 \left(q_{0} q_{1} + q_{2} q_{3}\right) & 1 - 2 \left(q_{1}^{2} + q_{2}^{2}\right)\end{pmatrix}
F(trans(T), point(x))           # expect: \left(1, 0, 0, x + T\right)
conj((a, v, ae, ve))            # expect: \left(a, -v, -\mathit{ae}, \mathit{ve}\right)
:format json
(a, v)*(b, u) - (b, u)*(a, v)   # expect: {"type": "quaternion", "text": "(0, (2(v₂u₃ - v₃u₂), 2(v₃u₁ - v₁u₃), 2(v₁u₂ - v₂u₁)))", "exact": true, "symbolic": true, "value": null, "index": 19}
matrix(q)                       # expect: {"type": "matrix", "text": "[[1 - 2(q₂² + q₃²), 2(q₁q₂ - q₀q₃), 2(q₀q₂ + q₁q₃)],\n [2(q₀q₃ + q₁q₂), 1 - 2(q₁² + q₃²), 2(q₂q₃ - q₀q₁)],\n [2(q₁q₃ - q₀q₂), 2(q₀q₁ + q₂q₃), 1 - 2(q₁² + q₂²)]]", "exact": true, "symbolic": true, "value": null, "index": 20}
F(trans(T), point(x))           # expect: {"type": "dualquat", "text": "(1, 0, 0, x + T)", "exact": true, "symbolic": true, "value": null, "index": 21}

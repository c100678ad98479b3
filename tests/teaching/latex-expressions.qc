# Every operation with worked steps of its own, and every kind of value, for the KaTeX check
# (tests/teaching/katex_check.js). Not an example: it has no expectations.
q = rot([1/√2, 0, 1/√2], π/2)
p = rot([0, 0, 1], π/3)
x = [1, 2, 3]
d = (1, [2, 3, 4], 5, [6, 7, 8])
q * p
i * j
k * -j
q + p
q - p
x + [1, 1, 1]
x - [1, 1, 1]
2 * q
q / 2
x / 2
q / p
2 * d
d + d
d - d
d * d
conj(q)
conj(x)
conj(d)
qconj(d)
dconj(d)
norm(q)
norm(x)
norm(d)
norm2(q)
norm2(x)
unit(2 * q)
unit(x)
unit(d)
inv(q)
inv(d)
inv(2)
dot(x, x)
dot(q, p)
cross(x, [0, 1, 0])
x × [0, 1, 0]
rot(x, π/5)
R(q, x)
R(q, i)
F(trans([0, 2, 4]), [3, 1, 0])
F(trans([0, 2, 4]) * (q, 0), point([3, 1, 0]))
trans([0, 2, 4])
point([3, 1, 0])
matrix(q)
matrix(trans([1, 2, 3]) * (p, 0))
matrix(q) * matrix(p)
matrix(q) * x
matrix(q) + matrix(p)
frommatrix(matrix(q))
transpose(matrix(q))
det(matrix(q))
slerp(1, p, 1/3)
slerp(q, -p, 1/2)
nlerp(q, p, 1/2)
squad(1, p, 1, q, 1/2)
sclerp(trans([0, 0, 0]), trans([2, 4, 6]), 1/2)
dh(π/2, 1, 2, π/3)
mdh(π/2, 1, 2, π/3)
exp((0, [0, 0, π/2]))
exp(1)
log(q)
log(k)
q^3
q^(1/2)
d^2
euler(q, "ZYX")
euler(fromeuler("ZYX", π/4, π/2, π/6), "ZYX")
fromeuler("xyz", π/2, 0, π/3)
axis(q)
angle(q)
rotvec(q)
fromrotvec([0, 0, π/2])
screw(trans([0, 0, 2]) * (p, 0))
screw(d).axis
approx(q)
approx(d)
rot([1, 0, 0], 17°)
q ~= -q
q == p
"ZYX"
re(q)
vec(q)
real(d)
dual(d)
cost(q * p)
steps(R(q, x))
compare("storage")
compare("rotate")
f(y) = q * y * conj(q)
f(i)
g(a, b) = f(a) + f(b)
g(i, j)
under_score(t) = t * i
under_score(j)
:angles deg
euler(q, "XYZ")
angle(p)
:angles rad
:mode approx
q * p
R(q, x)
:mode exact
# more steps than a statement keeps: the last row says how many were left out
f0(x) = x * j
f1(x) = f0(x) + f0(x)
f2(x) = f1(x) + f1(x)
f3(x) = f2(x) + f2(x)
f4(x) = f3(x) + f3(x)
f5(x) = f4(x) + f4(x)
f6(x) = f5(x) + f5(x)
f7(x) = f6(x) + f6(x)
f8(x) = f7(x) + f7(x)
f8(i)
q⁻¹
‖q‖
⟨x, x⟩
# LaTeX a class reads: a long result in rows, a_ε, fractions in a matrix, record fields as text
sym a b
sym v u : vector
(a, v)*(b, u)
sym p : dual
p
matrix(rot([1, 0, 0], π/3))
screw(trans([0, 0, 1]) * rot([0, 0, 1], π/2))

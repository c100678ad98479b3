sym a b c d; (a + b + c + d)^40
sym q : quaternion; x = q.w^60; :assume unit q; x*q.x; :vars; :clear; q
sym t; cos(t)^50 * sin(t)^51; sqrt(cos(t) + 1)^7; cos(sqrt(t))
sym v u : vector; unit(v) * unit(u); inv(v); rot(v, t); R(rot(v, t), u); matrix(rot(v, t))
sym P Q : dual; inv(P); P^3; F(P, Q); screw(P); sclerp(P, Q, 1/2); exp(P); log(P)
sym a; a == 1; a ~= a; abs(a); approx(a); a^a; 2^a; a^(1/2); a/0; 1/(a - a); √a; ∛a
sym a; subs(a, a); subs(a, a, a + 1); subs(1/a, a, 0); factor(a^4 - 1); coeff(a, a, -1); expand(a)
sym a b; euler((a, [b, 0, 0]), "ZYX"); slerp((a, 0), (b, 0), 1/2); angle((a, [b, 0, 0])); frommatrix(matrix((a, [b, 0, 0])))
:format json
sym a; a; (a, [a, a, a]); [[a, 1], [1, a]]; det([[a, 1], [1, a]])
:format latex
sym θ α; sym x₁
sym sym; sym : vector; sym a : ; sym a :: b

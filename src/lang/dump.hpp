// S-expression dump of the AST, for the hidden --dump-ast flag and for tests that pin parse trees:
// `-1^2` is (neg (^ 1 2)) and `2i` is (* 2 i).
#pragma once

#include <string>

#include "lang/ast.hpp"

namespace qc::lang {

// NumberLit: its text; Name: the name; (neg x) (plus x) (sqrt x) (deg x); (+ a b) (- a b) (* a b)
// (/ a b) (^ a b) (× a b), implicit multiplication too; (call f a b); (tuple a b); (bracket a b).
std::string dump(const Expr& expr);
// An expression statement dumps as its expression; (= x e); (def f (x y) e); (:help rot);
// (error "message") with '"' and '\' escaped by '\'.
std::string dump(const Stmt& stmt);

}  // namespace qc::lang

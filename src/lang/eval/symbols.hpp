// Symbols in the language: the `sym` statement's values, :assume, and the library of built-ins
// that work on symbolic values (subs, expand, factor, coeff, assume). The symbolic numbers
// themselves are number::Number's third kind (src/number/symbolic.hpp).
#pragma once

#include <string>

#include "lang/eval/session.hpp"

namespace qc::lang {

// The value `sym NAME : kind` binds: a scalar symbol NAME (kind empty or "scalar"), the vector
// (NAME₁, NAME₂, NAME₃), the quaternion (NAME₀, (NAME₁, NAME₂, NAME₃)) or the dual quaternion
// with the dual part NAMEε₀ … NAMEε₃. An unknown kind throws TypeError.
Value symbol_value(Session& session, const std::string& name, const std::string& kind);

// Declares NAME in the session: binds its value, lists it among the symbols (:vars).
void declare_symbol(Session& session, const std::string& name, const std::string& kind);
// A name bound by an assignment or a definition is no longer a symbol.
void forget_symbol(Session& session, const std::string& name);

// ‖x‖² = 1 for a vector, quaternion (or a dual quaternion's real part) of declared symbols:
// added to the reduction and to the session's list. Throws number::NumberError when it cannot.
void assume_unit(Session& session, const Value& x);

}  // namespace qc::lang

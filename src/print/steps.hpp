// Printers of a statement's trace (lang/eval/trace.hpp): its worked steps and its operation counts,
// in the four formats. Text (unicode, ascii): one numbered line a step, "  3. ⟨v, u⟩ = 1/2", a user
// function's body indented under its call. LaTeX: the whole derivation of a statement as one
// aligned block, one row a step. JSON: a "steps" array of {"formula", "value"} ("value" is the
// value's own object; "depth" is added inside a user function) and a "cost" object
// {"mul", "add", "div", "sqrt", "trig"}. A step's value prints in the session's style.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/eval/trace.hpp"
#include "print/value.hpp"

namespace qc::print {

// A formula in a flavour: its marks (trace.hpp) removed, spelt in ASCII, or typeset as LaTeX.
std::string format_formula(std::string_view formula, Flavour flavour);

// The steps as text lines (unicode or ascii; a value of several lines keeps its rows aligned),
// and a last line "… N more steps not shown" past StatementTrace::k_max_steps.
std::string format_steps_text(const lang::StatementTrace& trace, const Style& style);
// \begin{aligned} … \end{aligned}, no newline.
std::string format_steps_latex(const lang::StatementTrace& trace, const Style& style);
// [{"formula": …, "value": {…}}, …], followed by , "steps_omitted": N when steps were left out.
std::string format_steps_json(const lang::StatementTrace& trace, const Style& style);

// "12 more steps not shown", for a statement past StatementTrace::k_max_steps.
std::string omitted_text(std::size_t omitted);

// "cost: 16 mul, 12 add" (\text{…} in LaTeX), no newline.
std::string format_cost_text(const algebra::OpCounts& counts, Flavour flavour);
// {"mul": 16, "add": 12, "div": 0, "sqrt": 0, "trig": 0}
std::string format_cost_json(const algebra::OpCounts& counts);

}  // namespace qc::print

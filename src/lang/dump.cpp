// Writes the S-expression form of the AST into one string; recursion depth is the tree's height,
// which the parser bounds.
#include "lang/dump.hpp"

#include <algorithm>

namespace qc::lang {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// clang 14 does not deduce aggregate template arguments (C++20 P1816) yet.
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void write(std::string& out, const Expr& expr);

void write_list(std::string& out, std::string_view head, const std::vector<ExprPtr>& items) {
  out += '(';
  out += head;
  for (const ExprPtr& item : items) {
    out += ' ';
    write(out, *item);
  }
  out += ')';
}

void write(std::string& out, const Expr& expr) {
  std::visit(Overloaded{
                 [&](const NumberLit& n) { out += n.text; },
                 [&](const StringLit& t) { out += '"' + t.text + '"'; },
                 [&](const Name& n) { out += n.name; },
                 [&](const Unary& u) {
                   out += '(';
                   out += name(u.op);
                   out += ' ';
                   write(out, *u.operand);
                   out += ')';
                 },
                 [&](const Binary& b) {
                   out += '(';
                   out += name(b.op);
                   out += ' ';
                   write(out, *b.lhs);
                   out += ' ';
                   write(out, *b.rhs);
                   out += ')';
                 },
                 [&](const Call& c) {
                   out += "(call " + c.callee;
                   for (std::size_t i = 0; i < c.args.size(); ++i) {
                     out += ' ';
                     const bool bound = std::find(c.bound.begin(), c.bound.end(), i) != c.bound.end();
                     if (!bound) {
                       write(out, *c.args[i]);
                       continue;
                     }
                     out += "(= ";  // name = value
                     write(out, *c.args[i]);
                     out += ' ';
                     write(out, *c.args[++i]);
                     out += ')';
                   }
                   out += ')';
                 },
                 [&](const Member& m) {
                   out += "(. ";
                   write(out, *m.object);
                   out += ' ';
                   out += m.name;
                   out += ')';
                 },
                 [&](const Tuple& t) { write_list(out, "tuple", t.items); },
                 [&](const Bracket& b) { write_list(out, "bracket", b.items); },
             },
             expr.node);
}

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string dump(const Expr& expr) {
  std::string out;
  write(out, expr);
  return out;
}

std::string dump(const Stmt& stmt) {
  return std::visit(Overloaded{
                        [](const ExprStmt& s) { return dump(*s.expr); },
                        [](const Assign& s) { return "(= " + s.name + ' ' + dump(*s.value) + ')'; },
                        [](const FunctionDef& s) {
                          std::string params;
                          for (const std::string& p : s.params) params += (params.empty() ? "" : " ") + p;
                          return "(def " + s.name + " (" + params + ") " + dump(*s.body) + ')';
                        },
                        [](const Command& s) {
                          std::string out = "(:" + s.name;
                          for (const std::string& a : s.args) out += ' ' + a;
                          return out + ')';
                        },
                        [](const SymDecl& s) {
                          std::string out = "(sym";
                          for (const std::string& n : s.names) out += ' ' + n;
                          if (!s.kind.empty()) out += " : " + s.kind;
                          return out + ')';
                        },
                        [](const Invalid& s) { return "(error " + quoted(s.diagnostic.message) + ')'; },
                    },
                    stmt.node);
}

}  // namespace qc::lang

// Names of the AST's operators, shared by the dump and anyone who reports an operator by kind.
#include "lang/ast.hpp"

namespace qc::lang {

std::string_view name(UnaryOp op) {
  switch (op) {
    case UnaryOp::neg: return "neg";
    case UnaryOp::plus: return "plus";
    case UnaryOp::sqrt: return "sqrt";
    case UnaryOp::cube_root: return "cbrt";
    case UnaryOp::fourth_root: return "root4";
    case UnaryOp::degree: return "deg";
  }
  return "?";
}

std::string_view name(BinaryOp op) {
  switch (op) {
    case BinaryOp::add: return "+";
    case BinaryOp::sub: return "-";
    case BinaryOp::mul: return "*";
    case BinaryOp::div: return "/";
    case BinaryOp::pow: return "^";
    case BinaryOp::cross: return "×";
    case BinaryOp::eq: return "==";
    case BinaryOp::ne: return "!=";
    case BinaryOp::same_rotation: return "~=";
  }
  return "?";
}

}  // namespace qc::lang

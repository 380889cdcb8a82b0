// Parameter expressions: a numeric field may be "$NAME" or an arithmetic
// expression of named parameters, e.g. "-$l_tf" or "$x_pivot + $b_wm":
//   expr  := term (('+' | '-') term)*
//   term  := unary (('*' | '/') unary)*
//   unary := ('-' | '+') unary | primary
//   primary := NUMBER | '$' NAME | '(' expr ')'       NAME = [A-Za-z_][A-Za-z0-9_]*
// Derived geometry then follows its parameters when a sweep or --set changes them.
#pragma once

#include <string>
#include <vector>

#include <hydronet/base/parameter.hpp>

namespace hydronet {

struct ExpressionValue {
  bool ok = false;
  double value = 0;
  std::string error;                   // syntax error (empty when only names are undefined)
  std::vector<std::string> undefined;  // referenced names the table does not define
};

ExpressionValue evaluate_expression(const std::string& text, const ParameterTable& table);

}  // namespace hydronet

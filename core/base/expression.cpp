#include <hydronet/base/expression.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace hydronet {

namespace {

class Parser {
 public:
  Parser(const std::string& text, const ParameterTable& table, ExpressionValue& out)
      : t_(text), table_(table), out_(out) {}

  double parse() {
    const double v = expr();
    skip();
    if (out_.error.empty() && i_ != t_.size()) fail("unexpected '" + t_.substr(i_, 1) + "'");
    return v;
  }

 private:
  void skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void fail(const std::string& why) {
    if (out_.error.empty()) out_.error = why + " at character " + std::to_string(i_ + 1);
  }
  double expr() {
    double v = term();
    while (out_.error.empty()) {
      if (eat('+'))
        v += term();
      else if (eat('-'))
        v -= term();
      else
        break;
    }
    return v;
  }
  double term() {
    double v = unary();
    while (out_.error.empty()) {
      if (eat('*'))
        v *= unary();
      else if (eat('/'))
        v /= unary();
      else
        break;
    }
    return v;
  }
  double unary() {
    // Signs nest too ("- - - $a"): iterate, keeping the parity.
    bool negative = false;
    while (true) {
      if (eat('-'))
        negative = !negative;
      else if (!eat('+'))
        break;
    }
    const double v = primary();
    return negative ? -v : v;
  }
  double primary() {
    skip();
    if (i_ >= t_.size()) {
      fail("a number, $NAME or '(' expected");
      return 0;
    }
    if (eat('(')) {
      if (++depth_ > kMaxDepth) {
        fail("parentheses nested more than " + std::to_string(kMaxDepth) + " deep");
        return 0;
      }
      const double v = expr();
      --depth_;
      if (!eat(')')) fail("')' expected");
      return v;
    }
    if (t_[i_] == '$') {
      ++i_;
      const std::size_t start = i_;
      if (i_ < t_.size() && (std::isalpha(static_cast<unsigned char>(t_[i_])) || t_[i_] == '_'))
        while (i_ < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[i_])) || t_[i_] == '_')) ++i_;
      const std::string name = t_.substr(start, i_ - start);
      if (name.empty()) {
        fail("a parameter name expected after '$'");
        return 0;
      }
      const auto p = table_.find(name);
      if (p == table_.end()) {
        if (std::find(out_.undefined.begin(), out_.undefined.end(), name) == out_.undefined.end())
          out_.undefined.push_back(name);
        return 0;
      }
      return p->second.value;
    }
    const char* begin = t_.c_str() + i_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) {
      fail("a number, $NAME or '(' expected");
      return 0;
    }
    i_ += static_cast<std::size_t>(end - begin);
    return v;
  }

  const std::string& t_;
  const ParameterTable& table_;
  ExpressionValue& out_;
  std::size_t i_ = 0;
  int depth_ = 0;
  static constexpr int kMaxDepth = 64;
};

}  // namespace

ExpressionValue evaluate_expression(const std::string& text, const ParameterTable& table) {
  ExpressionValue out;
  Parser p(text, table, out);
  out.value = p.parse();
  out.ok = out.error.empty() && out.undefined.empty() && std::isfinite(out.value);
  if (out.error.empty() && out.undefined.empty() && !std::isfinite(out.value))
    out.error = "the value is not finite";
  return out;
}

}  // namespace hydronet

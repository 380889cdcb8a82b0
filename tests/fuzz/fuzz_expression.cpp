// The parameter expression parser ("$a * (2 + $b)") over a small table. It
// answers, never throws: ok with a finite value, or not ok with a syntax error
// or the undefined names.
#include <cmath>

#include <hydronet/base/expression.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  static const ParameterTable table = [] {
    ParameterTable t;
    t["a"].value = 2.5;
    t["b"].value = -4;
    t["x_pivot"].value = 1e-3;
    t["zero"].value = 0;
    return t;
  }();
  return fuzz::run([&] {
    const ExpressionValue v = evaluate_expression(fuzz::text(data, size), table);
    if (v.ok && (!v.error.empty() || !v.undefined.empty() || !std::isfinite(v.value)))
      fuzz::finding("expression", "ok with an error, undefined names or a value that is not finite");
    if (!v.ok && v.error.empty() && v.undefined.empty())
      fuzz::finding("expression", "refused without a reason");
  });
}

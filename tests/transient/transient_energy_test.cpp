// Oracle: energy balance of a transient. For the RLC network driven by a flow
// pulse, the work the source does, W = int q_src p_n1 dt, equals the energy
// stored at the end, sum C p^2 / 2 + sum L q^2 / 2, plus the energy the valves
// dissipated, int sum (p_a - p_b)^2 / R dt. Every term is computed from the
// transient's outputs (Simpson's rule on a 2 us grid whose nodes include the
// pulse's corners); the balance must close to 1e-6 of W.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <hydronet/analysis/transient.hpp>

#include "support/test_support.hpp"
#include "transient/rlc_network.hpp"

namespace hydronet {
namespace {

// Simpson's rule over samples at spacing h (an even number of intervals).
double simpson(const std::vector<double>& f, double h) {
  double s = f.front() + f.back();
  for (std::size_t k = 1; k + 1 < f.size(); ++k) s += (k % 2 ? 4.0 : 2.0) * f[k];
  return s * h / 3.0;
}

TEST(TransientEnergy, SourceWorkEqualsStoredPlusDissipated) {
  const std::vector<test::Element> elements = test::rlc_elements();
  const double q = 1e-4, t_end = 0.02, dt = 2e-6;
  const Network net = test::build_text(test::rlc_netlist(elements, q));
  TransientInputs in;
  const Waveform pulse = Waveform::parse("pulse:t0=1e-3,rise=1e-3,width=5e-3,fall=2e-3");
  in.sources.emplace_back("src", pulse);
  TransientOptions opt;
  opt.t_end = t_end;
  opt.dt_output = dt;
  opt.rtol = 1e-11;
  opt.max_order = 5;
  for (const auto& info : transient_outputs(net)) opt.outputs.push_back(info.name);  // flows too
  const TransientResult r = transient(net, in, opt);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(r.time.size() % 2, 1u);  // Simpson needs an even number of intervals
  std::map<std::string, const std::vector<double>*> out;
  for (std::size_t i = 0; i < r.names.size(); ++i) out[r.names[i]] = &r.values[i];
  const std::vector<double> zero(r.time.size(), 0.0);
  auto pressure = [&](const std::string& node) -> const std::vector<double>& {
    if (node == "0") return zero;
    auto it = out.find("pressure." + node);
    EXPECT_NE(it, out.end()) << node;
    return it == out.end() ? zero : *it->second;
  };

  std::vector<double> input(r.time.size()), loss(r.time.size(), 0.0);
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    double rate = 0;
    input[k] = q * pulse.value(r.time[k], &rate) * pressure("n1")[k];
  }
  double stored = 0;
  const std::size_t last = r.time.size() - 1;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const test::Element& e = elements[i];
    if (e.kind == 'R') {
      const auto &pa = pressure(e.a), &pb = pressure(e.b);
      for (std::size_t k = 0; k < r.time.size(); ++k) loss[k] += (pa[k] - pb[k]) * (pa[k] - pb[k]) / e.value;
    } else if (e.kind == 'C') {
      stored += 0.5 * e.value * pressure(e.a)[last] * pressure(e.a)[last];
    } else {
      const std::string flow = "flow." + test::element_name(elements, i) + ".q";
      ASSERT_TRUE(out.count(flow)) << flow;
      stored += 0.5 * e.value * (*out[flow])[last] * (*out[flow])[last];
    }
  }
  const double work = simpson(input, dt), dissipated = simpson(loss, dt);
  EXPECT_GT(work, 0);
  EXPECT_GT(stored, 1e-3 * work);  // the end is not the trivial all-dissipated state
  EXPECT_GT(dissipated, 1e-3 * work);
  EXPECT_NEAR(work, stored + dissipated, 1e-6 * work)
      << "work " << work << " J, stored " << stored << " J, dissipated " << dissipated << " J";
}

}  // namespace
}  // namespace hydronet

// Oracle: ngspice's .tran on the electrical analogue of a linear lumped network
// (pressure = voltage, flow = current; Valve = R, Inertance = L, Volume =
// capacitor to ground, FlowSource = current source; tank = node 0), driven by
// a trapezoidal flow pulse. ngspice runs at tight tolerances with a 1 us
// maximum step and linearises onto a 10 us grid; hydronet's transient (IDA)
// must agree with it to 1e-6 of the peak pressure at every sample.
//
// ngspice is a required tool (tools/setup.sh installs it): without it this
// test fails, it does not skip.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <hydronet/analysis/transient.hpp>

#include "support/test_support.hpp"
#include "transient/rlc_network.hpp"

namespace hydronet {
namespace {

TEST(TransientNgspice, PulseIntoRlcNetworkAgreesWithNgspiceTran) {
  const std::vector<test::Element> elements = test::rlc_elements();
  const double q = 1e-4;                                                  // m^3 s^-1
  const double td = 1e-3, tr = 1e-3, tf = 2e-3, pw = 5e-3, t_end = 0.05;  // s
  std::ostringstream deck;
  deck << "hydronet transient oracle\n";
  for (std::size_t i = 0; i < elements.size(); ++i)
    deck << test::element_name(elements, i) << " " << elements[i].a << " " << elements[i].b << " "
         << test::num(elements[i].value) << "\n";
  const std::string dir = test::fresh_dir("transient_ngspice");
  const std::string data = dir + "/tran.txt";
  // PULSE(V1 V2 TD TR TF PW PER): current from node 0 through the source into n1.
  deck << "I1 0 n1 PULSE(0 " << test::num(q) << " " << td << " " << tr << " " << tf << " " << pw << " 1)\n"
       << ".options reltol=1e-9 abstol=1e-14 vntol=1e-6 trtol=1\n"
       << ".control\nset numdgt=15\ntran 1e-5 " << t_end << " 0 1e-6\nlinearize v(n1) v(n3) v(n5) v(n7)\n"
       << "wrdata " << data << " v(n1) v(n3) v(n5) v(n7)\nquit\n.endc\n.end\n";
  const std::string deck_path = test::write_temp("transient_ngspice/tran.cir", deck.str());
  const std::string cmd = "ngspice -b '" + deck_path + "' >'" + dir + "/log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "ngspice failed (required tool): " << test::slurp(dir + "/log");

  // ngspice: rows t v(n1) t v(n3) ... on the 10 us grid.
  std::vector<double> st;
  std::vector<std::vector<double>> sv(4);
  {
    std::ifstream in(data);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ss(line);
      std::vector<double> cols;
      double x;
      while (ss >> x) cols.push_back(x);
      if (cols.size() != 8) continue;
      st.push_back(cols[0]);
      for (int i = 0; i < 4; ++i)
        sv[static_cast<std::size_t>(i)].push_back(cols[static_cast<std::size_t>(2 * i + 1)]);
    }
  }
  ASSERT_GT(st.size(), 1000u);

  const Network net = test::build_text(test::rlc_netlist(elements, q));
  TransientInputs in;
  in.sources.emplace_back("src", Waveform::parse("pulse:t0=1e-3,rise=1e-3,width=5e-3,fall=2e-3"));
  TransientOptions opt;
  opt.model = "linear";  // the frequency domain's model: what the oracle compares with
  opt.t_end = t_end;
  opt.dt_output = 1e-4;
  opt.rtol = 1e-10;
  opt.max_order = 5;
  opt.outputs = {"pressure.n1", "pressure.n3", "pressure.n5", "pressure.n7"};
  const TransientResult r = transient(net, in, opt);
  ASSERT_TRUE(r.complete) << r.failure;
  for (std::size_t o = 0; o < 4; ++o) {
    double peak = 0, err = 0;
    std::size_t j = 0;
    for (std::size_t s = 0; s < r.time.size(); ++s) {
      while (j + 1 < st.size() && st[j] < r.time[s] - 1e-12) ++j;
      ASSERT_NEAR(st[j], r.time[s], 1e-9);
      peak = std::max(peak, std::fabs(sv[o][j]));
      err = std::max(err, std::fabs(sv[o][j] - r.values[o][s]));
    }
    EXPECT_GT(peak, 1e3) << r.names[o];
    EXPECT_LE(err, 1e-6 * peak) << r.names[o] << ": peak " << peak << " Pa, largest difference " << err
                                << " Pa";
    std::printf("%s: peak %.6g Pa, largest difference from ngspice %.2e of the peak\n", r.names[o].c_str(),
                peak, err / peak);
  }
}

}  // namespace
}  // namespace hydronet

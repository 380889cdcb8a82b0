// Random-road response (core/random_response.*) against oracles written here:
//  (a) 1-DOF suspension on a white-velocity road: sigma_rel^2 = G_zdot/(8 zeta w_n)
//      (modelling notes 6 item 7), with the finite-band correction derived below;
//  (b) the quarter car: SWS and tyre-force RMS from the hand-written 2-DOF
//      transfer functions, integrated by Simpson on a fine grid;
//  (c) grid refinement: convergence flags and the truck's RMS values against a
//      much finer fixed grid integrated here;
//  (d) static tyre loads: they carry the whole weight, distributed by statics;
//  (e) a_w: the band-by-band ISO 2631 sum from heave, pitch and roll
//      acceleration PSDs computed here;
//  (f) the HIS truck against the conventional one with uncorrelated tracks.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/analysis/iso2631.hpp>
#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/system.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using cd = std::complex<double>;
constexpr double kG = 9.80665;

// Composite Simpson of F(f) df over [a, b] in u = ln f (F(f) f du), n even.
double simpson_log(const std::function<double(double)>& psd, double a, double b, int n) {
  const double lo = std::log(a), h = (std::log(b) - lo) / n;
  double acc = 0;
  for (int k = 0; k <= n; ++k) {
    const double f = std::exp(lo + k * h);
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    acc += w * psd(f) * f;
  }
  return acc * h / 3.0;
}

SystemModel load_system(const std::string& relative) {
  return System::load(source_path(relative)).build(default_registry());
}

// A road with G_d(n) = A n^-2 over 1e-5..1e4 cycle/m: white road velocity
// G_zdot = 4 pi^2 A v [m^2 s^-2/Hz] for every frequency of interest.
std::string white_velocity_table(double a) {
  char text[200];
  std::snprintf(text, sizeof text, "n_cycle_per_m,psd_m3\n1e-5,%.17g\n1e4,%.17g\n", a * 1e10, a * 1e-8);
  return write_temp("response/white_velocity.csv", text);
}

// (a) A mass m on a 'tyre' (k, c) to the road: the tyre is the suspension.
// A massless follower on a tyre of its own to the same road input moves
// exactly with the road (k_f (w - z_f) = 0), so the strut between the mass and
// the follower measures the relative displacement w - z.
TEST(RandomResponse, OneDofWhiteVelocityRoad) {
  const double m = 100.0, k = 4.0e4, zeta = 0.2;
  const double c = 2.0 * zeta * std::sqrt(k * m), wn = std::sqrt(k / m);  // c = 800, wn = 20 rad/s
  char text[1500];
  std::snprintf(text, sizeof text, R"({
    "bodies": [{"name": "mass", "kind": "wheel", "mass": %.17g, "dof": "z"},
               {"name": "follower", "kind": "wheel", "dof": "z_road"}],
    "elements": [{"name": "susp", "type": "tyre", "point": {"body": "mass"}, "road": "w", "stiffness": %.17g, "damping": %.17g},
                 {"name": "probe", "type": "tyre", "point": {"body": "follower"}, "road": "w", "stiffness": 1e5}],
    "road_inputs": [{"name": "w", "x": 0, "y": 0}],
    "struts": [{"name": "rel", "body_point": {"body": "mass"}, "axle_point": {"body": "follower"}}]})",
                m, k, c);
  const SystemModel sys = System::load(write_temp("response/one_dof.json", text)).build(default_registry());
  const double a = 2.56e-6, v = 20.0;  // G_d(n0) n0^2 of ISO class C
  const RoadInputs road(sys.vehicle, RoadSpectrum::parse("table:" + white_velocity_table(a)), v,
                        Coherence::Full);
  const double gzdot = 4.0 * M_PI * M_PI * a * v;
  RandomResponseOptions opt;
  opt.f_min_hz = 0.01;
  opt.f_max_hz = 2000.0;  // f_n = 3.18 Hz well inside
  opt.tolerance = 1e-4;
  opt.psd_outputs = {};
  const RandomResponse res = random_response(sys, road, opt);
  ASSERT_TRUE(res.converged);
  const double sigma = res.rms.at("sws.rel");
  // Closed form over 0..inf: sigma^2 = G_zdot/(8 zeta wn). The band misses
  //   above f_max: int G_zdot w^2/|D|^2 df -> G_zdot/(4 pi^2 f_max), a fraction 4 zeta f_n/(pi f_max)
  //   = 4.1e-4 of sigma^2; below f_min: G_zdot 4 pi^2 f_min^3/(3 wn^4), a fraction 3e-12.
  // So the closed form holds to 2.1e-4 in sigma; with the first-order tail removed to O((f_n/f_max)^3).
  const double closed = std::sqrt(gzdot / (8.0 * zeta * wn));
  const double tail = 4.0 * zeta * (wn / (2.0 * M_PI)) / (M_PI * opt.f_max_hz);
  const double banded = closed * std::sqrt(1.0 - tail);
  std::printf("[ 1-DOF    ] sigma_rel %.6e, closed form %.6e (%.2e), band-corrected %.6e (%.2e), %d points\n",
              sigma, closed, sigma / closed - 1, banded, sigma / banded - 1, res.grid_points);
  EXPECT_NEAR(sigma, closed, 1e-3 * closed);
  EXPECT_NEAR(sigma, banded, 2e-4 * banded);
  // The suspension force k (w - z) + c s (w - z) is m times the acceleration: dlc = sigma_F / (m g).
  EXPECT_NEAR(res.static_load.at("w"), m * kG, 1e-9 * m * kG);
  EXPECT_NEAR(res.rms.at("dlc.w") * m * kG, res.rms.at("tyre_force.w"), 1e-9 * res.rms.at("tyre_force.w"));
}

// The quarter car of netlists/vehicles/quarter_car.json, by hand:
//   m_s s^2 z_s = -P (z_s - z_u),  m_u s^2 z_u = P (z_s - z_u) + k_t (w - z_u),  P = k_s + c_s s
//   D = (m_u s^2 + k_t)(m_s s^2 + P) + P m_s s^2
//   SWS = z_u - z_s:   H = k_t m_s s^2 / D
//   tyre force k_t (w - z_u):  H = k_t (m_u s^2 (m_s s^2 + P) + P m_s s^2) / D
struct QuarterCar {
  double ms = 400, mu = 40, ks = 2.0e4, cs = 1500, kt = 2.0e5;
  cd d(cd s) const { return (mu * s * s + kt) * (ms * s * s + ks + cs * s) + (ks + cs * s) * ms * s * s; }
  cd sws(double f) const {
    const cd s(0.0, 2.0 * M_PI * f);
    return kt * ms * s * s / d(s);
  }
  cd tyre(double f) const {
    const cd s(0.0, 2.0 * M_PI * f);
    const cd p = ks + cs * s;
    return kt * (mu * s * s * (ms * s * s + p) + p * ms * s * s) / d(s);
  }
};

void check_quarter_car(const std::string& road_spec, double v) {
  SCOPED_TRACE(road_spec);
  const SystemModel sys = load_system("netlists/vehicles/quarter_car.json");
  const RoadSpectrum spec = RoadSpectrum::parse(road_spec);
  const RoadInputs road(sys.vehicle, spec, v, Coherence::Isotropic);
  const RandomResponseOptions opt;
  const RandomResponse res = random_response(sys, road, opt);
  ASSERT_TRUE(res.converged);
  const QuarterCar q;
  auto g = [&](double f) { return spec.temporal_psd(f, v); };
  // Simpson with 200000 intervals; split at the ISO band edge n = 2.83 (a jump) when inside.
  std::vector<double> edges{opt.f_min_hz, opt.f_max_hz};
  if (road_spec.rfind("iso", 0) == 0 && 2.83 * v < opt.f_max_hz)
    edges = {opt.f_min_hz, 2.83 * v, opt.f_max_hz};
  double s2 = 0, t2 = 0;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const double lo = edges[i] * (1 + 1e-12), hi = edges[i + 1] * (1 - 1e-12);
    s2 += simpson_log([&](double f) { return std::norm(q.sws(f)) * g(f); }, lo, hi, 200000);
    t2 += simpson_log([&](double f) { return std::norm(q.tyre(f)) * g(f); }, lo, hi, 200000);
  }
  const double sws = std::sqrt(s2), tyre = std::sqrt(t2), load = (q.ms + q.mu) * kG;
  std::printf(
      "[ quarter  ] %s %.0f m/s: sws %.6e vs %.6e (%.2e), tyre force %.6e vs %.6e (%.2e), %d points\n",
      road_spec.c_str(), v, res.rms.at("sws.s"), sws, res.rms.at("sws.s") / sws - 1,
      res.rms.at("tyre_force.w"), tyre, res.rms.at("tyre_force.w") / tyre - 1, res.grid_points);
  EXPECT_NEAR(res.rms.at("sws.s"), sws, 2e-3 * sws);
  EXPECT_NEAR(res.rms.at("tyre_force.w"), tyre, 2e-3 * tyre);
  EXPECT_NEAR(res.rms.at("dlc.w"), tyre / load, 2e-3 * tyre / load);
  EXPECT_EQ(res.rms.count("a_w"), 0u);  // no pitch and roll DOFs
  EXPECT_EQ(res.rms.count("roll_angle"), 0u);
}

TEST(RandomResponse, QuarterCarAgainstAnalyticTransferFunctions) {
  check_quarter_car("gravel", 20.0);
  // Class C at 10 m/s: the standard's band ends at 28.3 Hz, inside the RMS band.
  check_quarter_car("iso8608:C", 10.0);
}

// Several tyres may share one road input: the quarter car with its tyre split
// into two halves has the same road-input force, static load and DLC.
TEST(RandomResponse, TyresSharingARoadInputAreSummed) {
  std::ifstream in(source_path("netlists/vehicles/quarter_car.json"));
  nlohmann::json doc = nlohmann::json::parse(in);
  nlohmann::json split = nlohmann::json::array();
  for (nlohmann::json e : doc["elements"]) {
    if (e["type"] != "tyre") {
      split.push_back(e);
      continue;
    }
    e["stiffness"] = 1.0e5;  // k_t / 2
    e["name"] = "tyre_a";
    split.push_back(e);
    e["name"] = "tyre_b";
    split.push_back(e);
  }
  doc["elements"] = split;
  const SystemModel one = load_system("netlists/vehicles/quarter_car.json");
  const SystemModel two =
      System::load(write_temp("response/quarter_split.json", doc.dump())).build(default_registry());
  const RoadSpectrum gravel = RoadSpectrum::parse("gravel");
  const RandomResponse a = random_response(one, RoadInputs(one.vehicle, gravel, 20.0, Coherence::Full));
  const RandomResponse b = random_response(two, RoadInputs(two.vehicle, gravel, 20.0, Coherence::Full));
  ASSERT_EQ(b.static_load.size(), 1u);
  EXPECT_NEAR(b.static_load.at("w"), a.static_load.at("w"), 1e-9 * a.static_load.at("w"));
  EXPECT_NEAR(b.static_load.at("w"), 440.0 * kG, 1e-9 * 440.0 * kG);
  for (const char* key : {"tyre_force.w", "dlc.w", "sws.s"})
    EXPECT_NEAR(b.rms.at(key), a.rms.at(key), 1e-9 * a.rms.at(key)) << key;
}

// (c), (d), (e) on the conventional truck.
class RandomResponseTruck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sys_ = new SystemModel(load_system("netlists/systems/tri_axle_tucs.json"));
    road_ = new RoadInputs(sys_->vehicle, RoadSpectrum::parse("gravel"), 72.0 / 3.6, Coherence::Isotropic);
    res_ = new RandomResponse(random_response(*sys_, *road_));
    solver_ = new CoupledResponse(*sys_);
  }
  static void TearDownTestSuite() {
    delete solver_;
    delete res_;
    delete road_;
    delete sys_;
  }
  // One output PSD S = h S_w h^H at f, h from the DOF response X by `row`.
  static double psd(double f, const std::function<Eigen::RowVectorXcd(const Eigen::MatrixXcd&, cd)>& row) {
    Eigen::MatrixXcd x, sw;
    const cd s(0.0, 2.0 * M_PI * f);
    solver_->compute(s, x);
    road_->spectral_matrix(f, sw);
    const Eigen::RowVectorXcd h = row(x, s);
    return (h * sw * h.adjoint())(0, 0).real();
  }
  static SystemModel* sys_;
  static RoadInputs* road_;
  static RandomResponse* res_;
  static CoupledResponse* solver_;
};
SystemModel* RandomResponseTruck::sys_ = nullptr;
RoadInputs* RandomResponseTruck::road_ = nullptr;
RandomResponse* RandomResponseTruck::res_ = nullptr;
CoupledResponse* RandomResponseTruck::solver_ = nullptr;

TEST_F(RandomResponseTruck, GridRefinementConvergesToFineFixedGrid) {
  const RandomResponse& r = *res_;
  const RandomResponseOptions defaults;
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.last_change, 1e-3);
  EXPECT_GT(r.last_change, 0.0);
  // The grid spans the 23 ISO bands 0.5-80 Hz; refinement doubles the
  // intervals per band from points_per_band: 23 * 8 + 1, 23 * 16 + 1, ...
  const int intervals = r.grid_points - 1;
  EXPECT_EQ(intervals % (23 * defaults.points_per_band), 0) << r.grid_points;
  const int ratio = intervals / (23 * defaults.points_per_band);
  EXPECT_GE(ratio, 2);
  EXPECT_EQ(ratio & (ratio - 1), 0) << "a power of two";
  const VehicleModel& v = sys_->vehicle;
  const int roll = v.dof_index("roll"), heave = v.dof_index("heave");
  ASSERT_GE(roll, 0);
  ASSERT_GE(heave, 0);
  struct Check {
    std::string key;
    std::function<Eigen::RowVectorXcd(const Eigen::MatrixXcd&, cd)> row;
  };
  std::vector<Check> checks;
  checks.push_back(
      {"roll_angle", [roll](const Eigen::MatrixXcd& x, cd) { return Eigen::RowVectorXcd(x.row(roll)); }});
  checks.push_back({"heave_acceleration", [heave](const Eigen::MatrixXcd& x, cd s) {
                      return Eigen::RowVectorXcd(s * s * x.row(heave));
                    }});
  for (const char* name : {"fl", "rr"}) {
    const Eigen::VectorXd g = v.struts[v.strut_index(name)].g;
    checks.push_back({std::string("sws.") + name, [g](const Eigen::MatrixXcd& x, cd) {
                        return Eigen::RowVectorXcd(g.cast<cd>().transpose() * x);
                      }});
  }
  for (const VehicleTyre& t : v.tyres) {
    const std::string corner = v.road_inputs[t.road].name;
    if (corner != "fl" && corner != "ml") continue;
    checks.push_back({"tyre_force." + corner, [t](const Eigen::MatrixXcd& x, cd s) {
                        // (k + c s)(w - z): unit road input at the tyre's own road.
                        Eigen::RowVectorXcd h =
                            -(t.stiffness + t.damping * s) * (t.g.cast<cd>().transpose() * x);
                        h(t.road) += t.stiffness + t.damping * s;
                        return h;
                      }});
  }
  for (const Check& c : checks) {
    const double fine = std::sqrt(simpson_log([&](double f) { return psd(f, c.row); }, 0.5, 80.0, 20000));
    const double got = r.rms.at(c.key);
    std::printf("[ truck    ] %-20s %.6e, fine grid %.6e (%.2e), %d points\n", c.key.c_str(), got, fine,
                got / fine - 1, r.grid_points);
    EXPECT_NEAR(got, fine, 2e-3 * fine) << c.key;
  }
}

TEST_F(RandomResponseTruck, StaticTyreLoadsCarryTheWeight) {
  const RandomResponse& r = *res_;
  ASSERT_EQ(r.static_load.size(), 6u);
  double total = 0;
  for (const auto& kv : r.static_load) total += kv.second;
  const double mass = 20000.0 + 600.0 + 1100.0 + 1100.0;  // body, three axles, massless beams
  EXPECT_NEAR(total, kG * mass, 1e-9 * kG * mass);
  // Statics: the body weight splits between the front springs (x = 3.4) and the
  // bogie pivot (x = -1.3), the centred pivot shares it equally between the
  // middle and rear axles; each axle adds its own weight.
  const double front = kG * (20000.0 * 1.3 / 4.7 / 2.0 + 300.0),
               bogie = kG * (20000.0 * 3.4 / 4.7 / 4.0 + 550.0);
  for (const char* c : {"fl", "fr"}) EXPECT_NEAR(r.static_load.at(c), front, 1e-9 * front) << c;
  for (const char* c : {"ml", "mr", "rl", "rr"}) EXPECT_NEAR(r.static_load.at(c), bogie, 1e-9 * bogie) << c;
  for (const auto& kv : r.static_load)
    EXPECT_NEAR(r.rms.at("dlc." + kv.first), r.rms.at("tyre_force." + kv.first) / kv.second, 1e-12)
        << kv.first;

  const SystemModel q = load_system("netlists/vehicles/quarter_car.json");
  const RandomResponse rq =
      random_response(q, RoadInputs(q.vehicle, RoadSpectrum::parse("gravel"), 20.0, Coherence::Full));
  ASSERT_EQ(rq.static_load.size(), 1u);
  EXPECT_NEAR(rq.static_load.at("w"), kG * 440.0, 1e-9 * kG * 440.0);
}

TEST_F(RandomResponseTruck, AwIsTheBandSumOfWeightedAccelerations) {
  const VehicleModel& v = sys_->vehicle;
  const int heave = v.dof_index("heave"), pitch = v.dof_index("pitch"), roll = v.dof_index("roll");
  auto accel = [](int dof) {
    return [dof](const Eigen::MatrixXcd& x, cd s) { return Eigen::RowVectorXcd(s * s * x.row(dof)); };
  };
  const std::vector<ThirdOctaveBand> bands = third_octave_bands(0.5, 80.0);
  ASSERT_EQ(bands.size(), 23u);
  double aw2 = 0, unweighted = 0;
  for (const ThirdOctaveBand& b : bands) {
    const double sb =
        simpson_log([&](double f) { return psd(f, accel(heave)); }, b.lower_hz, b.upper_hz, 400);
    const double sp =
        simpson_log([&](double f) { return psd(f, accel(pitch)); }, b.lower_hz, b.upper_hz, 400);
    const double sr = simpson_log([&](double f) { return psd(f, accel(roll)); }, b.lower_hz, b.upper_hz, 400);
    const double wk = std::abs(iso2631_weighting(Weighting::Wk, b.centre_hz));
    const double we = std::abs(iso2631_weighting(Weighting::We, b.centre_hz));
    aw2 += wk * wk * sb + 0.4 * 0.4 * we * we * sp + 0.63 * 0.63 * we * we * sr;
    unweighted += sb;
  }
  const double aw = std::sqrt(aw2);
  const double got = res_->rms.at("a_w");
  std::printf("[ a_w      ] %.6e, band sum %.6e (%.2e); unweighted heave over the bands %.4e\n", got, aw,
              got / aw - 1, std::sqrt(unweighted));
  EXPECT_NEAR(got, aw, 5e-3 * aw);
  // The a_w bands are the ISO 0.5-80 Hz set whatever the RMS band.
  RandomResponseOptions wide;
  wide.f_min_hz = 0.2;
  wide.f_max_hz = 100.0;
  wide.psd_outputs = {};
  const RandomResponse r2 = random_response(*sys_, *road_, wide);
  EXPECT_NEAR(r2.rms.at("a_w"), aw, 5e-3 * aw);
  EXPECT_GT(r2.rms.at("heave_acceleration"), res_->rms.at("heave_acceleration"));
}

// (f) The roll-resistant HIS against the conventional truck, uncorrelated tracks.
TEST(RandomResponse, HisReducesSuspensionRollWithUncorrelatedTracks) {
  const SystemModel tucs = load_system("netlists/systems/tri_axle_tucs.json");
  const SystemModel his = load_system("netlists/systems/tri_axle_his.json");
  ASSERT_FALSE(tucs.has_network());
  ASSERT_TRUE(his.has_network());
  RandomResponseOptions opt;
  opt.psd_outputs = {};
  const RoadSpectrum gravel = RoadSpectrum::parse("gravel");
  const RandomResponse a =
      random_response(tucs, RoadInputs(tucs.vehicle, gravel, 20.0, Coherence::None), opt);
  const RandomResponse b = random_response(his, RoadInputs(his.vehicle, gravel, 20.0, Coherence::None), opt);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged);
  const double susp = b.rms.at("suspension_roll_angle") / a.rms.at("suspension_roll_angle");
  const double body = b.rms.at("roll_angle") / a.rms.at("roll_angle");
  std::printf(
      "[ HIS/TUCS ] coherence none: suspension roll %.4e / %.4e = %.3f, body roll %.4e / %.4e = %.3f\n",
      b.rms.at("suspension_roll_angle"), a.rms.at("suspension_roll_angle"), susp, b.rms.at("roll_angle"),
      a.rms.at("roll_angle"), body);
  EXPECT_LT(susp, 0.6);
  EXPECT_GT(susp, 0.1);
  EXPECT_GT(body, susp);  // the road's cross-slope reaches the body through the axles
  EXPECT_LT(body, 1.0);
  // The HIS acts on roll and warp: the wheel-station roll displacement falls too.
  EXPECT_LT(b.rms.at("wheel_station_mode_displacement.roll"),
            0.6 * a.rms.at("wheel_station_mode_displacement.roll"));
}

}  // namespace
}  // namespace hydronet::test

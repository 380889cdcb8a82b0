// Design sweeps (core/sweep.*) against oracles written here:
//  (a) variable parsing: end points, constant log ratio, the rules for bad text;
//  (b) point order: an explicit nested loop with the last variable fastest;
//  (c) every point equals a by-hand evaluation (load, set, build, random_response);
//  (d) results do not depend on --jobs, evaluation order, or sharding;
//  (e) JSON round trips and checkpoints keep every bit, NaN for failed points;
//  (f) feasible sets, eta and the best compromise on a hand-made result;
//  (g) failing points are recorded, not fatal; metric names resolve as documented.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/analysis/sweep.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string truck() { return source_path("netlists/systems/tri_axle_his.json"); }
std::string quarter() { return source_path("netlists/systems/quarter_car_strut.json"); }

std::uint64_t bits(double x) {
  std::uint64_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// Same bits, or both NaN.
::testing::AssertionResult same_value(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return ::testing::AssertionSuccess();
  if (bits(a) == bits(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << num(a) << " != " << num(b);
}

void expect_same_points(const std::vector<SweepPoint>& a, const std::vector<SweepPoint>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    ASSERT_EQ(a[i].metrics.size(), b[i].metrics.size());
    for (std::size_t k = 0; k < a[i].metrics.size(); ++k)
      EXPECT_TRUE(same_value(a[i].metrics[k], b[i].metrics[k])) << "point " << a[i].index << " metric " << k;
    EXPECT_EQ(a[i].error, b[i].error);
    EXPECT_EQ(a[i].grid_points, b[i].grid_points);
    EXPECT_EQ(a[i].converged, b[i].converged);
  }
}

// Success when f() throws an InputError for argument `field` whose what()
// contains every one of `parts` and names no command-line flag.
template <class F>
::testing::AssertionResult throws_field_error(F f, const std::string& field,
                                              const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (e.field() != field)
      return ::testing::AssertionFailure()
             << "field '" << e.field() << "', expected '" << field << "': " << what;
    if (what.find("--") != std::string::npos)
      return ::testing::AssertionFailure() << "message names a flag:\n  " << what;
    for (const auto& p : parts)
      if (what.find(p) == std::string::npos)
        return ::testing::AssertionFailure() << "message lacks '" << p << "':\n  " << what;
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no InputError";
}

// Success when f() throws an InputError whose what() contains every one of `parts`.
template <class F>
::testing::AssertionResult throws_input_error(F f, const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& p : parts)
      if (what.find(p) == std::string::npos)
        return ::testing::AssertionFailure() << "message lacks '" << p << "':\n  " << what;
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no InputError";
}

std::vector<long> all_indices(long n) {
  std::vector<long> out;
  for (long i = 0; i < n; ++i) out.push_back(i);
  return out;
}

SweepSpec spec_of(const std::string& system, const std::vector<std::string>& vary,
                  const std::vector<std::string>& metrics = {}, const std::vector<std::string>& sets = {}) {
  SweepSpec s;
  s.system = system;
  s.sets = sets;
  for (const auto& v : vary) s.variables.push_back(parse_sweep_variable(v));
  s.metrics = metrics;
  return s;
}

// ---------------------------------------------------------------- (a) parsing

// Linear and log ranges: exact end points (forced, not computed), equal steps /
// a constant ratio (b/a)^(1/(n-1)), COUNT 1, lists kept as written.
TEST(SweepParse, RangesAndLists) {
  const SweepVariable lin = parse_sweep_variable("R_T=0.1:0.7:4");
  EXPECT_EQ(lin.name, "R_T");
  EXPECT_EQ(lin.spec, "R_T=0.1:0.7:4");
  ASSERT_EQ(lin.values.size(), 4u);
  EXPECT_EQ(lin.values.front(), 0.1);
  EXPECT_EQ(lin.values.back(), 0.7);
  for (std::size_t i = 1; i < lin.values.size(); ++i)
    EXPECT_NEAR(lin.values[i] - lin.values[i - 1], 0.2, 1e-15);

  // 0.3 .. 7.1 with 9 values: exp(log a + (log b - log a)) is not b to the bit here.
  const SweepVariable lg = parse_sweep_variable("V_P=0.3:7.1:9:log");
  ASSERT_EQ(lg.values.size(), 9u);
  EXPECT_EQ(lg.values.front(), 0.3);
  EXPECT_EQ(lg.values.back(), 7.1);
  const double ratio = std::pow(7.1 / 0.3, 1.0 / 8.0);
  for (std::size_t i = 1; i < lg.values.size(); ++i)
    EXPECT_NEAR(lg.values[i] / lg.values[i - 1], ratio, 1e-13 * ratio) << i;

  // A decreasing log range is geometric too.
  const SweepVariable down = parse_sweep_variable("x=1e9:1e6:4:log");
  ASSERT_EQ(down.values.size(), 4u);
  EXPECT_EQ(down.values[0], 1e9);
  EXPECT_NEAR(down.values[1], 1e8, 1e-6);
  EXPECT_NEAR(down.values[2], 1e7, 1e-7);
  EXPECT_EQ(down.values[3], 1e6);

  EXPECT_EQ(parse_sweep_variable("R_T=5:9:1").values, std::vector<double>{5.0});
  EXPECT_EQ(parse_sweep_variable("R_T=5:9:1:log").values, std::vector<double>{5.0});
  // Repeated values would compute a point twice (and duplicate --group-by groups).
  EXPECT_THROW(parse_sweep_variable("R_T=2:2:3"), InputError);
  EXPECT_THROW(parse_sweep_variable("R_T=1,2,1"), InputError);
  // Spaces around list items are allowed; linear ranges cannot overflow.
  EXPECT_EQ(parse_sweep_variable("R_T= 1e9 , 2e9").values, (std::vector<double>{1e9, 2e9}));
  EXPECT_EQ(parse_sweep_variable("R_T=-1.7e308:1.7e308:3").values,
            (std::vector<double>{-1.7e308, 0.0, 1.7e308}));

  const SweepVariable list = parse_sweep_variable("P_W=3.5e6,2e6,-1,0.125");
  EXPECT_EQ(list.name, "P_W");
  EXPECT_EQ(list.values, (std::vector<double>{3.5e6, 2e6, -1.0, 0.125}));
  EXPECT_EQ(parse_sweep_variable("speed_kmh=72").values, std::vector<double>{72.0});
}

// Every rule for bad text: the message quotes the text and states the rule.
TEST(SweepParse, BadInputNamesTextAndRule) {
  auto parse = [](const std::string& t) { return [t] { (void)parse_sweep_variable(t); }; };
  EXPECT_TRUE(throws_field_error(parse("R_T"), "variables",
                                 {"R_T: ", "expected NAME=START:STOP:COUNT[:log] or NAME=V1,V2"}));
  EXPECT_TRUE(throws_field_error(parse("=1,2"), "variables", {"=1,2: ", "expected NAME="}));
  EXPECT_TRUE(throws_field_error(parse("R_T=1:2:0"), "variables",
                                 {"R_T=1:2:0: ", "COUNT '0'", "whole number from 1"}));
  EXPECT_TRUE(throws_field_error(parse("R_T=1:2:2.5"), "variables",
                                 {"R_T=1:2:2.5: ", "COUNT '2.5'", "whole number"}));
  EXPECT_TRUE(throws_input_error(parse("R_T=1:2:-3"), {"COUNT '-3'"}));
  EXPECT_TRUE(throws_field_error(parse("R_T=0:2:3:log"), "variables",
                                 {"R_T=0:2:3:log: ", "log range needs START > 0"}));
  EXPECT_TRUE(throws_field_error(parse("R_T=1:-2:3:log"), "variables", {"R_T=1:-2:3:log: ", "STOP > 0"}));
  EXPECT_TRUE(throws_field_error(parse("R_T=1:2:3:log:x"), "variables",
                                 {"R_T=1:2:3:log:x: ", "START:STOP:COUNT:log"}));
  EXPECT_TRUE(
      throws_field_error(parse("R_T=1:2"), "variables", {"R_T=1:2: ", "a range is START:STOP:COUNT"}));
  EXPECT_TRUE(throws_input_error(parse("R_T=1:2:3:lin"), {"fourth field must be 'log', not 'lin'"}));
  EXPECT_TRUE(throws_field_error(parse("R_T=a:2:3"), "variables",
                                 {"R_T=a:2:3: ", "'a' is not a number or a quantity such as \"35 bar\""}));
  EXPECT_TRUE(throws_field_error(parse("R_T=1,x,3"), "variables", {"R_T=1,x,3: ", "'x' is not a number"}));
  EXPECT_TRUE(throws_input_error(parse("R_T=1,,3"), {"'' is not a number"}));
  EXPECT_TRUE(throws_input_error(parse("R_T=1,inf"), {"'inf' is not a number"}));
}

// ---------------------------------------------------------------- (b) point order

// point_values(p) for a 3x2x4 grid is the p-th iteration of a nested loop, last variable fastest.
TEST(SweepSpecOrder, NestedLoopLastFastest) {
  const SweepSpec s = spec_of("unused.json", {"a=1,2,3", "b=10,20", "c=0.1:0.4:4"});
  ASSERT_EQ(s.num_points(), 24);
  const std::vector<double> c = s.variables[2].values;
  long p = 0;
  for (double a : {1.0, 2.0, 3.0})
    for (double b : {10.0, 20.0})
      for (double cc : c) {
        EXPECT_EQ(s.point_values(p), (std::vector<double>{a, b, cc})) << "point " << p;
        ++p;
      }
  EXPECT_EQ(p, 24);
  // No variables: one point, the system as given.
  EXPECT_EQ(spec_of("unused.json", {}).num_points(), 1);
  EXPECT_TRUE(spec_of("unused.json", {}).point_values(0).empty());
}

// ---------------------------------------------------------------- (c) one point = one evaluation

// Each point of a 2x2 truck grid (R_T x speed, R_B fixed by a set) is bit-identical
// to loading the system, setting the values by hand, building and random_response().
TEST(SweepEvaluate, PointEqualsIndependentEvaluation) {
  const std::vector<std::string> keys = {"roll_angle", "a_w", "dlc.fl"};
  const SweepEvaluator ev(spec_of(truck(), {"R_T=0.8e9,2e9", "speed_kmh=50,90"}, keys, {"R_B=5e9"}),
                          default_registry());
  ASSERT_EQ(ev.num_points(), 4);
  ASSERT_EQ(ev.metrics().size(), 3u);
  for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_EQ(ev.metrics()[k].key, keys[k]);
  const double rt[] = {0.8e9, 2e9}, speed[] = {50.0, 90.0};
  for (long p = 0; p < 4; ++p) {
    const SweepPoint got = ev.evaluate(p);
    ASSERT_TRUE(got.ok()) << got.error;
    EXPECT_EQ(got.index, p);

    System sys = System::load(truck());
    sys.set("R_B", 5e9);
    sys.set("R_T", rt[p / 2]);
    SystemBuildOptions bo;
    bo.skip_lumped_network = true;
    const SystemModel m = sys.build(default_registry(), bo);
    const RoadInputs road(m.vehicle, RoadSpectrum::parse("gravel"), speed[p % 2] / 3.6, Coherence::Isotropic);
    const RandomResponse r = random_response(m, road);
    ASSERT_EQ(got.metrics.size(), keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k)
      EXPECT_EQ(bits(got.metrics[k]), bits(r.rms.at(keys[k]))) << "point " << p << " " << keys[k];
    EXPECT_EQ(got.grid_points, r.grid_points);
    EXPECT_EQ(got.converged, r.converged);
  }
  // Evaluating twice, or out of order, changes nothing.
  expect_same_points({ev.evaluate(3), ev.evaluate(0)}, {ev.evaluate(3), ev.evaluate(0)});
}

// ---------------------------------------------------------------- (d) jobs, order, budget

// jobs = 1, 2, 3 and a reversed index list give bit-identical points, sorted by
// index; on_point sees each point once; budget takes the first N of the list;
// a cancel flag already set evaluates nothing.
TEST(SweepRun, JobsAndOrderIndependent) {
  const SweepEvaluator ev(spec_of(truck(), {"R_T=1e9,2e9", "R_A=0,1e8,5e8"}, {"roll_angle", "a_w", "dlc.fl"}),
                          default_registry());
  const std::vector<long> idx = all_indices(ev.num_points());
  SweepRunOptions o1;
  int seen = 0;
  o1.on_point = [&](const SweepPoint&) { ++seen; };
  const std::vector<SweepPoint> ref = run_sweep_points(ev, idx, o1);
  EXPECT_EQ(seen, 6);
  ASSERT_EQ(ref.size(), 6u);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(ref[i].index, static_cast<long>(i));
    EXPECT_TRUE(ref[i].ok()) << ref[i].error;
  }
  for (int jobs : {2, 3}) {
    SweepRunOptions o;
    o.jobs = jobs;
    std::vector<long> order;
    o.on_point = [&](const SweepPoint& p) { order.push_back(p.index); };
    expect_same_points(run_sweep_points(ev, idx, o), ref);
    std::sort(order.begin(), order.end());
    EXPECT_EQ(order, idx) << "jobs " << jobs;
  }
  const std::vector<long> reversed(idx.rbegin(), idx.rend());
  expect_same_points(run_sweep_points(ev, reversed, SweepRunOptions{}), ref);

  SweepRunOptions ob;
  ob.jobs = 2;
  ob.budget = 2;
  const std::vector<SweepPoint> two = run_sweep_points(ev, {5, 1, 3, 0}, ob);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].index, 1);
  EXPECT_EQ(two[1].index, 5);
  expect_same_points(two, {ref[1], ref[5]});

  std::atomic<bool> cancel{true};
  SweepRunOptions oc;
  oc.cancel = &cancel;
  EXPECT_TRUE(run_sweep_points(ev, idx, oc).empty());
  ob.budget = 0;
  EXPECT_TRUE(run_sweep_points(ev, idx, ob).empty());
}

// ---------------------------------------------------------------- (d) shards

std::vector<SweepPoint> run_shard(const SweepEvaluator& ev, Shard shard) {
  std::vector<long> idx;
  for (long i = 0; i < ev.num_points(); ++i)
    if (shard.contains(i)) idx.push_back(i);
  return run_sweep_points(ev, idx, SweepRunOptions{});
}

// Shard::parse accepts exactly 0 <= I < N; contains() is p % N == I.
TEST(SweepShards, ParseAndContains) {
  const Shard s = Shard::parse("1/3");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
  std::vector<long> in;
  for (long p = 0; p < 10; ++p)
    if (s.contains(p)) in.push_back(p);
  EXPECT_EQ(in, (std::vector<long>{1, 4, 7}));
  for (const char* bad : {"3/3", "2/2", "-1/2", "0/0", "1.5/3", "a/2", "1", "1/"})
    EXPECT_TRUE(throws_field_error([&] { (void)Shard::parse(bad); }, "shard", {std::string(bad) + ": "}))
        << bad;
}

// The union of shards 0/3, 1/3, 2/3 is the single run, byte for byte in JSON,
// in any file order and after a JSON round trip of each shard; a missing, a
// duplicated, a foreign (other --set) or an incomplete shard is refused, naming the file.
TEST(SweepShards, MergeEqualsSingleRun) {
  const SweepSpec spec = spec_of(quarter(), {"R_B=1e9,2e9,4e9", "V_P=2e-4,4e-4"});
  const SweepEvaluator ev(spec, default_registry());
  const SweepResult single =
      SweepResult::from(ev, Shard{}, run_sweep_points(ev, all_indices(6), SweepRunOptions{}));
  ASSERT_EQ(single.points.size(), 6u);
  std::vector<SweepResult> shards;
  for (int i = 0; i < 3; ++i) {
    const Shard sh{i, 3};
    const SweepResult r = SweepResult::from(ev, sh, run_shard(ev, sh));
    ASSERT_EQ(r.points.size(), 2u);
    shards.push_back(
        SweepResult::from_json(json::parse(r.to_json().dump(1)), "s" + std::to_string(i) + ".json"));
  }
  const std::vector<std::string> files = {"s0.json", "s1.json", "s2.json"};
  const SweepResult merged = merge_sweep_results(shards, files);
  expect_same_points(merged.points, single.points);
  EXPECT_EQ(merged.to_json().dump(), single.to_json().dump());
  const SweepResult merged2 =
      merge_sweep_results({shards[2], shards[0], shards[1]}, {"s2.json", "s0.json", "s1.json"});
  EXPECT_EQ(merged2.to_json().dump(), single.to_json().dump());

  EXPECT_TRUE(throws_input_error(
      [&] {
        merge_sweep_results({shards[0], shards[2]}, {"s0.json", "s2.json"});
      },
      {"1/3", "missing"}));
  EXPECT_TRUE(throws_input_error(
      [&] {
        merge_sweep_results({shards[0], shards[1], shards[1]}, {"s0.json", "s1.json", "s1b.json"});
      },
      {"s1b.json", "shard 1", "s1.json"}));
  const SweepEvaluator other(spec_of(quarter(), {"R_B=1e9,2e9,4e9", "V_P=2e-4,4e-4"}, {}, {"R_V=2e9"}),
                             default_registry());
  EXPECT_NE(other.fingerprint(), ev.fingerprint());
  const SweepResult foreign = SweepResult::from(other, Shard{2, 3}, run_shard(other, Shard{2, 3}));
  EXPECT_TRUE(throws_input_error(
      [&] {
        merge_sweep_results({shards[0], shards[1], foreign}, {"s0.json", "s1.json", "other2.json"});
      },
      {"other2.json", "fingerprints differ", "s0.json"}));
  // Shards of another count.
  const SweepResult half = SweepResult::from(ev, Shard{1, 2}, run_shard(ev, Shard{1, 2}));
  EXPECT_TRUE(throws_input_error(
      [&] {
        merge_sweep_results({shards[0], half}, {"s0.json", "h1.json"});
      },
      {"h1.json", "/3"}));
  // A shard that lost a point (an unfinished run).
  std::vector<SweepResult> short_shards = shards;
  short_shards[1].points.pop_back();
  EXPECT_TRUE(throws_input_error([&] { merge_sweep_results(short_shards, files); }, {"5 of 6 points"}));
}

// The fingerprint is deterministic and covers the input files' bytes: a copy of
// the quarter car whose vehicle file differs in one description character gets another one.
TEST(SweepShards, FingerprintCoversFileContents) {
  const std::string dir = fresh_dir("sweep/fingerprint");
  for (const char* f : {"systems/quarter_car_strut.json", "vehicles/quarter_car.json",
                        "circuits/quarter_car_strut.json", "common/iso_vg32.json"}) {
    fs::create_directories((fs::path(dir) / f).parent_path());
    fs::copy_file(source_path(std::string("netlists/") + f), fs::path(dir) / f);
  }
  const std::string sys = dir + "/systems/quarter_car_strut.json";
  const std::vector<std::string> vary = {"R_B=1e9,2e9"};
  const std::string fp1 = SweepEvaluator(spec_of(sys, vary), default_registry()).fingerprint();
  EXPECT_EQ(SweepEvaluator(spec_of(sys, vary), default_registry()).fingerprint(), fp1);
  EXPECT_EQ(fp1.size(), 64u);
  // The same files under another path (another checkout) have the same fingerprint,
  // so shards run there merge; the shipped copy differs only in where it lives.
  EXPECT_EQ(SweepEvaluator(spec_of(source_path("netlists/systems/quarter_car_strut.json"), vary),
                           default_registry())
                .fingerprint(),
            fp1);
  std::string text;
  {
    std::ifstream in(dir + "/vehicles/quarter_car.json");
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const auto pos = text.find("Quarter car");
  ASSERT_NE(pos, std::string::npos);
  text[pos] = 'q';
  std::ofstream(dir + "/vehicles/quarter_car.json", std::ios::trunc) << text;
  EXPECT_NE(SweepEvaluator(spec_of(sys, vary), default_registry()).fingerprint(), fp1);
}

// ---------------------------------------------------------------- (e) JSON round trip

// from_json(to_json()) keeps every bit (log-spaced values, NaN of a failed
// point, its error text), and to_json of the copy is byte-identical; through text too.
TEST(SweepJson, RoundTripAndRejects) {
  const SweepEvaluator ev(spec_of(quarter(), {"V_P=1e-4:5e-4:3:log", "R_B=1e9,3e9"}), default_registry());
  SweepResult r = SweepResult::from(ev, Shard{}, run_sweep_points(ev, all_indices(6), SweepRunOptions{}));
  r.points[2].error = "boom: \"quoted\"\nsecond line";
  std::fill(r.points[2].metrics.begin(), r.points[2].metrics.end(), kNaN);
  r.points[2].grid_points = 0;
  r.points[2].converged = false;
  const json doc = r.to_json();
  EXPECT_TRUE(doc["points"][2]["metrics"][0].is_null());

  for (const SweepResult& back : {SweepResult::from_json(doc, "rt.json"),
                                  SweepResult::from_json(json::parse(doc.dump(1)), "rt.json")}) {
    expect_same_points(back.points, r.points);
    EXPECT_FALSE(back.points[2].ok());
    EXPECT_EQ(back.fingerprint, r.fingerprint);
    EXPECT_EQ(back.num_points, 6);
    EXPECT_EQ(back.system, quarter());
    ASSERT_EQ(back.variables.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(back.variables[k].name, r.variables[k].name);
      EXPECT_EQ(back.variables[k].spec, r.variables[k].spec);
      ASSERT_EQ(back.variables[k].values.size(), r.variables[k].values.size());
      for (std::size_t i = 0; i < r.variables[k].values.size(); ++i)
        EXPECT_EQ(bits(back.variables[k].values[i]), bits(r.variables[k].values[i]));
    }
    ASSERT_EQ(back.metrics.size(), r.metrics.size());
    for (std::size_t k = 0; k < r.metrics.size(); ++k) {
      EXPECT_EQ(back.metrics[k].key, r.metrics[k].key);
      EXPECT_EQ(back.metrics[k].unit, r.metrics[k].unit);
    }
    EXPECT_EQ(back.to_json().dump(), doc.dump());
  }

  json bad = doc;
  bad["format"] = "hydronet-sweep/2";
  EXPECT_TRUE(throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); },
                                 {"bad.json", "/format", "hydronet-sweep/1"}));
  bad = doc;
  bad["points"][1]["index"] = 6;
  EXPECT_TRUE(throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); },
                                 {"bad.json", "/points/1", "index out of range"}));
  bad = doc;
  bad["points"][1]["index"] = -1;
  EXPECT_TRUE(
      throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); }, {"/points/1", "out of range"}));
  bad = doc;
  bad["points"][4]["index"] = 1;
  EXPECT_TRUE(throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); },
                                 {"bad.json", "/points/4", "listed twice"}));
  bad = doc;
  bad["points"][0]["metrics"].erase(0);
  EXPECT_TRUE(throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); },
                                 {"bad.json", "/points/0", "expected 3"}));
  bad = doc;
  bad["num_points"] = 7;
  EXPECT_TRUE(
      throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); }, {"bad.json", "/num_points"}));
  bad = doc;
  bad["shard"] = {{"index", 1}, {"count", 2}};  // point 0 is not in shard 1/2
  EXPECT_TRUE(throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); }, {"/points/0", "shard"}));
  bad = doc;
  bad.erase("metrics");
  EXPECT_TRUE(throws_input_error([&] { SweepResult::from_json(bad, "bad.json"); }, {"bad.json", "/metrics"}));
}

// ---------------------------------------------------------------- (e) checkpoints

// Points written through SweepCheckpoint come back bit for bit; a torn last
// line (no newline) is ignored by read() and dropped when the file is reopened
// for appending; a point written twice counts once; another fingerprint or
// shard is refused, naming the file.
TEST(SweepCheckpointFile, TornLineAndResume) {
  const std::string path = fresh_dir("sweep/checkpoint") + "/run.checkpoint";
  const Shard shard{1, 2};
  SweepPoint a, b, c, d;
  a.index = 1;
  a.metrics = {0.1, 1.0 / 3.0};
  a.grid_points = 369;
  a.converged = true;
  b.index = 3;
  b.metrics = {kNaN, kNaN};
  b.error = "point failed: \"x\"";
  c.index = 5;
  c.metrics = {std::nextafter(1.0, 2.0), 1e-300};
  c.grid_points = 737;
  d.index = 7;
  d.metrics = {-2.5, 4.0};
  d.converged = true;
  {
    SweepCheckpoint ck(path, "fp-1", shard);
    ck.append(a);
    ck.append(b);
  }
  { std::ofstream(path, std::ios::app | std::ios::binary) << R"({"index": 5, "metrics": [0.5, )"; }
  expect_same_points(SweepCheckpoint::read(path, "fp-1", shard, 2), {a, b});
  {
    SweepCheckpoint ck(path, "fp-1", shard);
    ck.append(c);
    SweepPoint again = a;  // a point written twice counts once, as first written
    again.metrics = {9.0, 9.0};
    ck.append(again);
    ck.append(d);
  }
  expect_same_points(SweepCheckpoint::read(path, "fp-1", shard, 2), {a, b, c, d});
  // One header, five point lines, every line complete JSON.
  std::ifstream in(path);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_TRUE(json::accept(line)) << line;
  }
  EXPECT_EQ(lines, 6);

  EXPECT_TRUE(
      throws_input_error([&] { SweepCheckpoint::read(path, "fp-2", shard, 2); }, {path, "different sweep"}));
  EXPECT_TRUE(throws_input_error(
      [&] {
        SweepCheckpoint::read(path, "fp-1", Shard{0, 2}, 2);
      },
      {path, "shard 1/2, not 0/2"}));
  EXPECT_TRUE(
      throws_input_error([&] { SweepCheckpoint::read(path, "fp-1", shard, 3); }, {path, "expected 3"}));
  // A torn header alone: read() finds nothing, and reopening writes a fresh header.
  const std::string torn = fs::path(path).parent_path().string() + "/torn.checkpoint";
  { std::ofstream(torn, std::ios::binary) << R"({"checkpoint": "hydronet-sw)"; }
  EXPECT_TRUE(SweepCheckpoint::read(torn, "fp-1", shard, 2).empty());
  {
    SweepCheckpoint ck(torn, "fp-1", shard);
    ck.append(a);
  }
  expect_same_points(SweepCheckpoint::read(torn, "fp-1", shard, 2), {a});
}

// ---------------------------------------------------------------- (f) selection

// A hand-made result: R_T = {1e9, 2e9} x R_B = {3e9, 4.5e9, 6e9}, metrics
// (roll_angle, a_w, dlc.fl), point 4 failed:
//   p0 (1, 5, 2)   p1 (2, 2, 2)   p2 (3, 1, 2)
//   p3 (9, 0, 0)   p4 failed      p5 (8, 0, 0)
SweepResult hand_result() {
  SweepResult r;
  r.system = "hand.json";
  r.variables = {parse_sweep_variable("R_T=1e9,2e9"), parse_sweep_variable("R_B=3e9,4.5e9,6e9")};
  r.metrics = {{"roll_angle", "rad"}, {"a_w", "m s^-2"}, {"dlc.fl", "1"}};
  r.num_points = 6;
  const double m[6][3] = {{1, 5, 2}, {2, 2, 2}, {3, 1, 2}, {9, 0, 0}, {kNaN, kNaN, kNaN}, {8, 0, 0}};
  for (long p = 0; p < 6; ++p) {
    SweepPoint pt;
    pt.index = p;
    pt.metrics.assign(std::begin(m[p]), std::end(m[p]));
    pt.converged = true;
    if (p == 4) pt.error = "failed by hand";
    r.points.push_back(pt);
  }
  return r;
}

SelectionSpec selection(const std::vector<std::string>& limits, const std::string& group_by = "",
                        const std::vector<std::string>& metrics = {}) {
  SelectionSpec s;
  for (const auto& l : limits) s.limits.push_back(SweepLimit::parse(l));
  s.group_by = group_by;
  s.metrics = metrics;
  return s;
}

// Feasible sets (limits inclusive, failed points out), min/max, eta = (max-x)/(max-min)
// (1 for a constant metric) and best = argmax mean eta, ties to the lower index, all by hand.
TEST(SweepSelect, FeasibleSetEtaAndBest) {
  const SweepResult r = hand_result();
  // One group; roll_angle <= 3 keeps p0, p1, p2 (p2 on the limit).
  {
    const Selection s = select_points(r, selection({"roll_angle<=3"}));
    EXPECT_EQ(s.metrics, (std::vector<std::string>{"roll_angle", "a_w", "dlc.fl"}));
    ASSERT_EQ(s.groups.size(), 1u);
    const SelectionGroup& g = s.groups[0];
    EXPECT_FALSE(g.has_value);
    EXPECT_EQ(g.feasible, (std::vector<long>{0, 1, 2}));
    EXPECT_EQ(g.min, (std::vector<double>{1, 1, 2}));
    EXPECT_EQ(g.max, (std::vector<double>{3, 5, 2}));
    // eta: p0 (1, 0, 1) mean 2/3; p1 (1/2, 3/4, 1) mean 3/4; p2 (0, 1, 1) mean 2/3.
    ASSERT_EQ(g.eta.size(), 3u);
    EXPECT_EQ(g.eta.at(0), (std::vector<double>{1.0, 0.0, 1.0}));
    EXPECT_EQ(g.eta.at(1), (std::vector<double>{0.5, 0.75, 1.0}));
    EXPECT_EQ(g.eta.at(2), (std::vector<double>{0.0, 1.0, 1.0}));
    EXPECT_EQ(g.best, 1);
  }
  // "=" is an upper limit too; no limit at all: every evaluated point.
  EXPECT_EQ(select_points(r, selection({"roll_angle=3"})).groups[0].feasible, (std::vector<long>{0, 1, 2}));
  EXPECT_EQ(select_points(r, selection({})).groups[0].feasible, (std::vector<long>{0, 1, 2, 3, 5}));
  // Grouped by the first variable (stride 3): R_T = 2e9 has nothing feasible.
  {
    const Selection s = select_points(r, selection({"roll_angle<=3"}, "R_T"));
    ASSERT_EQ(s.groups.size(), 2u);
    EXPECT_TRUE(s.groups[0].has_value);
    EXPECT_EQ(s.groups[0].value, 1e9);
    EXPECT_EQ(s.groups[0].feasible, (std::vector<long>{0, 1, 2}));
    EXPECT_EQ(s.groups[0].best, 1);
    EXPECT_EQ(s.groups[1].value, 2e9);
    EXPECT_TRUE(s.groups[1].feasible.empty());
    EXPECT_EQ(s.groups[1].best, -1);
    EXPECT_TRUE(s.groups[1].eta.empty());
  }
  // Grouped by the last variable, roll_angle <= 8: {0}, {1}, {2, 5}.
  // R_B = 6e9: min (3, 0, 0), max (8, 1, 2): eta p2 (1, 0, 0) mean 1/3, p5 (0, 1, 1) mean 2/3.
  {
    const Selection s = select_points(r, selection({"roll_angle<=8"}, "R_B"));
    ASSERT_EQ(s.groups.size(), 3u);
    EXPECT_EQ(s.groups[0].value, 3e9);
    EXPECT_EQ(s.groups[0].feasible, std::vector<long>{0});
    EXPECT_EQ(s.groups[0].best, 0);
    EXPECT_EQ(s.groups[0].eta.at(0), (std::vector<double>{1.0, 1.0, 1.0}));  // max = min
    EXPECT_EQ(s.groups[1].feasible, std::vector<long>{1});
    EXPECT_EQ(s.groups[1].best, 1);
    EXPECT_EQ(s.groups[2].value, 6e9);
    EXPECT_EQ(s.groups[2].feasible, (std::vector<long>{2, 5}));
    EXPECT_EQ(s.groups[2].min, (std::vector<double>{3, 0, 0}));
    EXPECT_EQ(s.groups[2].max, (std::vector<double>{8, 1, 2}));
    EXPECT_EQ(s.groups[2].eta.at(2), (std::vector<double>{1.0, 0.0, 0.0}));
    EXPECT_EQ(s.groups[2].eta.at(5), (std::vector<double>{0.0, 1.0, 1.0}));
    EXPECT_EQ(s.groups[2].best, 5);
    // Only roll_angle and a_w normalised: p2 (1, 0), p5 (0, 1): a tie, the lower index wins.
    const Selection t = select_points(r, selection({"roll_angle<=8"}, "R_B", {"roll_angle", "a_w"}));
    EXPECT_EQ(t.metrics, (std::vector<std::string>{"roll_angle", "a_w"}));
    EXPECT_EQ(t.groups[2].eta.at(5), (std::vector<double>{0.0, 1.0}));
    EXPECT_EQ(t.groups[2].best, 2);
    // Two limits: also a_w <= 0.5 leaves only p5 in R_B = 6e9, none elsewhere.
    const Selection u = select_points(r, selection({"roll_angle<=8", "a_w<=0.5"}, "R_B"));
    EXPECT_EQ(u.groups[0].best, -1);
    EXPECT_EQ(u.groups[1].best, -1);
    EXPECT_EQ(u.groups[2].feasible, std::vector<long>{5});
    EXPECT_EQ(u.groups[2].best, 5);
  }
  EXPECT_TRUE(throws_field_error([&] { select_points(r, selection({"rol_angle<=3"})); }, "limits",
                                 {"rol_angle<=3: ", "did you mean 'roll_angle'"}));
  EXPECT_TRUE(throws_field_error([&] { select_points(r, selection({}, "R_BB")); }, "group_by",
                                 {"R_BB: ", "did you mean 'R_B'", "variables: R_T, R_B"}));
  EXPECT_TRUE(throws_field_error([&] { select_points(r, selection({}, "", {"a_ww"})); }, "selection_metrics",
                                 {"a_ww: ", "did you mean 'a_w'"}));
  EXPECT_TRUE(throws_field_error([&] { (void)SweepLimit::parse("roll_angle"); }, "limits",
                                 {"roll_angle: ", "METRIC<=VALUE"}));
  EXPECT_TRUE(throws_input_error([&] { (void)SweepLimit::parse("roll_angle<=x"); }, {"'x' is not a number"}));
  EXPECT_TRUE(throws_field_error([&] { (void)SweepLimit::parse("<=3"); }, "limits", {"<=3: "}));
  const SweepLimit l = SweepLimit::parse("a_w<=1.25e-3");
  EXPECT_EQ(l.metric, "a_w");
  EXPECT_EQ(l.upper, 1.25e-3);
}

// ---------------------------------------------------------------- (g) failures and metrics

// P_W below the precharge P_P (2 MPa) is refused by the Accumulator: that point
// carries the rule in its error and NaN metrics; the others are evaluated, also on 2 threads.
TEST(SweepFailure, FailingPointIsRecorded) {
  const SweepEvaluator ev(spec_of(truck(), {"P_W=1.5e6,3.5e6"}, {"roll_angle", "a_w"}), default_registry());
  SweepRunOptions o;
  o.jobs = 2;
  const std::vector<SweepPoint> pts = run_sweep_points(ev, {0, 1}, o);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_FALSE(pts[0].ok());
  EXPECT_NE(pts[0].error.find("working_pressure >= precharge_pressure"), std::string::npos) << pts[0].error;
  for (double x : pts[0].metrics) EXPECT_TRUE(std::isnan(x));
  EXPECT_TRUE(pts[1].ok()) << pts[1].error;
  for (double x : pts[1].metrics) EXPECT_TRUE(std::isfinite(x) && x > 0);
  // The CSV leaves the failed point's metrics empty and quotes its error.
  const std::string csv = SweepResult::from(ev, Shard{}, pts).to_csv();
  std::istringstream lines(csv);
  std::string header, row0, row1;
  std::getline(lines, header);
  std::getline(lines, row0);
  std::getline(lines, row1);
  EXPECT_EQ(header, "index,P_W,roll_angle,a_w,grid_points,converged,error");
  EXPECT_EQ(row0.rfind("0,1500000.0,,,0,0,\"", 0), 0u) << row0;
  EXPECT_EQ(row0.back(), '"');
  EXPECT_EQ(row1.rfind("1,3500000.0,", 0), 0u) << row1;
  EXPECT_EQ(row1.back(), ',');
}

std::vector<std::string> keys(const std::vector<MetricInfo>& m) {
  std::vector<std::string> out;
  for (const auto& x : m) out.push_back(x.key);
  return out;
}

// The default is Table 1 in request order; "dlc.*" a prefix; "all" everything
// once; an unknown name is an InputError with a suggestion; on the quarter car
// the default keeps what exists.
TEST(SweepMetrics, Resolution) {
  const std::vector<MetricInfo> avail = {{"roll_angle", "rad"},
                                         {"suspension_roll_angle", "rad"},
                                         {"pitch_angle", "rad"},
                                         {"heave_acceleration", "m s^-2"},
                                         {"a_w", "m s^-2"},
                                         {"sws.fl", "m"},
                                         {"sws.fr", "m"},
                                         {"dlc.fl", "1"},
                                         {"dlc.fr", "1"},
                                         {"tyre_force.fl", "N"},
                                         {"wheel_station_mode_displacement.roll", "m"}};
  EXPECT_EQ(keys(resolve_metrics(avail, {})),
            (std::vector<std::string>{"roll_angle", "suspension_roll_angle", "pitch_angle",
                                      "heave_acceleration", "a_w", "sws.fl", "sws.fr", "dlc.fl", "dlc.fr"}));
  EXPECT_EQ(keys(resolve_metrics(avail, {"dlc.*"})), (std::vector<std::string>{"dlc.fl", "dlc.fr"}));
  EXPECT_EQ(keys(resolve_metrics(avail, {"a_w", "dlc.*", "a_w", "dlc.fr"})),
            (std::vector<std::string>{"a_w", "dlc.fl", "dlc.fr"}));
  EXPECT_EQ(keys(resolve_metrics(avail, {"all"})), keys(avail));
  EXPECT_EQ(resolve_metrics(avail, {"tyre_force.fl"})[0].unit, "N");
  EXPECT_TRUE(throws_field_error([&] { resolve_metrics(avail, {"dlc.fll"}); }, "metrics",
                                 {"dlc.fll: ", "did you mean 'dlc.fl'", "dlc.*"}));
  EXPECT_TRUE(throws_field_error([&] { resolve_metrics(avail, {"a_w", "xyz.*"}); }, "metrics", {"xyz.*: "}));

  // The truck: the default equals the Table-1 keys picked out of its list by hand.
  const SweepEvaluator tr(spec_of(truck(), {}), default_registry());
  SystemBuildOptions bo;
  bo.skip_lumped_network = true;
  const std::vector<MetricInfo> truck_all =
      random_response_metrics(System::load(truck()).build(default_registry(), bo).vehicle);
  std::vector<std::string> expect;
  for (const char* k : {"roll_angle", "suspension_roll_angle", "pitch_angle", "heave_acceleration", "a_w"})
    for (const auto& m : truck_all)
      if (m.key == k) expect.push_back(k);
  for (const char* prefix : {"sws.", "dlc."})
    for (const auto& m : truck_all)
      if (m.key.rfind(prefix, 0) == 0) expect.push_back(m.key);
  EXPECT_EQ(expect.size(), 17u);
  EXPECT_EQ(keys(tr.metrics()), expect);
  // The quarter car has no roll or pitch: the default is what it has.
  EXPECT_EQ(keys(SweepEvaluator(spec_of(quarter(), {}), default_registry()).metrics()),
            (std::vector<std::string>{"heave_acceleration", "sws.s", "dlc.w"}));
  EXPECT_TRUE(
      throws_field_error([&] { SweepEvaluator(spec_of(quarter(), {}, {"roll_angle"}), default_registry()); },
                         "metrics", {"roll_angle: ", "not a metric of this system"}));
}

// Bad sweeps are refused when the evaluator is made, before any point runs.
TEST(SweepEvaluate, RejectsBadSpec) {
  auto make = [](SweepSpec s) { return [s] { SweepEvaluator ev(s, default_registry()); }; };
  EXPECT_TRUE(throws_field_error(make(spec_of(quarter(), {"R_BB=1,2"})), "variables",
                                 {"R_BB=1,2: ", "did you mean 'R_B'"}));
  EXPECT_TRUE(throws_input_error(make(spec_of(quarter(), {"R_B=1,2", "R_B=3"})), {"'R_B' is varied twice"}));
  EXPECT_TRUE(throws_field_error(make(spec_of(quarter(), {"speed_kmh=50,0"})), "variables",
                                 {"speed_kmh=50,0: ", "must be > 0"}));
  SweepSpec road = spec_of(quarter(), {});
  road.road = "iso8608:Z";
  EXPECT_THROW(SweepEvaluator(road, default_registry()), InputError);
  SweepSpec band = spec_of(quarter(), {});
  band.f_max_hz = 0.1;
  EXPECT_TRUE(throws_field_error(make(band), "band_hz", {"1e-06 <= LOW < HIGH <= 1e+09 Hz"}));
  SweepSpec slow = spec_of(quarter(), {});
  slow.speed_kmh = -5;
  EXPECT_TRUE(throws_field_error(make(slow), "speed_kmh", {"-5: the speed must be 0.1 .. 1500 km/h"}));
  slow.speed_kmh = 0.0;  // no longer "the operating point": that is no value
  EXPECT_TRUE(throws_field_error(make(slow), "speed_kmh", {"0: the speed must be 0.1 .. 1500 km/h"}));
  SweepSpec tol = spec_of(quarter(), {});
  tol.tolerance = 1;
  EXPECT_TRUE(throws_field_error(make(tol), "tolerance", {"need 0 < TOL < 1"}));
}

}  // namespace
}  // namespace hydronet::test

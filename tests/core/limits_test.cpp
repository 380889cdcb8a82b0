// Bounded work for any input (core/base/limits.hpp): inputs that would make a
// run allocate without bound, hang or wrap a counter are refused with an
// InputError naming the file, the JSON pointer (or field) and the limit.
//  * files: paths with NUL or control characters, devices, FIFOs, directories
//    and files over the size limit, through every reader (JSON, road tables);
//  * includes: a file included twice (both entries named), chains deeper than
//    the depth limit, more files than the count limit, a graph that would be
//    read 2^24 times if each include were read again;
//  * sub-circuits: an expansion larger than the byte limit is refused before
//    it is copied;
//  * systems: lumped_segments out of range, non-integral or wrapping, and the
//    dense modal problem's size; analyses that do not need the lumped network
//    do not build it.
// Large inputs are generated here into temporary directories.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/road.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/limits.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/system.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const char* kFluid = R"("fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9})";
const char* kComponents =
    R"("components": [{"name": "v", "type": "Volume", "ports": {"a": "c"}, "params": {"volume": 1e-4}}])";

// A main netlist in `dir` including `includes`, with the fluid and one component.
std::string main_netlist(const std::string& dir, const json& includes) {
  const std::string path = dir + "/main.json";
  write(path, "{\"include\": " + includes.dump() + ", " + kFluid + ", " + kComponents + "}");
  return path;
}

// ---------------------------------------------------------------- files

TEST(InputLimits, PathsWithControlCharactersAreRefused) {
  const std::string dir = fresh_dir("limits_paths");
  write(dir + "/a.json", "{}");
  // "a.json\0b": a C string would open a.json.
  const std::string nul = dir + "/a.json" + std::string(1, '\0') + "b";
  const std::string m = input_error([&] { (void)read_json_file(nul); }).what();
  EXPECT_TRUE(has(m, "/a.json\\x00b: the file path contains the control character \\x00")) << m;
  EXPECT_TRUE(
      has(input_error([&] { (void)read_json_file(dir + "/a\n.json"); }).what(), "control character \\x0a"));
  EXPECT_TRUE(has(input_error([&] { (void)Netlist::load(nul); }).what(), "control character"));
  EXPECT_NO_THROW((void)read_json_file(dir + "/a.json"));
}

TEST(InputLimits, FilesOverTheSizeLimitAreRefusedUnread) {
  const std::string dir = fresh_dir("limits_size");
  const std::string big = dir + "/big.json";
  // A sparse file: no disk space, and reading it would take 2 GiB of memory.
  const int fd = ::open(big.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(kMaxInputFileBytes + 1)), 0);
  ::close(fd);
  const std::string m = input_error([&] { (void)read_json_file(big); }).what();
  EXPECT_TRUE(has(m, "big.json: is 2147483649 bytes, more than the limit of 2147483648 bytes")) << m;
}

TEST(InputLimits, DevicesFifosAndDirectoriesAreRefusedByEveryReader) {
  const std::string dir = fresh_dir("limits_devices");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& p : {std::string("/dev/zero"), fifo}) {
    EXPECT_TRUE(has(input_error([&] { (void)read_text_file(p); }).what(), "is not a regular file")) << p;
    const InputError road = input_error([&] { (void)RoadSpectrum::parse("table:" + p); });
    EXPECT_EQ(road.field(), "road");
    EXPECT_TRUE(has(road.what(), p + ": is not a regular file")) << road.what();
  }
  EXPECT_TRUE(has(input_error([&] { (void)read_text_file(dir); }).what(), "is a directory"));
  const InputError road = input_error([&] { (void)RoadSpectrum::parse("table:" + dir); });
  EXPECT_TRUE(has(road.what(), "is a directory, not a road PSD table")) << road.what();
}

TEST(InputLimits, SystemVehicleAndNetlistFilesMustBeRegularFiles) {
  const std::string dir = fresh_dir("limits_system_files");
  const std::string vehicle = source_path("netlists/vehicles/quarter_car.json");
  write(dir + "/v.json", R"({"vehicle": "/dev/zero"})");
  EXPECT_TRUE(
      has(input_error([&] { (void)System::load(dir + "/v.json"); }).what(), "/dev/zero: is not a regular"));
  write(dir + "/n.json", R"({"vehicle": ")" + vehicle + R"(", "netlist": "/dev/zero", "attach": {}})");
  EXPECT_TRUE(
      has(input_error([&] { (void)System::load(dir + "/n.json"); }).what(), "/dev/zero: is not a regular"));
}

// ---------------------------------------------------------------- includes

// f_k includes f_{k+1} twice: 2^24 reads if every include were read again.
TEST(IncludeLimits, AFileIncludedTwiceIsReadOnceAndReportedWithBothEntries) {
  const std::string dir = fresh_dir("limits_include_twice");
  const int n = 24;
  for (int k = 0; k < n; ++k) {
    const std::string next = "f" + std::to_string(k + 1) + ".json";
    write(dir + "/f" + std::to_string(k) + ".json",
          k + 1 < n ? "{\"include\": [\"" + next + "\", \"" + next + "\"]}" : "{}");
  }
  const InputError e = input_error([&] { (void)Netlist::load(main_netlist(dir, {"f0.json"})); });
  const std::string m = e.what();
  EXPECT_EQ(e.diagnostics().size(), static_cast<std::size_t>(n - 1)) << m;
  // The second entry is the error's place; the message names the first.
  EXPECT_TRUE(has(m, dir + "/f0.json: /include/1: '" + dir + "/f1.json' is already included by " + dir +
                         "/f0.json: /include/0; include each file once"))
      << m;
  EXPECT_TRUE(has(m, "/f22.json: /include/1: '" + dir + "/f23.json' is already included by")) << m;
}

TEST(IncludeLimits, ChainsDeeperThanTheLimitAreRefused) {
  const std::string dir = fresh_dir("limits_include_depth");
  const int n = kMaxIncludeDepth + 5;
  for (int k = 0; k < n; ++k)
    write(dir + "/f" + std::to_string(k) + ".json",
          k + 1 < n ? "{\"include\": [\"f" + std::to_string(k + 1) + ".json\"]}" : "{}");
  const std::string m = input_error([&] { (void)Netlist::load(main_netlist(dir, {"f0.json"})); }).what();
  // main -> f0 -> ... -> f31 is 32 levels; f31's include would be the 33rd.
  EXPECT_TRUE(
      has(m, "/f31.json: /include/0: includes nested deeper than 32 files (the limit on include chains)"))
      << m;
  // Exactly at the limit is fine.
  write(dir + "/f" + std::to_string(kMaxIncludeDepth - 1) + ".json", "{}");
  EXPECT_NO_THROW((void)Netlist::load(main_netlist(dir, {"f0.json"})));
}

TEST(IncludeLimits, MoreFilesThanTheLimitAreRefused) {
  const std::string dir = fresh_dir("limits_include_count");
  json list = json::array();
  for (int k = 0; k <= kMaxIncludeFiles; ++k) {
    write(dir + "/f" + std::to_string(k) + ".json", "{}");
    list.push_back("f" + std::to_string(k) + ".json");
  }
  const InputError e = input_error([&] { (void)Netlist::load(main_netlist(dir, list)); });
  EXPECT_EQ(e.diagnostics().size(), 1u) << e.what();
  EXPECT_TRUE(has(e.what(),
                  "main.json: /include/1000: more than 1000 included files (the limit on a netlist's "
                  "includes)"))
      << e.what();
  list.erase(list.size() - 1);
  EXPECT_NO_THROW((void)Netlist::load(main_netlist(dir, list)));
}

TEST(IncludeLimits, ControlCharactersInAnIncludeAreRefusedAtTheEntry) {
  const std::string dir = fresh_dir("limits_include_ctrl");
  write(dir + "/lib.json", "{}");
  const std::string m = input_error([&] {
                          (void)Netlist::load(main_netlist(dir, {"lib.json", "lib.json\n"}));
                        }).what();
  EXPECT_TRUE(has(m, "main.json: /include/1: lib.json\\x0a: the file path contains the control character"))
      << m;
}

// ---------------------------------------------------------------- sub-circuits

// A sub-circuit of `count` instances of sub-circuit `type`, each on port p.
json copies_of(const std::string& type, int count) {
  json sc = {{"ports", {"p"}}, {"components", json::array()}};
  for (int i = 0; i < count; ++i)
    sc["components"].push_back({{"name", "i" + std::to_string(i)}, {"type", type}, {"ports", {{"p", "p"}}}});
  return sc;
}

// 10^9 instances (1000 x 1000 x 1000) of a sub-circuit whose component
// carries a 300 kB doc: 3 x 10^14 bytes of generated JSON, more than any
// machine's memory, refused before any of it is copied.
TEST(SubcircuitLimits, ExpansionOverTheMemoryIsRefusedBeforeCopying) {
  json big = json::parse(R"({"ports": ["p"], "components": [{"name": "v", "type": "Volume",
      "ports": {"a": "p"}, "params": {"volume": 1e-4}}]})");
  big["components"][0]["doc"] = std::string(300000, 'x');

  json doc = json::parse(std::string("{") + kFluid + "}");
  doc["subcircuits"] = {{"big", big},
                        {"k1", copies_of("big", 1000)},
                        {"k2", copies_of("k1", 1000)},
                        {"k3", copies_of("k2", 1000)}};
  doc["components"] = json::parse(R"([{"name": "top", "type": "k3", "ports": {"p": "c"}}])");
  const Netlist nl = Netlist::parse(doc.dump(), "big.json");
  const std::string m = input_error([&] { (void)nl.build(default_registry()); }).what();
  // 10^9 components at kBytesPerNetlistComponent and the text: 3 x 10^14 bytes and more.
  EXPECT_TRUE(has(m,
                  "big.json: /components/0/type: sub-circuit k3 'top': the instance expands the netlist to "
                  "1000000000 components, which would need about 30"))
      << m;
  EXPECT_TRUE(
      has(m, "GB (about " + std::to_string(kBytesPerNetlistComponent) +
                 " bytes per component, and the JSON text the instances generate); this machine has "))
      << m;
}

// One more nesting level: past the index bound, whatever the machine.
TEST(SubcircuitLimits, ExpansionPastTheIndexBoundIsRefused) {
  json doc = json::parse(std::string("{") + kFluid + "}");
  doc["subcircuits"]["s0"] = json::parse(R"({"ports": ["p"], "components": [{"name": "v", "type": "Volume",
      "ports": {"a": "p"}, "params": {"volume": 1e-4}}]})");
  for (int k = 1; k <= 10; ++k)
    doc["subcircuits"]["s" + std::to_string(k)] = copies_of("s" + std::to_string(k - 1), 10);
  doc["components"] = json::parse(R"([{"name": "top", "type": "s10", "ports": {"p": "c"}}])");
  const Netlist nl = Netlist::parse(doc.dump(), "huge.json");
  const std::string m = input_error([&] { (void)nl.build(default_registry()); }).what();
  EXPECT_TRUE(has(m,
                  "huge.json: /components/0/type: sub-circuit s10 'top': the instance expands the netlist "
                  "to more than 1000000000 components (the bound on a netlist's components"))
      << m;
}

// ---------------------------------------------------------------- systems

std::string half_car_with(const std::string& dir, const std::string& segments) {
  const std::string base = source_path("netlists/systems") + "/";
  const std::string path = dir + "/sys.json";
  write(path, R"({"vehicle": ")" + base + R"(../vehicles/half_car_roll.json", "netlist": ")" + base +
                  R"(../circuits/half_car_roll_his.json", "attach": {"strut_l": "l", "strut_r": "r"},
                  "modes": {"lumped_segments": )" +
                  segments + "}}");
  return path;
}

TEST(SystemLimits, LumpedSegmentsOutOfRangeNonIntegralOrWrappingAreRefused) {
  const std::string dir = fresh_dir("limits_segments");
  // 4294967297 = 2^32 + 1 wrapped to 1 through get<int>(); 2^31 - 1 hung.
  for (const char* bad : {"100000", "2147483647", "4294967297", "1001", "2.5", "0", "-1", "1e300", "\"4\""}) {
    const std::string path = half_car_with(dir, bad);
    const std::string m = input_error([&] { (void)System::load(path); }).what();
    EXPECT_TRUE(has(m, path + ": /modes/lumped_segments: lumped_segments = ")) << bad << ": " << m;
    EXPECT_TRUE(has(m, " must be a whole number from 1 to 1000 (the limit on lumped segments per line)"))
        << m;
  }
  EXPECT_EQ(System::load(half_car_with(dir, "1000")).build(default_registry()).lumped_segments, 1000);
  System s = System::load(half_car_with(dir, "4"));
  const InputError e = input_error([&] { s.set_lumped_segments(kMaxLumpedSegments + 1); });
  EXPECT_EQ(e.field(), "lumped_segments");
  EXPECT_TRUE(has(e.what(), "lumped_segments = 1001 must be from 1 to 1000")) << e.what();
  EXPECT_THROW(s.set_lumped_segments(0), InputError);
}

TEST(SystemLimits, TheDenseModalProblemIsBounded) {
  const std::string dir = fresh_dir("limits_modal");
  const SystemModel m = System::load(half_car_with(dir, "1000")).build(default_registry());
  const std::string msg = input_error([&] { (void)compute_modes(m); }).what();
  EXPECT_TRUE(has(msg, "sys.json: with 1000 lumped segments per line the modal problem has ")) << msg;
  EXPECT_TRUE(has(msg, " unknowns, more than the limit of 2000 (a dense eigenproblem)")) << msg;
  EXPECT_FALSE(compute_modes(System::load(half_car_with(dir, "4")).build(default_registry())).empty());
}

TEST(SystemLimits, FrequencyDomainAnalysesBuildNoLumpedNetwork) {
  const std::string dir = fresh_dir("limits_skip");
  const System s = System::load(half_car_with(dir, "1000"));
  BuildOptions lossless;
  lossless.lossless = true;
  const SystemBuildOptions o = SystemBuildOptions::frequency_domain(lossless);
  EXPECT_TRUE(o.skip_lumped_network);
  EXPECT_TRUE(o.lossless);
  const SystemModel m = s.build(default_registry(), SystemBuildOptions::frequency_domain());
  EXPECT_NE(m.network, nullptr);
  EXPECT_EQ(m.lumped_network, nullptr);
  EXPECT_NE(s.build(default_registry()).lumped_network, nullptr);  // modes: the default builds it
}

}  // namespace
}  // namespace hydronet::test

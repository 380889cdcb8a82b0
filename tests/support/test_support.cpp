#include "support/test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>

namespace hydronet::test {

std::string source_path(const std::string& relative) {
  return std::string(HYDRONET_SOURCE_DIR) + "/" + relative;
}

Network build_text(const std::string& json_text, const std::vector<std::string>& sets,
                   const BuildOptions& options) {
  nlohmann::json doc = nlohmann::json::parse(json_text);
  if (!doc.contains("fluid"))
    doc["fluid"] = {{"density", 870.0}, {"kinematic_viscosity", 3.2e-5}, {"bulk_modulus", 1.1e9}};
  Netlist nl = Netlist::parse(doc.dump(), "test.json");
  for (const auto& s : sets) nl.set_from_string(s);
  return nl.build(default_registry(), options);
}

namespace {
std::string temp_dir() {
  static const std::string dir = [] {
    std::string base =
        std::filesystem::temp_directory_path().string() + "/hydronet-tests-" + std::to_string(::getpid());
    std::filesystem::create_directories(base);
    return base;
  }();
  return dir;
}

}  // namespace

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fresh_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(write_temp(name + "/.keep", "")).parent_path();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

#ifdef HYDRONET_CLI
namespace {
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

}  // namespace

CliResult run_cli(const std::vector<std::string>& args) {
  static int counter = 0;
  const std::string base = temp_dir() + "/cli" + std::to_string(counter++);
  std::string cmd = shell_quote(HYDRONET_CLI);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " >" + shell_quote(base + ".out") + " 2>" + shell_quote(base + ".err");
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  return r;
}
#endif

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::complex<double> s_at(double freq_hz) { return {0.0, 2.0 * M_PI * freq_hz}; }

std::complex<double> port_z(const Network& net, const std::string& node, std::complex<double> s) {
  PortImpedance pi(net, {node});
  Eigen::MatrixXcd z;
  pi.compute(s, z);
  return z(0, 0);
}

::testing::AssertionResult fails_with(const std::string& json, const std::string& message) {
  try {
    build_text(json);
  } catch (const InputError& e) {
    if (std::string(e.what()).find(message) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected\n  " << message << "\ngot\n  " << e.what();
  }
  return ::testing::AssertionFailure() << "no InputError; expected\n  " << message;
}

double rel_err(std::complex<double> a, std::complex<double> b, double floor) {
  return std::abs(a - b) / std::max(std::abs(b), floor);
}

bool leftover_temporary(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p = path;
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string prefix = "." + p.filename().string() + ".hydronet-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
  return false;
}

}  // namespace hydronet::test

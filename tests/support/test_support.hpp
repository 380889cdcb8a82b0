// Helpers shared by the tests.
#pragma once

#include <gtest/gtest.h>

#include <complex>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <vector>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/network/network.hpp>

namespace hydronet::test {

// Absolute path of a file in the source tree.
std::string source_path(const std::string& relative);

// Builds a network from netlist JSON text (default registry). The text may omit
// "fluid": a standard oil (rho 870, nu 3.2e-5, beta 1.1e9) is added.
Network build_text(const std::string& json_text, const std::vector<std::string>& sets = {},
                   const BuildOptions& options = {});

#ifdef HYDRONET_CLI
// Only in the CLI test executable (tests/CMakeLists.txt): a library test that
// runs the hydronet executable does not compile; name it *_cli_test.cpp.
struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs the hydronet executable with the given arguments (each shell-quoted).
CliResult run_cli(const std::vector<std::string>& args);

// Sets (or, given nullptr, unsets) an environment variable for the test's
// hydronet runs, restored after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : ScopedEnv(name) {
    ::setenv(name, value.c_str(), 1);
  }
  ScopedEnv(const char* name, std::nullptr_t) : ScopedEnv(name) { ::unsetenv(name); }
  ~ScopedEnv() {
    if (had_)
      ::setenv(name_, old_.c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  explicit ScopedEnv(const char* name) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
  }
  const char* name_;
  std::string old_;
  bool had_ = false;
};
#endif

// Writes text to a fresh file under the test temp dir; returns its path.
std::string write_temp(const std::string& name, const std::string& text);
// A fresh, empty directory NAME under the test temp dir; returns its path.
std::string fresh_dir(const std::string& name);
// The whole contents of a file ("" when it cannot be read).
std::string slurp(const std::string& path);

// Shortest exact text of a double for netlist JSON ("%.17g").
std::string num(double v);
// s = j 2 pi f.
std::complex<double> s_at(double freq_hz);
// Z(node, node) of a one-port PortImpedance at s.
std::complex<double> port_z(const Network& net, const std::string& node, std::complex<double> s);
// Success when building `json` (build_text) throws an InputError whose what() contains `message`.
::testing::AssertionResult fails_with(const std::string& json, const std::string& message);

// The InputError that f() throws (a test failure, and a placeholder, when none is).
template <class F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("none");
}

// max |a - b| / max(|b|, floor)
double rel_err(std::complex<double> a, std::complex<double> b, double floor = 0.0);

// True when a temporary of an atomic write of `path` is left beside it
// (".NAME.hydronet-XXXXXX", core/base/json_io.cpp).
bool leftover_temporary(const std::string& path);

}  // namespace hydronet::test

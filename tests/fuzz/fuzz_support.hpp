// Shared rules of the fuzz targets (one file a reader: fuzz_<name>.cpp).
//
// Each target hands the input to a reader. An InputError is the expected answer
// to bad input; any other exception is a finding: run() prints it and aborts, so
// that libFuzzer keeps the input (and a plain build's ctest fails). Crashes,
// sanitizer reports and hangs (libFuzzer -timeout) are findings too.
//
// Readers that take a path read the bytes from a file in a per-process sandbox
// directory, <tmp>/hydronet-fuzz-<pid>/, that links the shipped folders
// (netlists/, vehicles/, circuits/, common/, examples/) so relative references
// in the seeds ("../vehicles/x.json", "../../netlists/...") resolve.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <hydronet/base/diagnostics.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace hydronet::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The sandbox directory (created on first use, removed at exit).
const std::string& sandbox();
// Writes the input to sandbox()/relative (folders created) and returns its path.
std::string write_input(const std::string& relative, const std::uint8_t* data, std::size_t size);

[[noreturn]] inline void finding(const char* kind, const char* what) {
  std::fprintf(stderr, "hydronet fuzz finding: %s: %s\n", kind, what);
  std::abort();
}

// Runs f(); returns 0 for success or an InputError, aborts on anything else.
template <class F>
int run(F&& f) {
  try {
    f();
  } catch (const InputError&) {
    // expected: the input is refused with a message
  } catch (const std::exception& e) {
    finding("exception other than InputError", e.what());
  } catch (...) {
    finding("exception", "not derived from std::exception");
  }
  return 0;
}

}  // namespace hydronet::fuzz

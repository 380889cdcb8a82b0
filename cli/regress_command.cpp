// hydronet regress FILE... [--update]: golden-result regression tests
// (docs/regression.md). Exit codes: 0 all pass, 3 a case fails, 4 every case
// passes but some inputs changed since the golden values were written
// (stale), 2 bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <hydronet/analysis/regression.hpp>
#include <hydronet/components/register.hpp>
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct RegressOptions {
  std::vector<std::string> golden_files;
  bool update = false;
};

int run(const RegressOptions& o) {
  bool any_fail = false, any_stale = false;
  for (const auto& file : o.golden_files) {
    const std::vector<CaseResult> results =
        o.update ? update_golden_file(file, default_registry()) : run_golden_file(file, default_registry());
    // Columns as wide as their longest entry: long case names do not break them.
    int wc = 4, wq = 8;
    for (const CaseResult& r : results) {
      wc = std::max(wc, static_cast<int>(escape_text(r.name).size()));
      for (const QuantityResult& q : r.quantities) wq = std::max(wq, static_cast<int>(q.quantity.size()));
    }
    std::printf("%s\n  %-*s %-10s %-7s %-*s %11s %10s  %s\n", escape_text(file).c_str(), wc, "case",
                "analysis", "status", wq, "quantity", "worst/allow", "rel. dev.", "where");
    for (const CaseResult& r : results) {
      const std::string name = escape_text(r.name);  // user text: no control characters
      const std::string& label = name;
      std::string status = !r.error.empty() ? "ERROR" : r.pass ? "pass" : "FAIL";
      if (o.update)
        status = "updated";
      else if (r.stale)
        status += "+STALE";
      any_fail = any_fail || (!r.pass && !o.update);
      any_stale = any_stale || r.stale;
      if (!r.error.empty()) {
        std::printf("  %-*s %-10s %-7s %s\n", wc, label.c_str(), r.analysis.c_str(), status.c_str(),
                    r.error.c_str());
        continue;
      }
      if (r.quantities.empty())
        std::printf("  %-*s %-10s %-7s (new expected values)\n", wc, label.c_str(), r.analysis.c_str(),
                    status.c_str());
      for (const QuantityResult& q : r.quantities) {
        const std::string mark = o.update ? "" : (q.pass ? "" : "  <-- outside tolerance");
        std::printf("  %-*s %-10s %-7s %-*s %11.3g %10.3g  %s%s\n", wc, label.c_str(), r.analysis.c_str(),
                    status.c_str(), wq, q.quantity.c_str(), q.worst_ratio, q.worst_relative, q.where.c_str(),
                    mark.c_str());
      }
      if (r.stale && !o.update)
        for (const auto& f : r.changed_inputs)
          std::printf("  %-*s %-10s %-7s input changed since the golden values were written: %s\n", wc,
                      label.c_str(), r.analysis.c_str(), status.c_str(), f.c_str());
    }
  }
  if (o.update) {
    std::printf("# expected values rewritten; the columns show how far the old values were from the new\n");
    return 0;
  }
  if (any_fail) return 3;
  if (any_stale) {
    std::printf(
        "# every value is within tolerance, but inputs changed: review and run --update on purpose\n");
    return 4;
  }
  return 0;
}

}  // namespace

void add_regress_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<RegressOptions>();
  CLI::App* cmd =
      app.add_subcommand("regress", "Re-run golden-result files and compare with their tolerances");
  cmd->add_option("FILE", o->golden_files, "Golden files (*.golden.json)")->required();
  cmd->add_flag("--update", o->update,
                "Rewrite the expected values and input hashes on purpose, showing what moved");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli

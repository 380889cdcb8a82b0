// hydronet regress FILE... [--update] [--json FILE] [--csv FILE] [--quiet]:
// golden-result regression tests (docs/regression.md). Exit codes: 0 all pass, 3 a case fails, 4 every case
// passes but some inputs changed since the golden values were written
// (stale), 2 bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/regression.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct RegressOptions {
  std::vector<std::string> golden_files;
  std::string json_out, csv_out;
  bool update = false, quiet = false;
};

std::string case_status(const CaseResult& r, bool update) {
  std::string status = !r.error.empty() ? "ERROR" : r.pass ? "pass" : "FAIL";
  if (update) return "updated";
  if (r.stale) status += "+STALE";
  return status;
}

// --json: every case of every file with its status and quantities.
nlohmann::json results_json(const std::vector<std::pair<std::string, std::vector<CaseResult>>>& files,
                            bool update) {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& [file, results] : files)
    for (const CaseResult& r : results) {
      nlohmann::json qs = nlohmann::json::array();
      for (const QuantityResult& q : r.quantities)
        qs.push_back({{"quantity", q.quantity},
                      {"worst_ratio", q.worst_ratio},
                      {"worst_relative", q.worst_relative},
                      {"where", q.where},
                      {"pass", q.pass}});
      cases.push_back({{"file", file},
                       {"case", r.name},
                       {"analysis", r.analysis},
                       {"status", case_status(r, update)},
                       {"pass", r.pass},
                       {"stale", r.stale},
                       {"changed_inputs", r.changed_inputs},
                       {"error", r.error},
                       {"quantities", qs}});
    }
  return {{"update", update}, {"cases", cases}, {"units", {{"worst_ratio", "1"}, {"worst_relative", "1"}}}};
}

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// --csv: one row per quantity (a case with none, or an error, has one row).
std::string results_csv(const std::vector<std::pair<std::string, std::vector<CaseResult>>>& files,
                        bool update) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "file,case,analysis,status,quantity,worst_ratio,worst_relative,where,pass\n";
  for (const auto& [file, results] : files)
    for (const CaseResult& r : results) {
      const std::string head = csv_field(file) + "," + csv_field(r.name) + "," + csv_field(r.analysis) + "," +
                               case_status(r, update) + ",";
      if (r.quantities.empty()) csv << head << ",,," << csv_field(r.error) << "," << (r.pass ? 1 : 0) << "\n";
      for (const QuantityResult& q : r.quantities)
        csv << head << csv_field(q.quantity) << "," << q.worst_ratio << "," << q.worst_relative << ","
            << csv_field(q.where) << "," << (q.pass ? 1 : 0) << "\n";
    }
  return csv.str();
}

int run(const RegressOptions& o) {
  const bool table = prepare_outputs({{"--json", o.json_out}, {"--csv", o.csv_out}}, o.quiet);
  bool any_fail = false, any_stale = false;
  std::vector<std::pair<std::string, std::vector<CaseResult>>> all;
  for (const auto& file : o.golden_files) {
    all.emplace_back(file, o.update ? update_golden_file(file, default_registry())
                                    : run_golden_file(file, default_registry()));
    const std::vector<CaseResult>& results = all.back().second;
    for (const CaseResult& r : results) {
      any_fail = any_fail || (!r.pass && !o.update);
      any_stale = any_stale || r.stale;
    }
    if (!table) continue;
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
      const std::string status = case_status(r, o.update);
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
  write_outputs({{o.json_out, o.json_out.empty() ? "" : dump_json(results_json(all, o.update), 1) + "\n"},
                 {o.csv_out, o.csv_out.empty() ? "" : results_csv(all, o.update)}});
  if (o.update) {
    if (table)
      std::printf("# expected values rewritten; the columns show how far the old values were from the new\n");
    return 0;
  }
  if (any_fail) return 3;
  if (any_stale) {
    if (table)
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
  add_json_option(cmd, o->json_out, "Write every case's status and quantities as JSON to FILE");
  cmd->add_option("--csv", o->csv_out, "Write one CSV row per case and quantity to FILE");
  cmd->add_flag("--quiet", o->quiet, "Do not print the table (the exit code still tells)");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli

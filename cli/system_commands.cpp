// Sub-commands on systems (a vehicle, optionally with a netlist attached):
// modes and frf.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/system.hpp>
#include "cli/cli_util.hpp"
#include "cli/commands.hpp"

namespace hydronet::cli {

using nlohmann::json;

namespace {
System load_system(const std::string& path, const std::vector<std::string>& sets, int segments) {
  System s = System::load(path);
  for (const auto& a : sets) s.set_from_string(a);
  if (segments > 0) s.set_lumped_segments(segments);
  return s;
}
}  // namespace

void Commands::add_system_commands(CLI::App& app) {
  modes_ = app.add_subcommand("modes", "Natural frequencies, damping ratios and mode shapes of a system");
  modes_->add_option("SYSTEM", system_, "System JSON file (or a vehicle file)")->required();
  modes_->add_flag("--undamped", undamped_,
                   "Undamped modes: no dampers, the network without its resistances");
  modes_->add_option("--segments", segments_, "Lumped segments per distributed line (default: the system's)")
      ->check(CLI::Range(1, 1000));
  modes_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");
  modes_->add_option("--json", json_out_, "Write the modes as JSON to FILE");
  modes_->add_flag("--quiet", quiet_, "Do not print the table");

  frf_ = app.add_subcommand("frf", "Frequency responses of named outputs to each road input");
  frf_->add_option("SYSTEM", system_, "System JSON file (or a vehicle file)")->required();
  frf_->add_option("--outputs", outputs_, "Outputs NAME1,NAME2,... (default: all)");
  frf_->add_option("--road", road_, "Road input to print (default: all)");
  add_frequency_options(frf_, freq_);
  frf_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");
  frf_->add_option("--json", json_out_, "Write results as JSON to FILE");
  frf_->add_option("--csv", csv_out_, "Write results as CSV to FILE");
  frf_->add_flag("--quiet", quiet_, "Do not print the table");

  stiffness_ = app.add_subcommand(
      "stiffness", "Added mode stiffness and damping of a system's network (body, wheel stations)");
  stiffness_->add_option("SYSTEM", system_, "System JSON file with a netlist")->required();
  stiffness_->add_option("--freq-hz", freq_.list, "Frequencies F1,F2,... [Hz] (default 1)");
  stiffness_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");
  stiffness_->add_option("--json", json_out_, "Write results as JSON to FILE");
  stiffness_->add_flag("--quiet", quiet_, "Do not print the tables");
}

int Commands::run_modes() {
  const System sys = load_system(system_, sets_, segments_);
  BuildOptions build_opts;
  build_opts.lossless = undamped_;
  const SystemModel model = sys.build(default_registry(), build_opts);
  ModeOptions opts;
  opts.undamped = undamped_;
  std::vector<Mode> modes;
  solve_all(system_, [&] { modes = compute_modes(model, opts); });
  const VehicleModel& v = model.vehicle;
  if (!quiet_) {
    std::printf("# %s modes of %s (%d vehicle DOF%s)\n", undamped_ ? "undamped" : "damped", system_.c_str(),
                v.num_dofs(),
                model.has_network() ? (", network lumped with " + std::to_string(model.lumped_segments) +
                                       " segments per distributed line")
                                          .c_str()
                                    : "");
    std::printf("%4s %12s %10s  %-18s %s\n", "#", "f [Hz]", "zeta", "dominant DOF",
                "shape (|x|, normalised)");
    for (std::size_t k = 0; k < modes.size(); ++k) {
      const Mode& m = modes[k];
      std::string shape;
      for (int j = 0; j < v.num_dofs(); ++j) {
        if (std::abs(m.shape[j]) < 0.05) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s%s %.2f", shape.empty() ? "" : ", ", v.dofs[j].c_str(),
                      std::abs(m.shape[j]));
        shape += buf;
      }
      const double zeta = std::abs(m.damping_ratio) < 5e-10 ? 0.0 : m.damping_ratio;
      std::printf("%4zu %12.4f %10.4f  %-18s %s\n", k + 1, m.frequency_hz, zeta, m.dominant_dof.c_str(),
                  shape.c_str());
    }
  }
  if (!json_out_.empty()) {
    json out;
    out["system"] = system_;
    out["undamped"] = undamped_;
    if (model.has_network()) out["lumped_segments"] = model.lumped_segments;
    out["dofs"] = v.dofs;
    json list = json::array();
    for (const Mode& m : modes) {
      json shape = json::object();
      for (int j = 0; j < v.num_dofs(); ++j) shape[v.dofs[j]] = cplx_json(m.shape[j]);
      list.push_back({{"frequency_hz", m.frequency_hz},
                      {"damping_ratio", m.damping_ratio},
                      {"eigenvalue", cplx_json(m.eigenvalue)},
                      {"dominant_dof", m.dominant_dof},
                      {"shape", shape}});
    }
    out["modes"] = list;
    write_outputs({{json_out_, out.dump() + "\n"}});
  }
  return 0;
}

int Commands::run_frf() {
  const System sys = load_system(system_, sets_, 0);
  const std::vector<double> freqs = frequencies(freq_);
  const SystemModel model = sys.build(default_registry());
  const VehicleModel& v = model.vehicle;
  const std::vector<OutputDef> all = standard_outputs(v);
  std::vector<const OutputDef*> chosen;
  if (outputs_.empty() || outputs_ == "all") {
    for (const auto& d : all) chosen.push_back(&d);
  } else {
    std::vector<std::string> names;
    for (const auto& d : all) names.push_back(d.name);
    Diagnostics diags;
    for (const auto& name : split_list(outputs_)) {
      const OutputDef* found = nullptr;
      for (const auto& d : all)
        if (d.name == name) found = &d;
      if (!found)
        diags.error("", "", "",
                    "--outputs: no output named '" + name + "'" + did_you_mean(name, names) +
                        "; outputs: " + join(names));
      else
        chosen.push_back(found);
    }
    diags.throw_if_any();
  }
  if (v.road_inputs.empty()) throw InputError(v.file + ": the vehicle has no road inputs to respond to");
  std::vector<int> roads;
  for (std::size_t r = 0; r < v.road_inputs.size(); ++r)
    if (road_.empty() || v.road_inputs[r].name == road_) roads.push_back(static_cast<int>(r));
  if (roads.empty()) {
    std::vector<std::string> names;
    for (const auto& r : v.road_inputs) names.push_back(r.name);
    throw InputError("--road: no road input named '" + road_ + "'" + did_you_mean(road_, names) +
                     "; road inputs: " + join(names));
  }
  // h[k][o] : 1 x n_road
  std::vector<std::vector<Eigen::RowVectorXcd>> h(freqs.size());
  CoupledResponse resp(model);
  Eigen::MatrixXcd x;
  solve_all(system_, [&] {
    for (std::size_t k = 0; k < freqs.size(); ++k) {
      const cplx s(0.0, 2.0 * M_PI * freqs[k]);
      resp.compute(s, x);
      for (const OutputDef* d : chosen) h[k].push_back(evaluate_output(*d, s, x));
    }
  });
  if (!quiet_) {
    std::printf("# frequency response of %s per metre of road input\n", system_.c_str());
    std::printf("%12s %-34s %-6s %16s %10s  %s\n", "f [Hz]", "output", "road", "|H|", "arg [deg]", "unit/m");
    for (std::size_t k = 0; k < freqs.size(); ++k)
      for (std::size_t o = 0; o < chosen.size(); ++o)
        for (int r : roads)
          std::printf("%12.6g %-34s %-6s %16.8e %10.4f  %s\n", freqs[k], chosen[o]->name.c_str(),
                      v.road_inputs[r].name.c_str(), std::abs(h[k][o][r]), phase_deg(h[k][o][r]),
                      chosen[o]->unit.c_str());
  }
  std::string json_text, csv_text;
  if (!json_out_.empty()) {
    json out;
    out["system"] = system_;
    out["frequencies_hz"] = freqs;
    json rn = json::array();
    for (int r : roads) rn.push_back(v.road_inputs[r].name);
    out["roads"] = rn;
    json outs = json::object();
    for (std::size_t o = 0; o < chosen.size(); ++o) {
      json resp_k = json::array();
      for (std::size_t k = 0; k < freqs.size(); ++k) {
        json row = json::array();
        for (int r : roads) row.push_back(cplx_json(h[k][o][r]));
        resp_k.push_back(row);
      }
      outs[chosen[o]->name] = {{"unit", chosen[o]->unit + " per m"}, {"response", resp_k}};
    }
    out["outputs"] = outs;
    json_text = out.dump() + "\n";
  }
  if (!csv_out_.empty()) {
    std::ostringstream csv;
    csv.precision(17);
    csv << "frequency_hz,output,road,re,im\n";
    for (std::size_t k = 0; k < freqs.size(); ++k)
      for (std::size_t o = 0; o < chosen.size(); ++o)
        for (int r : roads)
          csv << freqs[k] << ',' << chosen[o]->name << ',' << v.road_inputs[r].name << ','
              << h[k][o][r].real() << ',' << h[k][o][r].imag() << '\n';
    csv_text = csv.str();
  }
  write_outputs({{json_out_, json_text}, {csv_out_, csv_text}});
  return 0;
}

namespace {

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

void print_matrix(const char* title, const Eigen::MatrixXd& m, const std::vector<std::string>& names) {
  std::printf("  %-22s", title);
  for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %15s", names[j].c_str());
  std::printf("\n");
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::printf("  %22s", names[i].c_str());
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %15.6e", m(i, j));
    std::printf("\n");
  }
}

}  // namespace

int Commands::run_stiffness() {
  const System sys = load_system(system_, sets_, 0);
  const std::vector<double> freqs = parse_frequency_list(freq_.list.empty() ? "1" : freq_.list);
  const SystemModel model = sys.build(default_registry());
  if (!sys.netlist()) throw InputError(system_ + ": the system has no netlist: nothing adds stiffness");
  std::vector<ModeStiffnessResult> res;
  solve_all(system_, [&] { res = added_mode_stiffness(model, freqs); });
  // The same projection in the paper's lumped incompressible limit, beside its closed forms.
  BuildOptions limit_opts;
  limit_opts.rigid_fluid = true;
  const SystemModel limit = sys.build(default_registry(), limit_opts);
  std::vector<ModeStiffnessResult> lim;
  solve_all(system_, [&] { lim = added_mode_stiffness(limit, freqs); });
  std::string why;
  const std::optional<PaperClosedForm> cf = paper_closed_form(limit, *sys.netlist(), &why);

  const std::vector<std::string> body{"bounce", "pitch", "roll"}, wsn{"bounce", "pitch", "roll", "warp"};
  if (!quiet_) {
    std::printf("# added mode stiffness [N/m, N m/rad] and damping [N s/m, N m s/rad] of the network in %s\n",
                system_.c_str());
    std::printf(
        "# positive = the circuit stiffens / damps the mode (Ding et al. 2016 print these negative)\n");
    for (const auto& r : res) {
      std::printf("\nf = %g Hz\n", r.frequency_hz);
      print_matrix("body stiffness", r.body_stiffness, body);
      print_matrix("body damping", r.body_damping, body);
      if (r.has_wheel_stations) {
        print_matrix("wheel-station stiffness", r.wheel_station_stiffness, wsn);
        print_matrix("wheel-station damping", r.wheel_station_damping, wsn);
      }
    }
    std::printf(
        "\n# lumped incompressible limit (ideal lines, incompressible chambers) vs the paper's closed forms "
        "(eqs. 10-11)\n");
    if (!cf) {
      std::printf("# closed forms not available: %s\n", why.c_str());
    } else {
      std::printf("# C = %.6e m^3/Pa, sum S^ = %.6e m^2, sum S~ l = %.6e m^3\n", cf->capacity, cf->sum_s_hat,
                  cf->roll_term);
      const double kscale = cf->stiffness.cwiseAbs().maxCoeff(), cscale = cf->damping.cwiseAbs().maxCoeff();
      for (const auto& r : lim) {
        std::printf("f = %g Hz\n  %-26s %16s %16s %12s\n", r.frequency_hz, "term", "numeric", "closed form",
                    "rel. diff");
        const int ij[4][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}};
        for (const auto& e : ij)
          for (int kind = 0; kind < 2; ++kind) {
            const double num = kind == 0 ? r.body_stiffness(e[0], e[1]) : r.body_damping(e[0], e[1]);
            const double ref = kind == 0 ? cf->stiffness(e[0], e[1]) : cf->damping(e[0], e[1]);
            const double scale = kind == 0 ? kscale : cscale;
            const std::string term =
                std::string(kind == 0 ? "K " : "C ") + body[e[0]] + (e[0] == e[1] ? "" : "-" + body[e[1]]);
            // A term that vanishes in the closed form (bounce with sum S^ = 0), or
            // is so small against the largest term of its matrix that rounding
            // (~1e-16 of that term) decides its digits, is compared against the
            // largest term instead.
            const bool vanishing = std::abs(ref) < 1e-6 * scale;
            const double rel = std::abs(num - ref) / (vanishing ? scale : std::abs(ref));
            std::printf("  %-26s %16.8e %16.8e %12.3e%s\n", term.c_str(), num, ref, rel,
                        vanishing ? " (relative to the largest term)" : "");
          }
      }
    }
  }
  if (!json_out_.empty()) {
    json out;
    out["system"] = system_;
    out["frequencies_hz"] = freqs;
    out["order"] = {{"body", body}, {"wheel_station", wsn}};
    out["sign"] = "positive when the circuit stiffens or damps the mode";
    auto pack = [&](const std::vector<ModeStiffnessResult>& rs) {
      json list = json::array();
      for (const auto& r : rs) {
        json e;
        e["body"] = {{"stiffness", matrix_json(r.body_stiffness)}, {"damping", matrix_json(r.body_damping)}};
        if (r.has_wheel_stations)
          e["wheel_station"] = {{"stiffness", matrix_json(r.wheel_station_stiffness)},
                                {"damping", matrix_json(r.wheel_station_damping)}};
        list.push_back(e);
      }
      return list;
    };
    out["results"] = pack(res);
    out["incompressible_limit"] = pack(lim);
    if (cf)
      out["paper_closed_form"] = {
          {"body", {{"stiffness", matrix_json(cf->stiffness)}, {"damping", matrix_json(cf->damping)}}},
          {"capacity", cf->capacity},
          {"sum_s_hat", cf->sum_s_hat},
          {"sum_s_tilde_l", cf->roll_term}};
    write_outputs({{json_out_, out.dump() + "\n"}});
  }
  return 0;
}

}  // namespace hydronet::cli

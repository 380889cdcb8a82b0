#include <hydronet/analysis/regression.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include <Eigen/Core>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/analysis/random_response.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/sha256.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

namespace fs = std::filesystem;
using nlohmann::json;

Tolerance Tolerance::read(const json& j, const Tolerance& base, const std::string& where) {
  Tolerance t = base;
  if (j.is_null()) return t;
  if (!j.is_object()) throw InputError(where + ": a tolerance must be an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!it->is_number() || it->get<double>() < 0)
      throw InputError(where + "/" + it.key() + ": must be a number >= 0");
    const double v = it->get<double>();
    if (it.key() == "relative")
      t.relative = v;
    else if (it.key() == "absolute")
      t.absolute = v;
    else if (it.key() == "zero_floor")
      t.zero_floor = v;
    else if (it.key() == "frequency_relative")
      t.frequency_relative = v;
    else if (it.key() == "damping_absolute")
      t.damping_absolute = v;
    else
      throw InputError(where + "/" + it.key() +
                       ": unknown tolerance; allowed: relative, absolute, zero_floor, frequency_relative, "
                       "damping_absolute");
  }
  return t;
}

namespace {
double ratio(double diff, double allowed) {
  if (!std::isfinite(diff)) return std::numeric_limits<double>::infinity();
  if (diff == 0.0) return 0.0;
  return allowed > 0 ? diff / allowed : std::numeric_limits<double>::infinity();
}
}  // namespace

double deviation_ratio(double a, double b, const Tolerance& t) {
  if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
  return ratio(std::abs(a - b), t.absolute + t.relative * std::max(std::abs(b), t.zero_floor));
}

double deviation_ratio(std::complex<double> a, std::complex<double> b, const Tolerance& t) {
  if (!std::isfinite(a.real()) || !std::isfinite(a.imag()) || !std::isfinite(b.real()) ||
      !std::isfinite(b.imag()))
    return std::numeric_limits<double>::infinity();
  return ratio(std::abs(a - b), t.absolute + t.relative * std::max(std::abs(b), t.zero_floor));
}

double frequency_ratio(double a, double b, const Tolerance& t) {
  if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
  return ratio(std::abs(a - b), t.frequency_relative * std::abs(b));
}

namespace {

std::vector<std::string> string_list(const json& j, const std::string& where) {
  std::vector<std::string> out;
  if (!j.is_array()) throw InputError(where + ": expected an array of strings");
  for (const auto& x : j) {
    if (!x.is_string()) throw InputError(where + ": expected an array of strings");
    out.push_back(x.get<std::string>());
  }
  return out;
}

std::vector<double> frequency_option(const json& o, const std::string& where) {
  if (o.contains("freq_hz")) {
    std::vector<double> f;
    if (!o["freq_hz"].is_array()) throw InputError(where + "/freq_hz: expected an array of numbers");
    for (const auto& x : o["freq_hz"]) {
      if (!x.is_number() || !(x.get<double>() > 0))
        throw InputError(where + "/freq_hz: frequencies must be numbers > 0");
      f.push_back(x.get<double>());
    }
    return f;
  }
  if (o.contains("sweep_hz") && o["sweep_hz"].is_string())
    return parse_frequency_sweep(o["sweep_hz"], where + "/sweep_hz");
  throw InputError(where + ": give \"freq_hz\": [F1, ...] or \"sweep_hz\": \"START:STOP:COUNT[:log]\"");
}

template <class T>
void apply_sets(T& target, const json& o, const std::string& where) {
  if (!o.contains("set")) return;
  if (!o["set"].is_object()) throw InputError(where + "/set: expected {NAME: number}");
  for (auto it = o["set"].begin(); it != o["set"].end(); ++it) {
    if (!it->is_number()) throw InputError(where + "/set/" + it.key() + ": expected a number");
    target.set(it.key(), it->get<double>());
  }
}

json cj(std::complex<double> z) { return json::array({z.real(), z.imag()}); }
std::complex<double> jc(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

// Local maxima of |Z_00| over a sweep, refined by a parabola in (ln f, ln |Z|).
std::vector<double> peaks(const std::vector<double>& f, const std::vector<double>& mag) {
  std::vector<double> out;
  for (std::size_t k = 1; k + 1 < f.size(); ++k) {
    if (!(mag[k] > mag[k - 1] && mag[k] >= mag[k + 1])) continue;
    const double x0 = std::log(f[k - 1]), x1 = std::log(f[k]), x2 = std::log(f[k + 1]);
    const double y0 = std::log(mag[k - 1]), y1 = std::log(mag[k]), y2 = std::log(mag[k + 1]);
    const double den = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den;
    const double b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den;
    out.push_back(a < 0 ? std::exp(-b / (2 * a)) : f[k]);
  }
  return out;
}

std::vector<std::string> input_files(const json& c, const std::string& base_dir, const std::string& where) {
  const std::string input = (fs::path(base_dir) / c.at("input").get<std::string>()).string();
  const std::string analysis = c.at("analysis").get<std::string>();
  if (analysis == "impedance") return Netlist::load(input).files();
  (void)where;
  return System::load(input).files();
}

}  // namespace

json compute_case(const json& c, const std::string& base_dir, const Registry& registry,
                  const std::string& where) {
  if (!c.is_object() || !c.contains("analysis") || !c["analysis"].is_string() || !c.contains("input") ||
      !c["input"].is_string())
    throw InputError(
        where +
        ": a case needs \"analysis\" (impedance | modes | stiffness | response) and \"input\" (a file)");
  const std::string analysis = c["analysis"];
  const std::string input = (fs::path(base_dir) / c["input"].get<std::string>()).string();
  const json o = c.value("options", json::object());
  const std::string ow = where + "/options";
  json out;
  try {
    if (analysis == "impedance") {
      Netlist nl = Netlist::load(input);
      apply_sets(nl, o, ow);
      const Network net = nl.build(registry);
      if (!o.contains("ports")) throw InputError(ow + ": give \"ports\": [NODE, ...]");
      const std::vector<std::string> ports = string_list(o["ports"], ow + "/ports");
      const std::vector<double> freqs = frequency_option(o, ow);
      PortImpedance pz(net, ports);
      Eigen::MatrixXcd z;
      json imp = json::array();
      std::vector<double> mag;
      for (double f : freqs) {
        pz.compute({0.0, 2 * M_PI * f}, z);
        json m = json::array();
        for (int i = 0; i < z.rows(); ++i) {
          json row = json::array();
          for (int j = 0; j < z.cols(); ++j) row.push_back(cj(z(i, j)));
          m.push_back(row);
        }
        imp.push_back(m);
        mag.push_back(std::abs(z(0, 0)));
      }
      out = {{"frequencies_hz", freqs}, {"ports", ports}, {"impedance", imp}};
      if (o.value("peaks", false)) out["peaks_hz"] = peaks(freqs, mag);
    } else if (analysis == "modes" || analysis == "stiffness" || analysis == "response") {
      System sys = System::load(input);
      apply_sets(sys, o, ow);
      if (analysis == "modes") {
        if (o.contains("segments")) sys.set_lumped_segments(o["segments"].get<int>());
        const bool undamped = o.value("undamped", false);
        BuildOptions bo;
        bo.lossless = undamped;
        ModeOptions mo;
        mo.undamped = undamped;
        const double fmax = o.value("max_frequency_hz", 1e300);
        json list = json::array();
        for (const Mode& m : compute_modes(sys.build(registry, bo), mo))
          if (m.frequency_hz <= fmax)
            list.push_back({{"frequency_hz", m.frequency_hz},
                            {"damping_ratio", m.damping_ratio},
                            {"dominant_dof", m.dominant_dof}});
        out = {{"modes", list}};
      } else if (analysis == "stiffness") {
        const std::vector<double> freqs = frequency_option(o, ow);
        json list = json::array();
        for (const auto& r : added_mode_stiffness(sys.build(registry), freqs)) {
          json e = {
              {"body",
               {{"stiffness", matrix_json(r.body_stiffness)}, {"damping", matrix_json(r.body_damping)}}}};
          if (r.has_wheel_stations)
            e["wheel_station"] = {{"stiffness", matrix_json(r.wheel_station_stiffness)},
                                  {"damping", matrix_json(r.wheel_station_damping)}};
          list.push_back(e);
        }
        out = {{"frequencies_hz", freqs}, {"results", list}};
      } else {
        const SystemModel m = sys.build(registry);
        const double speed = o.value("speed_kmh", m.operating_point.speed_kmh);
        const RoadInputs road(m.vehicle, RoadSpectrum::parse(o.value("road", std::string("gravel"))),
                              speed / 3.6, parse_coherence(o.value("coherence", std::string("isotropic"))));
        const RandomResponse r = random_response(m, road);
        json rms = json::object();
        for (const auto& kv : r.rms) rms[kv.first] = kv.second;
        out = {{"rms", rms}};
      }
    } else {
      throw InputError(where + "/analysis: '" + analysis +
                       "' must be impedance, modes, stiffness or response");
    }
  } catch (const SingularError& e) {
    throw InputError(where + ": " + e.what());
  }
  return out;
}

namespace {

Tolerance tolerance_for(const std::string& quantity, const Tolerance& base, const json& per) {
  // The longest matching prefix in per_quantity wins.
  std::string best;
  for (auto it = per.begin(); per.is_object() && it != per.end(); ++it)
    if (quantity.rfind(it.key(), 0) == 0 && it.key().size() > best.size()) best = it.key();
  return best.empty() ? base : Tolerance::read(per[best], base, "tolerance_by_quantity/" + best);
}

void note(std::map<std::string, QuantityResult>& acc, const std::string& q, double r, double rel,
          const std::string& where) {
  QuantityResult& x = acc[q];
  x.quantity = q;
  if (r > x.worst_ratio || (std::isinf(r) && !std::isinf(x.worst_ratio))) {
    x.worst_ratio = r;
    x.worst_relative = rel;
    x.where = where;
  }
  if (!(r <= 1.0)) x.pass = false;
}

std::string fmt(double f) { return format_number(f); }

}  // namespace

std::vector<QuantityResult> compare_case(const std::string& analysis, const json& exp, const json& act,
                                         const Tolerance& tol, const json& per) {
  std::map<std::string, QuantityResult> acc;
  auto shape_fail = [&](const std::string& q, const std::string& why) {
    note(acc, q, INFINITY, INFINITY, why);
  };
  auto relerr = [](double a, double b) { return b != 0 ? std::abs(a - b) / std::abs(b) : std::abs(a - b); };
  if (analysis == "impedance") {
    const auto& ef = exp.at("frequencies_hz");
    const auto& af = act.at("frequencies_hz");
    if (ef != af) shape_fail("frequencies_hz", "the frequency list differs");
    const auto ports = exp.at("ports");
    const Tolerance t = tolerance_for("impedance", tol, per);
    for (std::size_t k = 0; k < std::min(ef.size(), af.size()); ++k)
      for (std::size_t i = 0; i < ports.size(); ++i)
        for (std::size_t j = 0; j < ports.size(); ++j) {
          const auto a = jc(act["impedance"][k][i][j]), b = jc(exp["impedance"][k][i][j]);
          note(acc, "impedance", deviation_ratio(a, b, t), std::abs(a - b) / std::abs(b),
               "f = " + fmt(ef[k].get<double>()) + " Hz, Z(" + ports[i].get<std::string>() + "," +
                   ports[j].get<std::string>() + ")");
        }
    if (exp.contains("peaks_hz")) {
      const Tolerance tp = tolerance_for("peaks_hz", tol, per);
      const auto& ep = exp["peaks_hz"];
      const json ap = act.value("peaks_hz", json::array());
      if (ep.size() != ap.size())
        shape_fail("peaks_hz", std::to_string(ap.size()) + " peaks, expected " + std::to_string(ep.size()));
      for (std::size_t k = 0; k < std::min(ep.size(), ap.size()); ++k)
        note(acc, "peaks_hz", frequency_ratio(ap[k], ep[k], tp), relerr(ap[k], ep[k]),
             "peak " + std::to_string(k + 1) + " at " + fmt(ep[k].get<double>()) + " Hz");
    }
  } else if (analysis == "modes") {
    const auto& em = exp.at("modes");
    const auto& am = act.at("modes");
    if (em.size() != am.size())
      shape_fail("modes", std::to_string(am.size()) + " modes, expected " + std::to_string(em.size()));
    const Tolerance t = tolerance_for("modes", tol, per);
    for (std::size_t k = 0; k < std::min(em.size(), am.size()); ++k) {
      const std::string w = "mode " + std::to_string(k + 1) + " (" +
                            em[k]["dominant_dof"].get<std::string>() + ", " +
                            fmt(em[k]["frequency_hz"].get<double>()) + " Hz)";
      note(acc, "frequency_hz", frequency_ratio(am[k]["frequency_hz"], em[k]["frequency_hz"], t),
           relerr(am[k]["frequency_hz"], em[k]["frequency_hz"]), w);
      const double da = am[k]["damping_ratio"], de = em[k]["damping_ratio"];
      const double dr = !std::isfinite(da)
                            ? INFINITY
                            : (std::abs(da - de) == 0 ? 0 : std::abs(da - de) / t.damping_absolute);
      note(acc, "damping_ratio", dr, std::abs(da - de), w);
      note(acc, "dominant_dof", am[k]["dominant_dof"] == em[k]["dominant_dof"] ? 0.0 : INFINITY, 0,
           w + ": now " + am[k]["dominant_dof"].get<std::string>());
    }
  } else if (analysis == "stiffness") {
    if (exp.at("frequencies_hz") != act.at("frequencies_hz"))
      shape_fail("frequencies_hz", "the frequency list differs");
    const auto& er = exp.at("results");
    const auto& ar = act.at("results");
    for (std::size_t k = 0; k < std::min(er.size(), ar.size()); ++k)
      for (const char* part : {"body", "wheel_station"})
        for (const char* kind : {"stiffness", "damping"}) {
          if (!er[k].contains(part)) continue;
          const std::string q = std::string(part) + "." + kind;
          const json& e = er[k][part][kind];
          const json& a = ar[k].at(part).at(kind);
          // Entries that vanish by symmetry are judged against the matrix's largest entry.
          double scale = 0;
          for (const auto& row : e)
            for (const auto& x : row) scale = std::max(scale, std::abs(x.get<double>()));
          Tolerance t = tolerance_for(q, tol, per);
          t.zero_floor = std::max(t.zero_floor, 1e-9 * scale);
          for (std::size_t i = 0; i < e.size(); ++i)
            for (std::size_t j = 0; j < e[i].size(); ++j)
              note(acc, q, deviation_ratio(a[i][j].get<double>(), e[i][j].get<double>(), t),
                   relerr(a[i][j], e[i][j]),
                   "f = " + fmt(exp["frequencies_hz"][k].get<double>()) + " Hz, (" + std::to_string(i) + "," +
                       std::to_string(j) + ")");
        }
  } else if (analysis == "response") {
    const auto& e = exp.at("rms");
    const auto& a = act.at("rms");
    for (auto it = e.begin(); it != e.end(); ++it) {
      const std::string q = "rms." + it.key();
      if (!a.contains(it.key())) {
        shape_fail(q, "no longer computed");
        continue;
      }
      // Families (rms.sws.fl, rms.sws.fr, ...) are reported as one quantity.
      const auto dot = it.key().find('.');
      const std::string family = dot == std::string::npos ? q : "rms." + it.key().substr(0, dot);
      note(acc, family,
           deviation_ratio(a[it.key()].get<double>(), it->get<double>(), tolerance_for(q, tol, per)),
           relerr(a[it.key()], *it), dot == std::string::npos ? "" : it.key().substr(dot + 1));
    }
  }
  std::vector<QuantityResult> out;
  for (auto& kv : acc) out.push_back(kv.second);
  return out;
}

namespace {

std::vector<CaseResult> process(const std::string& path, const Registry& registry, bool update) {
  json doc = read_json_file(path);
  if (!doc.is_object() || !doc.contains("cases") || !doc["cases"].is_array() || doc["cases"].empty())
    throw InputError(path +
                     ": a golden file needs \"cases\": [{name, analysis, input, options, tolerance, "
                     "expected, inputs_sha256}]");
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (it.key() != "description" && it.key() != "cases" && it.key() != "$schema")
      throw InputError(path + ": /" + it.key() + ": unknown key; allowed: description, cases");
  const std::string base = fs::path(path).parent_path().string();
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < doc["cases"].size(); ++i) {
    json& c = doc["cases"][i];
    const std::string where = path + ": /cases/" + std::to_string(i);
    CaseResult r;
    r.file = path;
    r.name = c.value("name", "#" + std::to_string(i));
    r.analysis = c.value("analysis", "");
    for (auto it = c.begin(); c.is_object() && it != c.end(); ++it) {
      static const std::vector<std::string> keys{"name",    "analysis",  "input",
                                                 "options", "tolerance", "tolerance_by_quantity",
                                                 "why",     "expected",  "inputs_sha256"};
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
        throw InputError(where + "/" + it.key() + ": unknown key" + did_you_mean(it.key(), keys) +
                         "; allowed: " + join(keys));
    }
    try {
      const Tolerance tol = Tolerance::read(c.value("tolerance", json()), Tolerance{}, where + "/tolerance");
      const json per = c.value("tolerance_by_quantity", json::object());
      const json actual = compute_case(c, base, registry, where);
      std::map<std::string, std::string> hashes;
      for (const auto& f : input_files(c, base, where))
        hashes[fs::relative(f, base.empty() ? "." : base).generic_string()] = sha256_file(f);
      const json stored = c.value("inputs_sha256", json::object());
      for (const auto& kv : hashes)
        if (!stored.contains(kv.first) || stored[kv.first] != kv.second) r.changed_inputs.push_back(kv.first);
      for (auto it = stored.begin(); it != stored.end(); ++it)
        if (!hashes.count(it.key())) r.changed_inputs.push_back(it.key() + " (no longer read)");
      r.stale = !r.changed_inputs.empty();
      if (c.contains("expected")) {
        r.quantities = compare_case(r.analysis, c["expected"], actual, tol, per);
      } else if (!update) {
        throw InputError(where + ": no \"expected\" values yet; write them with hydronet regress --update");
      }
      for (const auto& q : r.quantities) r.pass = r.pass && q.pass;
      if (update) {
        c["expected"] = actual;
        c["inputs_sha256"] = hashes;
      }
    } catch (const InputError& e) {
      if (update) throw;
      r.pass = false;
      r.error = e.what();
    } catch (const nlohmann::json::exception& e) {
      if (update) throw InputError(where + ": malformed expected values: " + e.what());
      r.pass = false;
      r.error = where + ": malformed expected values (" + e.what() + "); rewrite them with --update";
    }
    results.push_back(r);
  }
  if (update) write_file_atomic(path, doc.dump(1) + "\n");
  return results;
}

}  // namespace

std::vector<CaseResult> run_golden_file(const std::string& path, const Registry& registry) {
  return process(path, registry, false);
}

std::vector<CaseResult> update_golden_file(const std::string& path, const Registry& registry) {
  return process(path, registry, true);
}

}  // namespace hydronet

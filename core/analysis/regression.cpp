#include <hydronet/analysis/regression.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include <Eigen/Core>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/results.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/limits.hpp>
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

// A number of a result; null (NaN written as JSON) reads as NaN, which never passes.
double num(const json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}
std::complex<double> cnum(const json& j) {
  return j.is_array() && j.size() == 2 ? std::complex<double>(num(j[0]), num(j[1]))
                                       : std::complex<double>(num(json()), 0.0);
}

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
    return parse_frequency_sweep(o["sweep_hz"]);  // field "sweep_hz": compute_case adds `where`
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

}  // namespace

namespace {

Tolerance tolerance_for(const std::string& quantity, const Tolerance& base, const json& per) {
  // The longest matching prefix in per_quantity wins.
  std::string best;
  for (auto it = per.begin(); per.is_object() && it != per.end(); ++it)
    if (quantity.rfind(it.key(), 0) == 0 && it.key().size() > best.size()) best = it.key();
  return best.empty() ? base : Tolerance::read(per[best], base, "tolerance_by_quantity/" + best);
}

std::string fmt(double f) { return format_number(f); }

double relerr(double a, double b) { return b != 0 ? std::abs(a - b) / std::abs(b) : std::abs(a - b); }

// The worst deviation per quantity of one case.
class Comparison {
 public:
  Comparison(const Tolerance& tol, const json& per) : tol_(tol), per_(per) {}
  Tolerance tolerance(const std::string& quantity) const { return tolerance_for(quantity, tol_, per_); }
  void note(const std::string& q, double r, double rel, const std::string& where) {
    QuantityResult& x = acc_[q];
    x.quantity = q;
    if (r > x.worst_ratio || (std::isinf(r) && !std::isinf(x.worst_ratio))) {
      x.worst_ratio = r;
      x.worst_relative = rel;
      x.where = where;
    }
    if (!(r <= 1.0)) x.pass = false;
  }
  void shape_fail(const std::string& q, const std::string& why) { note(q, INFINITY, INFINITY, why); }
  std::vector<QuantityResult> results() const {
    std::vector<QuantityResult> out;
    for (const auto& kv : acc_) out.push_back(kv.second);
    return out;
  }

 private:
  const Tolerance& tol_;
  const json& per_;
  std::map<std::string, QuantityResult> acc_;
};

// One case's input file (resolved against the golden file's folder) and options.
struct CaseInput {
  std::string input;
  const json& options;
  std::string where;  // ".../options", for messages
  const Registry& registry;
};

json compute_impedance(const CaseInput& c) {
  Netlist nl = Netlist::load(c.input);
  apply_sets(nl, c.options, c.where);
  const Network net = nl.build(c.registry);
  if (!c.options.contains("ports")) throw InputError(c.where + ": give \"ports\": [NODE, ...]");
  const std::vector<std::string> ports = string_list(c.options["ports"], c.where + "/ports");
  const ImpedanceResult r = port_impedance(net, ports, frequency_option(c.options, c.where));
  json out = to_json(r);
  if (c.options.value("peaks", false)) {
    std::vector<double> mag;
    for (const auto& z : r.impedance) mag.push_back(std::abs(z(0, 0)));
    out["peaks_hz"] = peaks(r.frequencies_hz, mag);
  }
  return out;
}

void compare_impedance(const json& exp, const json& act, Comparison& c) {
  const auto& ef = exp.at("frequencies_hz");
  const auto& af = act.at("frequencies_hz");
  if (ef != af) c.shape_fail("frequencies_hz", "the frequency list differs");
  const auto& ports = exp.at("ports");
  if (ports != act.at("ports")) return c.shape_fail("ports", "the port list differs");
  const Tolerance t = c.tolerance("impedance");
  const auto& ez = exp.at("impedance");
  const auto& az = act.at("impedance");
  const std::size_t n = std::min({ef.size(), af.size(), ez.size(), az.size()});
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < ports.size(); ++i)
      for (std::size_t j = 0; j < ports.size(); ++j) {
        const auto a = cnum(az[k][i][j]);
        const auto b = cnum(ez[k][i][j]);
        c.note("impedance", deviation_ratio(a, b, t), std::abs(a - b) / std::abs(b),
               "f = " + fmt(num(ef[k])) + " Hz, Z(" + ports[i].get<std::string>() + "," +
                   ports[j].get<std::string>() + ")");
      }
  if (exp.contains("peaks_hz")) {
    const Tolerance tp = c.tolerance("peaks_hz");
    const auto& ep = exp["peaks_hz"];
    const json ap = act.value("peaks_hz", json::array());
    if (ep.size() != ap.size())
      c.shape_fail("peaks_hz", std::to_string(ap.size()) + " peaks, expected " + std::to_string(ep.size()));
    for (std::size_t k = 0; k < std::min(ep.size(), ap.size()); ++k)
      c.note("peaks_hz", frequency_ratio(num(ap[k]), num(ep[k]), tp), relerr(num(ap[k]), num(ep[k])),
             "peak " + std::to_string(k + 1) + " at " + fmt(num(ep[k])) + " Hz");
  }
}

System load_case_system(const CaseInput& c) {
  System sys = System::load(c.input);
  apply_sets(sys, c.options, c.where);
  return sys;
}

json compute_modes_case(const CaseInput& c) {
  System sys = load_case_system(c);
  if (c.options.contains("segments")) {
    // Range-checked as a double first: get<int>() would wrap 4294967297 to 1.
    const double n = c.options["segments"].get<double>();
    if (!(n >= 1 && n <= kMaxLumpedSegments))
      throw InputError(c.where + "/segments: " + show_json(c.options["segments"]) + " must be in 1.." +
                       std::to_string(kMaxLumpedSegments) + " (the limit of lumped segments per line)");
    sys.set_lumped_segments(static_cast<int>(n));
  }
  const bool undamped = c.options.value("undamped", false);
  BuildOptions bo;
  bo.lossless = undamped;
  ModeOptions mo;
  mo.undamped = undamped;
  const double fmax = c.options.value("max_frequency_hz", 1e300);
  const SystemModel model = sys.build(c.registry, bo);
  std::vector<Mode> modes;
  for (const Mode& m : compute_modes(model, mo))
    if (m.frequency_hz <= fmax) modes.push_back(m);
  return {{"modes", modes_json(modes, model.vehicle.dofs, ModeDetail::Summary)}};
}

void compare_modes(const json& exp, const json& act, Comparison& c) {
  const auto& em = exp.at("modes");
  const auto& am = act.at("modes");
  if (em.size() != am.size())
    c.shape_fail("modes", std::to_string(am.size()) + " modes, expected " + std::to_string(em.size()));
  const Tolerance t = c.tolerance("modes");
  for (std::size_t k = 0; k < std::min(em.size(), am.size()); ++k) {
    const std::string w = "mode " + std::to_string(k + 1) + " (" + em[k]["dominant_dof"].get<std::string>() +
                          ", " + fmt(num(em[k]["frequency_hz"])) + " Hz)";
    const double fa = num(am[k]["frequency_hz"]), fe = num(em[k]["frequency_hz"]);
    c.note("frequency_hz", frequency_ratio(fa, fe, t), relerr(fa, fe), w);
    const double da = num(am[k]["damping_ratio"]), de = num(em[k]["damping_ratio"]);
    const double dr = !std::isfinite(da) || !std::isfinite(de)
                          ? INFINITY
                          : (std::abs(da - de) == 0 ? 0 : std::abs(da - de) / t.damping_absolute);
    c.note("damping_ratio", dr, std::abs(da - de), w);
    c.note("dominant_dof", am[k]["dominant_dof"] == em[k]["dominant_dof"] ? 0.0 : INFINITY, 0,
           w + ": now " + am[k]["dominant_dof"].get<std::string>());
  }
}

json compute_stiffness_case(const CaseInput& c) {
  const System sys = load_case_system(c);
  const std::vector<double> freqs = frequency_option(c.options, c.where);
  return {{"frequencies_hz", freqs},
          {"results", to_json(added_mode_stiffness(
                          sys.build(c.registry, SystemBuildOptions::frequency_domain()), freqs))}};
}

void compare_stiffness(const json& exp, const json& act, Comparison& c) {
  if (exp.at("frequencies_hz") != act.at("frequencies_hz"))
    c.shape_fail("frequencies_hz", "the frequency list differs");
  const auto& er = exp.at("results");
  const auto& ar = act.at("results");
  for (std::size_t k = 0; k < std::min(er.size(), ar.size()); ++k)
    for (const char* part : {"body", "wheel_station"})
      for (const char* kind : {"stiffness", "damping"}) {
        if (!er[k].contains(part)) continue;
        const std::string q = std::string(part) + "." + kind;
        if (!ar[k].contains(part)) {
          c.shape_fail(q, "no longer computed");
          continue;
        }
        // check_expected made the matrices the same shape as the computed ones.
        const json& e = er[k][part][kind];
        const json& a = ar[k][part][kind];
        // Entries that vanish by symmetry are judged against the matrix's largest entry.
        double scale = 0;
        for (const auto& row : e)
          for (const auto& x : row) scale = std::max(scale, std::abs(num(x)));
        Tolerance t = c.tolerance(q);
        t.zero_floor = std::max(t.zero_floor, 1e-9 * scale);
        for (std::size_t i = 0; i < e.size(); ++i)
          for (std::size_t j = 0; j < e[i].size(); ++j)
            c.note(q, deviation_ratio(num(a[i][j]), num(e[i][j]), t), relerr(num(a[i][j]), num(e[i][j])),
                   "f = " + fmt(num(act["frequencies_hz"][k])) + " Hz, (" + std::to_string(i) + "," +
                       std::to_string(j) + ")");
      }
}

json compute_response_case(const CaseInput& c) {
  const System sys = load_case_system(c);
  const SystemModel m = sys.build(c.registry, SystemBuildOptions::frequency_domain());
  const double speed = c.options.value("speed_kmh", m.operating_point.speed_kmh);
  check_speed_kmh(speed);
  const RoadInputs road(m.vehicle, RoadSpectrum::parse(c.options.value("road", std::string("gravel"))),
                        speed / 3.6, parse_coherence(c.options.value("coherence", std::string("isotropic"))));
  return {{"rms", rms_json(random_response(m, road).rms, RmsLayout::Flat)}};
}

void compare_response(const json& exp, const json& act, Comparison& c) {
  const auto& e = exp.at("rms");
  const auto& a = act.at("rms");
  for (auto it = e.begin(); it != e.end(); ++it) {
    const std::string q = "rms." + it.key();
    if (!a.contains(it.key())) {
      c.shape_fail(q, "no longer computed");
      continue;
    }
    // Families (rms.sws.fl, rms.sws.fr, ...) are reported as one quantity.
    const auto dot = it.key().find('.');
    const std::string family = dot == std::string::npos ? q : "rms." + it.key().substr(0, dot);
    c.note(family, deviation_ratio(num(a[it.key()]), num(*it), c.tolerance(q)),
           relerr(num(a[it.key()]), num(*it)), dot == std::string::npos ? "" : it.key().substr(dot + 1));
  }
}

// The analyses a golden case can run: name -> computation, comparison and
// the kind of input file. The one place that chooses an analysis by name.
// An option of a case and the JSON type it must have ("ports": an array).
struct OptionSpec {
  const char* key;
  JsonType type;
};

struct Analysis {
  const char* name;
  bool netlist_input;  // the input is a netlist (else a system or vehicle file)
  json (*compute)(const CaseInput&);
  void (*compare)(const json& expected, const json& actual, Comparison&);
  std::vector<OptionSpec> options;
};

const Analysis kAnalyses[] = {
    {"impedance",
     true,
     compute_impedance,
     compare_impedance,
     {{"ports", JsonType::array},
      {"freq_hz", JsonType::array},
      {"sweep_hz", JsonType::string},
      {"peaks", JsonType::boolean},
      {"set", JsonType::object}}},
    {"modes",
     false,
     compute_modes_case,
     compare_modes,
     {{"undamped", JsonType::boolean},
      {"segments", JsonType::integer},
      {"max_frequency_hz", JsonType::number},
      {"set", JsonType::object}}},
    {"stiffness",
     false,
     compute_stiffness_case,
     compare_stiffness,
     {{"freq_hz", JsonType::array}, {"sweep_hz", JsonType::string}, {"set", JsonType::object}}},
    {"response",
     false,
     compute_response_case,
     compare_response,
     {{"road", JsonType::string},
      {"coherence", JsonType::string},
      {"speed_kmh", JsonType::number},
      {"set", JsonType::object}}},
};

std::string analysis_names() {
  std::string s;
  const std::size_t n = std::size(kAnalyses);
  for (std::size_t i = 0; i < n; ++i)
    s += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kAnalyses[i].name;
  return s;
}

// InputError (a malformed golden file, not a failed case) for an unknown name.
const Analysis& find_analysis(const std::string& name, const std::string& where) {
  for (const Analysis& a : kAnalyses)
    if (name == a.name) return a;
  throw InputError(where + "/analysis: '" + name + "' must be " + analysis_names());
}

const std::vector<std::string> kCaseKeys{"name",    "analysis",  "input",
                                         "options", "tolerance", "tolerance_by_quantity",
                                         "why",     "expected",  "inputs_sha256"};

// The golden file's own structure of case `ptr` (keys, types, the analysis and
// its options), checked before any case runs: a malformed golden file is an
// input error (exit 2), not a failed case.
void check_case(const json& c, const std::string& file, const std::string& ptr, Diagnostics& d) {
  if (!check_type(c, JsonType::object, file, ptr, d, "a case")) return;
  check_keys(c, kCaseKeys, file, ptr, "", d, "a case");
  const auto optional = [&](const char* key, JsonType t) {
    return c.contains(key) && check_type(c[key], t, file, ptr + "/" + key, d, key);
  };
  (void)optional("name", JsonType::string);
  (void)optional("why", JsonType::string);
  (void)optional("expected", JsonType::object);
  if (!c.contains("input"))
    d.error(file, ptr, "", "a case needs \"input\" (a file, relative to the golden file)");
  else
    (void)optional("input", JsonType::string);
  const Analysis* analysis = nullptr;
  if (!c.contains("analysis")) {
    d.error(file, ptr, "", "a case needs \"analysis\" (" + analysis_names() + ")");
  } else if (optional("analysis", JsonType::string)) {
    try {
      analysis = &find_analysis(c["analysis"].get<std::string>(), file + ": " + ptr);
    } catch (const InputError& e) {
      d.error("", "", "", e.what());
    }
  }
  if (optional("options", JsonType::object) && analysis != nullptr) {
    const json& o = c["options"];
    const std::string op = ptr + "/options";
    std::vector<std::string> keys;
    for (const OptionSpec& s : analysis->options) keys.push_back(s.key);
    check_keys(o, keys, file, op, "", d, std::string("the options of ") + analysis->name);
    for (const OptionSpec& s : analysis->options) {
      if (!o.contains(s.key) || !check_type(o[s.key], s.type, file, op + "/" + s.key, d, s.key)) continue;
      const json& v = o[s.key];
      const std::string vp = op + "/" + s.key;
      for (std::size_t k = 0; v.is_array() && k < v.size(); ++k)
        (void)check_type(v[k], std::string(s.key) == "ports" ? JsonType::string : JsonType::number, file,
                         vp + "/" + std::to_string(k), d, std::string("an entry of ") + s.key);
      for (auto it = v.begin(); v.is_object() && it != v.end(); ++it)
        (void)check_type(*it, JsonType::number, file, vp + "/" + json_pointer_escape(it.key()), d,
                         "an override");
    }
  }
  try {
    if (c.contains("tolerance"))
      (void)Tolerance::read(c["tolerance"], Tolerance{}, file + ": " + ptr + "/tolerance");
  } catch (const InputError& e) {
    d.error("", "", "", e.what());
  }
  if (optional("tolerance_by_quantity", JsonType::object))
    for (auto it = c["tolerance_by_quantity"].begin(); it != c["tolerance_by_quantity"].end(); ++it) try {
        (void)Tolerance::read(*it, Tolerance{},
                              file + ": " + ptr + "/tolerance_by_quantity/" + json_pointer_escape(it.key()));
      } catch (const InputError& e) {
        d.error("", "", "", e.what());
      }
  if (optional("inputs_sha256", JsonType::object))
    for (auto it = c["inputs_sha256"].begin(); it != c["inputs_sha256"].end(); ++it)
      (void)check_type(*it, JsonType::string, file, ptr + "/inputs_sha256/" + json_pointer_escape(it.key()),
                       d, "a hash");
}

// "a number", "an array", ... of a result value (null is a number: NaN).
std::string result_kind(const json& j) {
  if (j.is_number() || j.is_null()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "true or false";
  return j.is_array() ? "an array" : "an object";
}

// The expected values `e` (at `ptr`) have the shape of the computed `a`, so
// that the comparison can read them: the same kind everywhere, matrices and
// pairs of the same size (only the lists at the top, such as the frequencies
// or the modes, may differ in length: the comparison reports that), every
// computed key present except new quantities (keys of "rms") and "peaks_hz".
void check_expected(const json& e, const json& a, const std::string& file, const std::string& ptr, int depth,
                    Diagnostics& d) {
  if (d.size() >= 20) return;  // enough to see that the block is broken
  const std::string fix = " (rewrite the expected values by updating the golden file)";
  if (result_kind(e) != result_kind(a)) {
    d.error(file, ptr, "", "expected values: must be " + result_kind(a) + ", got " + show_json(e) + fix);
    return;
  }
  if (a.is_array()) {
    if (depth > 1 && e.size() != a.size()) {
      d.error(file, ptr, "",
              "expected values: " + std::to_string(e.size()) + " entries where the case computes " +
                  std::to_string(a.size()) + fix);
      return;
    }
    for (std::size_t k = 0; k < std::min(e.size(), a.size()); ++k)
      check_expected(e[k], a[k], file, ptr + "/" + std::to_string(k), depth + 1, d);
  } else if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string kp = ptr + "/" + json_pointer_escape(it.key());
      if (e.contains(it.key()))
        check_expected(e[it.key()], *it, file, kp, depth + 1, d);
      else if (depth != 1 && !(depth == 0 && it.key() == "peaks_hz"))
        d.error(file, kp, "", "expected values: missing" + fix);
    }
    if (depth == 0 && e.contains("peaks_hz") && !a.contains("peaks_hz"))
      check_expected(e["peaks_hz"], json::array(), file, ptr + "/peaks_hz", 1, d);
  }
}

std::vector<std::string> input_files(const json& c, const std::string& base_dir, const std::string& where) {
  const std::string input = (fs::path(base_dir) / c.at("input").get<std::string>()).string();
  if (find_analysis(c.at("analysis").get<std::string>(), where).netlist_input)
    return Netlist::load(input).files();
  return System::load(input).files();
}

}  // namespace

json compute_case(const json& c, const std::string& base_dir, const Registry& registry,
                  const std::string& where) {
  if (!c.is_object() || !c.contains("analysis") || !c["analysis"].is_string() || !c.contains("input") ||
      !c["input"].is_string())
    throw InputError(where + ": a case needs \"analysis\" (" + analysis_names() + ") and \"input\" (a file)");
  const Analysis& analysis = find_analysis(c["analysis"], where);
  const json options = c.value("options", json::object());
  const CaseInput in{(fs::path(base_dir) / c["input"].get<std::string>()).string(), options,
                     where + "/options", registry};
  try {
    return analysis.compute(in);
  } catch (const SingularError& e) {
    throw InputError(where + ": " + e.what());
  } catch (const InputError& e) {
    // A bad option value: the library names it by its field, the option's key.
    if (e.field().empty()) throw;
    throw InputError(in.where + "/" + e.field() + ": " + e.what());
  }
}

std::vector<QuantityResult> compare_case(const std::string& analysis, const json& exp, const json& act,
                                         const Tolerance& tol, const json& per) {
  Comparison c(tol, per);
  find_analysis(analysis, "compare_case").compare(exp, act, c);
  return c.results();
}

namespace {

std::vector<CaseResult> process(const std::string& path, const Registry& registry, bool update) {
  json doc = read_json_file(path);
  if (!doc.is_object() || !doc.contains("cases") || !doc["cases"].is_array() || doc["cases"].empty())
    throw InputError(path +
                     ": a golden file needs \"cases\": [{name, analysis, input, options, tolerance, "
                     "expected, inputs_sha256}]");
  Diagnostics malformed;  // problems of the golden file itself: exit 2, not a failed case
  check_keys(doc, {"$schema", "description", "cases"}, path, "", "", malformed, "a golden file");
  if (doc.contains("description"))
    (void)check_type(doc["description"], JsonType::string, path, "/description", malformed, "description");
  for (std::size_t i = 0; i < doc["cases"].size(); ++i)
    check_case(doc["cases"][i], path, "/cases/" + std::to_string(i), malformed);
  malformed.throw_if_any();
  const std::string base = fs::path(path).parent_path().string();
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < doc["cases"].size(); ++i) {
    json& c = doc["cases"][i];
    const std::string where = path + ": /cases/" + std::to_string(i);
    CaseResult r;
    r.file = path;
    r.name = c.value("name", "#" + std::to_string(i));
    r.analysis = c.value("analysis", "");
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
        // Updating replaces malformed values; otherwise they are an error of the file.
        Diagnostics shape;
        check_expected(c["expected"], actual, path, "/cases/" + std::to_string(i) + "/expected", 0, shape);
        if (!update) malformed.append(shape);
        if (shape.empty()) r.quantities = compare_case(r.analysis, c["expected"], actual, tol, per);
      } else if (!update) {
        throw InputError(where + ": no \"expected\" values yet; write them by updating the golden file");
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
      // check_expected leaves none; a malformed golden file all the same.
      throw InputError(where + ": malformed expected values (" + e.what() +
                       "); rewrite them by updating the golden file");
    }
    results.push_back(r);
  }
  malformed.throw_if_any();
  if (update) write_file_atomic(path, dump_json(doc, 1) + "\n");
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

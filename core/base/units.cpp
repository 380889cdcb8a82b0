#include <hydronet/base/units.hpp>

#include <udunits2.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace hydronet {

namespace {

struct UnitFree {
  void operator()(ut_unit* u) const { ut_free(u); }
};
struct ConverterFree {
  void operator()(cv_converter* c) const { cv_free(c); }
};
struct SystemFree {
  void operator()(ut_system* s) const { ut_free_system(s); }
};
using UnitPtr = std::unique_ptr<ut_unit, UnitFree>;
using ConverterPtr = std::unique_ptr<cv_converter, ConverterFree>;

// Names of the dimensions messages speak of, by a unit of each.
const std::pair<const char*, const char*> kDimensions[] = {
    {"length", "m"},
    {"area", "m^2"},
    {"volume", "m^3"},
    {"pressure", "Pa"},
    {"mass", "kg"},
    {"time", "s"},
    {"frequency", "Hz"},
    {"force", "N"},
    {"stiffness", "N/m"},
    {"damping", "N s/m"},
    {"speed", "m/s"},
    {"acceleration", "m/s^2"},
    {"volume flow", "m^3/s"},
    {"density", "kg/m^3"},
    {"dynamic viscosity", "Pa s"},
    {"kinematic viscosity", "m^2/s"},
    {"hydraulic resistance", "Pa s/m^3"},
    {"hydraulic inertance", "kg/m^4"},
    {"hydraulic capacitance", "m^3/Pa"},
    {"moment of inertia", "kg m^2"},
    {"energy or torque", "N m"},
    {"power", "W"},
    {"temperature", "K"},
    {"angle", "rad"},
    {"dimensionless", "1"},
};

// "m-1.kg.s-2" (UDUNITS' ASCII definition, scale and offset removed) as
// "m^-1 kg s^-2"; "1" when dimensionless.
std::string tidy_expression(const std::string& def) {
  std::string out;
  for (std::size_t i = 0; i < def.size(); ++i) {
    const char c = def[i];
    if (c == '.') {
      out += ' ';
    } else if ((c == '-' || std::isdigit(static_cast<unsigned char>(c))) && i > 0 &&
               std::isalpha(static_cast<unsigned char>(def[i - 1]))) {
      out += '^';
      out += c;
    } else {
      out += c;
    }
  }
  return out.empty() ? "1" : out;
}

// The SI expression of `u`: its definition in base units without the scale
// factor ("100000 m-1.kg.s-2" -> "m^-1 kg s^-2") or an offset ("K @ 273.15").
std::string si_expression(const ut_unit* u) {
  char buf[512];
  const int n = ut_format(u, buf, sizeof buf, UT_ASCII | UT_DEFINITION);
  if (n < 0 || static_cast<std::size_t>(n) >= sizeof buf) return "?";
  std::string def(buf, static_cast<std::size_t>(n));
  const auto at = def.find('@');
  if (at != std::string::npos) def = def.substr(0, at);
  // A leading number is the scale; what follows a space is the unit.
  if (!def.empty() && (std::isdigit(static_cast<unsigned char>(def[0])) || def[0] == '-' || def[0] == '.')) {
    const auto space = def.find(' ');
    def = space == std::string::npos ? std::string() : def.substr(space + 1);
  }
  while (!def.empty() && def.back() == ' ') def.pop_back();
  if (def == "1") def.clear();
  return tidy_expression(def);
}

// The process's unit system: read once (thread-safe static initialisation),
// then used under `lock` only.
class Units {
 public:
  static Units& get() {
    static Units units;
    return units;
  }
  std::mutex lock;

  const std::string& failure() const { return failure_; }

  // nullptr when `text` does not parse (`status` says why).
  UnitPtr parse(const std::string& text, ut_status& status) const {
    if (!system_) {
      status = UT_OPEN_DEFAULT;
      return nullptr;
    }
    UnitPtr u(ut_parse(system_.get(), text.c_str(), UT_UTF8));
    status = ut_get_status();
    return u;
  }

  std::string dimension(const ut_unit* u) const {
    std::string si = si_expression(u);
    for (const auto& d : dimensions_)
      if (d.second == si) return d.first;
    return si;
  }

  std::map<std::string, Quantity> cache;

 private:
  Units() {
    // UDUNITS would print its warnings (redefinitions in the XML) and errors
    // (every unknown unit) to stderr.
    ut_set_error_message_handler(ut_ignore);
    system_.reset(ut_read_xml(nullptr));  // UDUNITS2_XML_PATH or the compiled-in path
#ifdef HYDRONET_UDUNITS2_XML
    if (!system_) system_.reset(ut_read_xml(HYDRONET_UDUNITS2_XML));
#endif
    if (!system_) {
      const char* env = std::getenv("UDUNITS2_XML_PATH");
      failure_ = std::string("the UDUNITS-2 unit database could not be read (") +
                 (env ? "UDUNITS2_XML_PATH=" + std::string(env) : std::string("its default path")) +
                 "; Debian package udunits-bin or libudunits2-data)";
      return;
    }
    // "deg" as the declarations and most engineers write it (UDUNITS knows
    // "degree", "arc_degree" and the degree sign).
    if (ut_unit* degree = ut_get_unit_by_name(system_.get(), "degree")) {
      ut_map_symbol_to_unit("deg", UT_ASCII, degree);
      ut_free(degree);
    }
    for (const auto& d : kDimensions) {
      ut_status s = UT_SUCCESS;
      const UnitPtr u = parse(d.second, s);
      if (u) dimensions_.emplace_back(d.first, si_expression(u.get()));
    }
  }
  std::unique_ptr<ut_system, SystemFree> system_;
  std::string failure_;
  std::vector<std::pair<std::string, std::string>> dimensions_;  // name, SI expression
};

// A number as written: sign and digits with an optional point ("-1.6"), and
// its decimal exponent (9 for "1.6e9"), saturated far beyond a double's range.
struct NumberText {
  bool ok = false;
  std::string mantissa;
  long exponent = 0;
  std::size_t end = 0;  // index after the number
};

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

NumberText read_number_text(const std::string& t) {
  NumberText n;
  std::size_t i = 0;
  while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
  const std::size_t start = i;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < t.size() && is_digit(t[i])) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && is_digit(t[i])) ++i, ++digits;
  }
  if (digits == 0) return n;
  n.mantissa = t.substr(start, i - start);
  // An exponent only when digits follow ("1e9", "2E-3"; not the "e" of a unit).
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    std::size_t j = i + 1;
    bool negative = false;
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) negative = t[j++] == '-';
    if (j < t.size() && is_digit(t[j])) {
      long e = 0;
      while (j < t.size() && is_digit(t[j])) {
        if (e < 100000000) e = e * 10 + (t[j] - '0');
        ++j;
      }
      n.exponent = negative ? -e : e;
      i = j;
    }
  }
  n.ok = true;
  n.end = i;
  return n;
}

// The mantissa times 10^(exponent + shift), correctly rounded by strtod.
double decimal_value(const NumberText& n, long shift) {
  const std::string text = n.mantissa + "e" + std::to_string(n.exponent + shift);
  return std::strtod(text.c_str(), nullptr);
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// k when `factor` is 10^k (to the rounding of UDUNITS' arithmetic).
std::optional<long> power_of_ten(double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return std::nullopt;
  const double k = std::round(std::log10(factor));
  if (std::fabs(k) > 400) return std::nullopt;
  const double exact = std::pow(10.0, k);
  if (std::fabs(factor - exact) > 1e-13 * exact) return std::nullopt;
  return static_cast<long>(k);
}

const char* const kUnitHint = " (UDUNITS-2 units, e.g. mm, bar, L, kPa, Pa s/m^3)";

Quantity convert(Units& units, const std::string& text, const std::string& target) {
  Quantity q;
  const NumberText n = read_number_text(text);
  const std::string unit = n.ok ? trim(text.substr(n.end)) : std::string();
  if (!n.ok || (!unit.empty() && (is_digit(unit[0]) || unit[0] == '+' || unit[0] == '-' || unit[0] == '.'))) {
    q.error = "is not a quantity: expected a number and a unit, e.g. \"35 bar\" or \"50 mm\"";
    return q;
  }
  if (unit.empty()) {  // a bare number: as it is
    q.value = decimal_value(n, 0);
    if (!std::isfinite(q.value)) {
      q.error = "is beyond the range of a double";
      return q;
    }
    q.ok = true;
    return q;
  }
  q.has_unit = true;
  q.unit = unit;
  if (!units.failure().empty()) {
    q.error = "cannot be converted: " + units.failure();
    return q;
  }
  ut_status status = UT_SUCCESS;
  const UnitPtr given = units.parse(unit, status);
  if (!given) {
    q.error = "has an unknown unit '" + unit + "'" + kUnitHint;
    return q;
  }
  q.si_unit = si_expression(given.get());
  const std::string to = target.empty() ? q.si_unit : target;
  const UnitPtr want = units.parse(to, status);
  if (!want) {  // a declaration's unit: a developer error, caught by a test
    q.error = "cannot be converted: the declared unit '" + to + "' is not a UDUNITS-2 unit";
    return q;
  }
  if (!ut_are_convertible(given.get(), want.get())) {
    q.error =
        "has the dimension of " + units.dimension(given.get()) + ", expected " + units.dimension(want.get());
    return q;
  }
  const ConverterPtr conv(ut_get_converter(given.get(), want.get()));
  if (!conv) {
    q.error = "cannot be converted from '" + unit + "' to '" + to + "'";
    return q;
  }
  const double factor = cv_convert_double(conv.get(), 1.0);
  const std::optional<long> k =
      cv_convert_double(conv.get(), 0.0) == 0.0 ? power_of_ten(factor) : std::nullopt;
  q.value = k ? decimal_value(n, *k) : cv_convert_double(conv.get(), decimal_value(n, 0));
  if (!std::isfinite(q.value)) {
    q.error = "is beyond the range of a double in " + to;
    return q;
  }
  q.ok = true;
  return q;
}

}  // namespace

Quantity parse_quantity(const std::string& text, const std::string& target_unit) {
  Units& units = Units::get();
  const std::lock_guard<std::mutex> guard(units.lock);
  std::string key = text;
  key += '\0';
  key += target_unit;
  const auto hit = units.cache.find(key);
  if (hit != units.cache.end()) return hit->second;
  Quantity q = convert(units, text, target_unit);
  if (units.cache.size() > 100000) units.cache.clear();  // sweeps of distinct texts stay bounded
  units.cache.emplace(std::move(key), q);
  return q;
}

bool looks_like_quantity(const std::string& text) { return read_number_text(text).ok; }

bool unit_parses(const std::string& unit, std::string* why) {
  Units& units = Units::get();
  const std::lock_guard<std::mutex> guard(units.lock);
  if (!units.failure().empty()) {
    if (why) *why = units.failure();
    return false;
  }
  ut_status status = UT_SUCCESS;
  const UnitPtr u = units.parse(unit, status);
  if (!u && why) *why = status == UT_SYNTAX ? "a syntax error" : "an unknown unit";
  return u != nullptr;
}

std::string dimension_name(const std::string& unit) {
  Units& units = Units::get();
  const std::lock_guard<std::mutex> guard(units.lock);
  ut_status status = UT_SUCCESS;
  const UnitPtr u = units.parse(unit, status);
  return u ? units.dimension(u.get()) : unit;
}

std::optional<double> convert_value(double value, const std::string& from, const std::string& to) {
  if (from == to) return value;
  Units& units = Units::get();
  const std::lock_guard<std::mutex> guard(units.lock);
  ut_status status = UT_SUCCESS;
  const UnitPtr a = units.parse(from, status), b = units.parse(to, status);
  if (!a || !b || !ut_are_convertible(a.get(), b.get())) return std::nullopt;
  const ConverterPtr conv(ut_get_converter(a.get(), b.get()));
  if (!conv) return std::nullopt;
  const double factor = cv_convert_double(conv.get(), 1.0);
  if (factor == 1.0 && cv_convert_double(conv.get(), 0.0) == 0.0) return value;
  const std::optional<long> k =
      cv_convert_double(conv.get(), 0.0) == 0.0 ? power_of_ten(factor) : std::nullopt;
  if (k) {  // in decimal, from the shortest text that reads back as `value`
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    for (int digits = 1; digits <= 17; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, value);
      if (std::strtod(buf, nullptr) == value) break;
    }
    NumberText n = read_number_text(buf);
    if (n.ok) return decimal_value(n, *k);
  }
  return cv_convert_double(conv.get(), value);
}

}  // namespace hydronet

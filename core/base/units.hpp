// Quantities with units: "35 bar", "50 mm", "3 L", "1.6e9 Pa s/m^3", "12mm",
// parsed and converted by UDUNITS-2 to the SI unit a parameter declares
// (ParamSpec::unit). A bare number is taken as it is (SI).
//
// Bit identity: a conversion that is a pure power-of-ten scale (mm, bar, L, kPa,
// cm^3 ...) is done in decimal: "50 mm" becomes the text "50e-3" and is read by
// strtod, correctly rounded, so it gives the very double the JSON number 0.05
// gives. Any other conversion (deg, psi, inch, L/min) is one multiplication by
// UDUNITS' factor (to the last bit of that product).
//
// UDUNITS-2 is not thread-safe (its parser has global state): every call here
// takes one process-wide lock, and results are cached, so the threads of a
// sweep that read the same texts again only look them up. The unit database is
// read once, on first use; UDUNITS' own messages to stderr are switched off.
#pragma once

#include <optional>
#include <string>

namespace hydronet {

struct Quantity {
  bool ok = false;
  double value = 0;       // in the target unit (in SI when no target was given)
  bool has_unit = false;  // the text named a unit; false for a bare number
  std::string unit;       // the unit as written ("mm"), when has_unit
  std::string si_unit;    // SI unit of the written unit ("m", "m^-1 kg s^-2"), when has_unit
  // Why not ok, phrased to follow `NAME = "TEXT" `: "has the dimension of
  // pressure, expected length", "has an unknown unit 'barr' ...".
  std::string error;
};

// Reads `text` as "NUMBER UNIT" or a bare NUMBER and converts it to
// `target_unit` (a UDUNITS expression: "m", "Pa", "kg s^-1 m^-4", "1", "deg").
// An empty target converts to the SI unit of the written unit (named parameters
// declare none). Never throws on user text.
Quantity parse_quantity(const std::string& text, const std::string& target_unit);

// True when `text` begins like a number ("35 bar", "-1e3", ".5"): the caller
// then reads it as a quantity rather than, say, a "$NAME" expression.
bool looks_like_quantity(const std::string& text);

// Whether UDUNITS-2 reads `unit`; `why` gets the reason when not.
bool unit_parses(const std::string& unit, std::string* why = nullptr);

// "length", "pressure", "hydraulic resistance" ...: the name of the dimension of
// `unit`, or its SI expression ("m^-4 kg s^-2") when no name is known.
std::string dimension_name(const std::string& unit);

// `value` in unit `from` expressed in unit `to`; nothing when they differ in
// dimension (or either does not parse). Exact (value itself) when both are the
// same unit; decimal power-of-ten scales as in parse_quantity.
std::optional<double> convert_value(double value, const std::string& from, const std::string& to);

}  // namespace hydronet

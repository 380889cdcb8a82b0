// The "parameters" object shared by netlists, vehicles and systems:
//   "parameters": {"R_T": 1e9, "m_s": {"value": 20000, "doc": "sprung mass [kg]"}}
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <hydronet/base/parameter.hpp>

namespace hydronet {

// Reads `obj` (at pointer "/parameters" of `file`) into `table`. With
// override_existing false, a name already in the table is an error (two
// included files define it); with true, this file's value wins (the main file
// overrides its includes).
// `pointer` is where `obj` sits in the file (default "/parameters").
void read_parameter_table(const nlohmann::json& obj, const std::string& file, bool override_existing,
                          ParameterTable& table, Diagnostics& diags,
                          const std::string& pointer = "/parameters");

// Sets a parameter given as "NAME=VALUE" (a call argument, field "set").
// Throws InputError::for_field("set", ...) naming `file` and the defined
// names when NAME is not defined.
// `owner` names the defining file in messages ("the netlist", "the vehicle").
void set_parameter(ParameterTable& table, const std::string& file, const std::string& name, double value,
                   const std::string& owner = "the file");
void set_parameter_from_string(ParameterTable& table, const std::string& file, const std::string& assignment,
                               const std::string& owner = "the file");

}  // namespace hydronet

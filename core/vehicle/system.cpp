#include <hydronet/vehicle/system.hpp>

#include <cmath>
#include <filesystem>
#include <set>

#include <hydronet/base/json_io.hpp>
#include <hydronet/base/limits.hpp>
#include <hydronet/base/parameter_table.hpp>
#include <hydronet/network/strut_stiffness.hpp>

namespace hydronet {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> SystemModel::strut_nodes() const {
  std::vector<std::string> out;
  for (const auto& a : attachments) out.push_back(a.node);
  return out;
}

namespace {
// Loads the file that `pointer` of the system file `path` names; its errors
// also name the system file and the key ("in sys.json /vehicle: veh.json: ...").
// The key's value and the path it resolves to (relative to the system file's
// directory) are named too: "in sys.json /netlist = "c.json" (/abs/c.json): c.json: cannot open file".
template <class F>
auto load_referred(const std::string& path, const std::string& pointer, const std::string& given,
                   const std::string& resolved, F load) {
  try {
    return load();
  } catch (const InputError& e) {
    std::error_code ec;
    const std::string full = fs::absolute(resolved, ec).lexically_normal().string();
    const std::string where =
        "in " + path + " " + pointer + " = \"" + given + "\" (" + (ec ? resolved : full) + "): ";
    std::string text;
    for (const std::string& line : split(e.what(), '\n')) text += (text.empty() ? "" : "\n") + where + line;
    throw InputError(text);
  }
}
}  // namespace

System System::load(const std::string& path) {
  const json doc = read_json_file(path);
  Diagnostics d;
  if (!doc.is_object()) throw InputError(path + ": a system file must be a JSON object");
  if (doc.contains("bodies")) {
    System s;
    s.file_ = path;
    s.vehicle_ = Vehicle::load(path);
    return s;
  }
  const std::vector<std::string> keys{"$schema", "description", "vehicle",         "netlist",
                                      "attach",  "parameters",  "operating_point", "modes"};
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    bool ok = false;
    for (const auto& k : keys) ok = ok || k == it.key();
    if (!ok)
      d.error(path, "/" + json_pointer_escape(it.key()), "",
              "unknown key '" + it.key() + "'" + did_you_mean(it.key(), keys) + "; allowed: " + join(keys));
  }
  d.throw_if_any();
  const fs::path base = fs::path(path).parent_path();
  System s;
  s.file_ = path;

  if (doc.contains("description") &&
      check_type(doc["description"], JsonType::string, path, "/description", d, "description"))
    s.description_ = doc["description"];
  if (!doc.contains("vehicle"))
    throw InputError(path + ": missing key 'vehicle' (path of a vehicle file, relative to this file)");
  const std::string file_path = "the path of a file, relative to this file,";
  if (doc.contains("netlist"))
    (void)check_type(doc["netlist"], JsonType::string, path, "/netlist", d, file_path);
  (void)check_type(doc["vehicle"], JsonType::string, path, "/vehicle", d, file_path);
  d.throw_if_any();
  const std::string vehicle = (base / doc["vehicle"].get<std::string>()).string();
  s.vehicle_ = load_referred(path, "/vehicle", doc["vehicle"].get<std::string>(), vehicle,
                             [&] { return Vehicle::load(vehicle); });
  if (doc.contains("netlist")) {
    const std::string netlist = (base / doc["netlist"].get<std::string>()).string();
    s.netlist_ = load_referred(path, "/netlist", doc["netlist"].get<std::string>(), netlist,
                               [&] { return Netlist::load(netlist); });
    if (!doc.contains("attach") || !doc["attach"].is_object())
      throw InputError(path + ": a system with a netlist needs \"attach\": {NETLIST_NODE: VEHICLE_STRUT}");
  }
  if (doc.contains("attach")) {
    if (!s.netlist_)
      d.error(path, "/attach", "", "attach given without a netlist");
    else if (!doc["attach"].is_object())
      d.error(path, "/attach", "", "attach must be an object {NODE: STRUT}");
    else
      for (auto it = doc["attach"].begin(); it != doc["attach"].end(); ++it) {
        if (!it->is_string())
          d.error(path, "/attach/" + json_pointer_escape(it.key()), "",
                  "the vehicle strut must be a string name");
        else
          s.attach_.emplace_back(it.key(), it->get<std::string>());
      }
  }
  if (doc.contains("operating_point")) {
    const json& op = doc["operating_point"];
    if (!op.is_object()) {
      d.error(path, "/operating_point", "", "operating_point must be an object");
    } else {
      for (auto it = op.begin(); it != op.end(); ++it)
        if (it.key() != "speed_kmh")
          d.error(path, "/operating_point/" + json_pointer_escape(it.key()), "",
                  "unknown key '" + it.key() + "'; allowed: speed_kmh");
      if (op.contains("speed_kmh")) {
        if (!op["speed_kmh"].is_number() || !OperatingPoint::valid_speed(op["speed_kmh"].get<double>()))
          d.error(path, "/operating_point/speed_kmh", "",
                  "speed_kmh = " + show_json(op["speed_kmh"]) + " violates " +
                      format_number(OperatingPoint::min_speed_kmh) +
                      " <= speed_kmh <= " + format_number(OperatingPoint::max_speed_kmh) +
                      " [km/h] (a creep to above the land speed record)");
        else
          s.op_.speed_kmh = op["speed_kmh"].get<double>();
      }
    }
  }
  if (doc.contains("modes")) {
    const json& m = doc["modes"];
    if (!m.is_object()) {
      d.error(path, "/modes", "", "modes must be {\"lumped_segments\": N}, got " + show_json(m));
    } else if (m.contains("lumped_segments")) {
      // Read as a number first: get<int>() would wrap 4294967297 to 1.
      const json& n = m["lumped_segments"];
      const double x = n.is_number() ? n.get<double>() : 0.0;
      if (!n.is_number() || !(x >= 1 && x <= kMaxLumpedSegments && x == std::floor(x)))
        d.error(path, "/modes/lumped_segments", "",
                "lumped_segments = " + show_json(n) + " must be a whole number from 1 to " +
                    std::to_string(kMaxLumpedSegments) + " (the limit on lumped segments per line)");
      else
        s.lumped_segments_ = static_cast<int>(x);
    }
  }
  d.throw_if_any();
  if (doc.contains("parameters")) {
    if (!doc["parameters"].is_object())
      throw InputError(path + ": /parameters: must be an object of NAME: number");
    for (auto it = doc["parameters"].begin(); it != doc["parameters"].end(); ++it) {
      if (!it->is_number() && !it->is_string())
        d.error(path, "/parameters/" + json_pointer_escape(it.key()), "",
                "the override must be a number or a quantity such as \"35 bar\"");
      else
        try {
          if (it->is_number())
            s.set(it.key(), it->get<double>());
          else  // "35 bar": converted and checked against the parameter's unit
            s.set_from_string(it.key() + "=" + it->get<std::string>());
        } catch (const InputError& e) {
          d.error(path, "/parameters/" + json_pointer_escape(it.key()), "", e.what());
        }
    }
  }
  d.throw_if_any();
  return s;
}

std::vector<std::string> System::files() const {
  std::vector<std::string> out{file_};
  if (vehicle_.file() != file_) out.push_back(vehicle_.file());
  if (netlist_)
    for (const auto& f : netlist_->files()) out.push_back(f);
  return out;
}

void System::set(const std::string& name, double value) {
  bool done = false;
  if (netlist_ && netlist_->parameters().count(name)) {
    netlist_->set(name, value);
    done = true;
  }
  if (vehicle_.parameters().count(name)) {
    vehicle_.set(name, value);
    done = true;
  }
  if (!done) {
    std::vector<std::string> names;
    if (netlist_)
      for (const auto& kv : netlist_->parameters()) names.push_back(kv.first);
    for (const auto& kv : vehicle_.parameters()) names.push_back(kv.first);
    throw InputError::for_field("set", file_ + ": " + name +
                                           ": neither the netlist nor the vehicle defines '" + name + "'" +
                                           did_you_mean(name, names) + "; defined: " + join(names));
  }
}

void System::set_from_string(const std::string& assignment) {
  const std::string lhs = assignment.substr(0, assignment.find('='));
  if (assignment.find('=') != std::string::npos && lhs.find('.') != std::string::npos) {
    // COMPONENT.PARAM: a component of the netlist (a vehicle has none).
    if (!netlist_)
      throw InputError::for_field("set", file_ + ": " + lhs +
                                             ": the system has no netlist, so no component '" +
                                             lhs.substr(0, lhs.rfind('.')) +
                                             "'; a vehicle's values are set through its named parameters");
    netlist_->set_from_string(assignment);
    return;
  }
  const auto eq = assignment.find('=');
  const std::string name = eq == std::string::npos ? assignment : assignment.substr(0, eq);
  // Through the defining tables, so that "P_P=35bar" is checked against the
  // unit P_P is defined with, or (one defined by a bare number) keeps its unit
  // for the build to check against the component parameters that use it.
  const bool in_netlist = netlist_ && netlist_->parameters().count(name);
  const bool in_vehicle = vehicle_.parameters().count(name) > 0;
  if (!in_netlist && !in_vehicle) {
    ParameterTable probe;  // the NAME=VALUE syntax first, then "defines no parameter"
    probe[name] = {};
    set_parameter_from_string(probe, file_, assignment);
    set(name, probe[name].value);
    return;
  }
  if (in_netlist) netlist_->set_from_string(assignment);
  if (in_vehicle) vehicle_.set_from_string(assignment);
}

void System::set_lumped_segments(int n) {
  if (n < 1 || n > kMaxLumpedSegments)
    throw InputError::for_field("lumped_segments", file_ + ": lumped_segments = " + std::to_string(n) +
                                                       " must be from 1 to " +
                                                       std::to_string(kMaxLumpedSegments) +
                                                       " (the limit on lumped segments per line)");
  lumped_segments_ = n;
}

SystemBuildOptions SystemBuildOptions::frequency_domain(const BuildOptions& network) {
  SystemBuildOptions o(network);
  o.skip_lumped_network = true;
  return o;
}

SystemModel System::build(const Registry& registry, const SystemBuildOptions& options) const {
  SystemModel m;
  m.file = file_;
  m.description = description_;
  m.vehicle = vehicle_.build();
  m.operating_point = op_;
  m.lumped_segments = lumped_segments_;
  if (!netlist_) return m;
  BuildOptions freq_opts = options;
  freq_opts.distributed_as_lumped_segments = 0;
  m.network = std::make_shared<const Network>(netlist_->build(registry, freq_opts));
  if (!options.skip_lumped_network) {
    BuildOptions lumped_opts = freq_opts;
    lumped_opts.distributed_as_lumped_segments = lumped_segments_;
    m.lumped_network = std::make_shared<const Network>(netlist_->build(registry, lumped_opts));
  }
  Diagnostics d;
  const std::vector<std::string> mech = mechanical_nodes(*m.network);
  std::set<std::string> attached;
  for (const auto& [node, strut] : attach_) {
    const std::string ptr = "/attach/" + json_pointer_escape(node);
    Attachment a;
    a.node = node;
    a.strut = m.vehicle.strut_index(strut);
    if (std::find(mech.begin(), mech.end(), node) == mech.end())
      d.error(file_, ptr, "",
              "'" + node + "' is not a mechanical node of " + netlist_->file() + did_you_mean(node, mech) +
                  "; mechanical nodes: " + join(mech));
    if (a.strut < 0) {
      std::vector<std::string> names;
      for (const auto& s : m.vehicle.struts) names.push_back(s.name);
      d.error(file_, ptr, "",
              "'" + strut + "' is not a strut of " + m.vehicle.file + did_you_mean(strut, names) +
                  "; struts: " + join(names));
    }
    attached.insert(node);
    m.attachments.push_back(a);
  }
  for (const auto& n : mech)
    if (!attached.count(n))
      d.error(file_, "/attach", "", "mechanical node '" + n + "' of the netlist is not attached");
  d.throw_if_any();
  return m;
}

}  // namespace hydronet

#include <hydronet/vehicle/vehicle.hpp>

#include <cmath>
#include <map>
#include <set>

#include <hydronet/base/json_io.hpp>
#include <hydronet/base/parameter_table.hpp>

namespace hydronet {

using nlohmann::json;

int VehicleModel::dof_index(const std::string& name) const {
  for (std::size_t i = 0; i < dofs.size(); ++i)
    if (dofs[i] == name) return static_cast<int>(i);
  return -1;
}

int VehicleModel::strut_index(const std::string& name) const {
  for (std::size_t i = 0; i < struts.size(); ++i)
    if (struts[i].name == name) return static_cast<int>(i);
  return -1;
}

Eigen::MatrixXd VehicleModel::strut_matrix() const {
  Eigen::MatrixXd g(struts.size(), num_dofs());
  for (std::size_t k = 0; k < struts.size(); ++k) g.row(k) = struts[k].g.transpose();
  return g;
}

std::vector<int> VehicleModel::massless_dofs() const {
  std::vector<int> out;
  for (int i = 0; i < num_dofs(); ++i)
    if (mass.row(i).isZero(0.0) && mass.col(i).isZero(0.0)) out.push_back(i);
  return out;
}

Vehicle Vehicle::load(const std::string& path) {
  Vehicle v;
  v.file_ = path;
  v.doc_ = read_json_file(path);
  Diagnostics d;
  if (v.doc_.is_object() && v.doc_.contains("parameters"))
    read_parameter_table(v.doc_["parameters"], path, true, v.parameters_, d);
  d.throw_if_any();
  return v;
}

Vehicle Vehicle::parse(const std::string& text, const std::string& file_label) {
  Vehicle v;
  v.file_ = file_label;
  v.doc_ = parse_json_text(text, file_label);
  Diagnostics d;
  if (v.doc_.is_object() && v.doc_.contains("parameters"))
    read_parameter_table(v.doc_["parameters"], file_label, true, v.parameters_, d);
  d.throw_if_any();
  return v;
}

void Vehicle::set(const std::string& name, double value) {
  set_parameter(parameters_, file_, name, value, "the vehicle");
}
void Vehicle::set_from_string(const std::string& a) {
  set_parameter_from_string(parameters_, file_, a, "the vehicle");
}

namespace {

std::string show(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

void check_keys(const json& obj, const std::vector<std::string>& allowed, const std::string& file,
                const std::string& ptr, const std::string& label, Diagnostics& d) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == it.key();
    if (!ok)
      d.error(
          file, ptr + "/" + json_pointer_escape(it.key()), label,
          "unknown key '" + it.key() + "'" + did_you_mean(it.key(), allowed) + "; allowed: " + join(allowed));
  }
}

// A body's motion: heave, pitch, roll of its reference point as linear maps of x.
struct BodyKinematics {
  std::string name, kind;
  double x0 = 0, y0 = 0;
  bool has_pitch = false, has_roll = false;
  Eigen::VectorXd heave, pitch, roll;
};

// Reads the numeric fields of `obj` listed in specs (numbers or $NAME).
ParamValues read_fields(const std::vector<ParamSpec>& specs, const json& obj, const std::string& file,
                        const std::string& ptr, const std::string& label, const ParameterTable& table,
                        Diagnostics& d) {
  // read_params reports unknown keys; here the object also holds non-numeric
  // keys, so pass only the declared numeric ones and let check_keys do the rest.
  json numeric = json::object();
  for (const auto& s : specs)
    if (obj.contains(s.name)) numeric[s.name] = obj[s.name];
  return read_params(specs, numeric, {file, ptr, label}, table, d);
}

class Reader {
 public:
  Reader(const json& doc, const std::string& file, const ParameterTable& table, Diagnostics& d)
      : doc_(doc), file_(file), table_(table), d_(d) {}

  VehicleModel read() {
    VehicleModel m;
    m.file = file_;
    if (!doc_.is_object()) {
      d_.error(file_, "", "", "a vehicle file must be a JSON object, got " + show(doc_));
      return m;
    }
    check_keys(doc_,
               {"$schema", "description", "parameters", "bodies", "elements", "road_inputs", "struts",
                "wheel_stations"},
               file_, "", "", d_);
    if (doc_.contains("description") && doc_["description"].is_string())
      m.description = doc_["description"].get<std::string>();
    read_bodies();
    const int n = static_cast<int>(dofs_.size());
    m.dofs = dofs_;
    m.mass = mass_;
    m.damping = Eigen::MatrixXd::Zero(n, n);
    m.stiffness = Eigen::MatrixXd::Zero(n, n);
    read_roads(m);
    m.road_stiffness = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(m.road_inputs.size()));
    m.road_damping = m.road_stiffness;
    read_elements(m);
    read_struts(m);
    read_wheel_stations(m);
    if (n == 0) d_.error(file_, "/bodies", "", "the vehicle has no degrees of freedom");
    return m;
  }

 private:
  Eigen::VectorXd zero() const { return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dofs_.size())); }

  int declare_dof(const json& v, const std::string& ptr, const std::string& label) {
    if (!v.is_string() || v.get<std::string>().empty()) {
      d_.error(file_, ptr, label, "a DOF name must be a non-empty string, got " + show(v));
      return -1;
    }
    const std::string name = v.get<std::string>();
    for (const auto& existing : dofs_)
      if (existing == name) {
        d_.error(file_, ptr, label, "DOF '" + name + "' is already declared by another body");
        return -1;
      }
    dofs_.push_back(name);
    return static_cast<int>(dofs_.size()) - 1;
  }

  void read_bodies() {
    if (!doc_.contains("bodies") || !doc_["bodies"].is_array() || doc_["bodies"].empty()) {
      d_.error(file_, "/bodies", "", "bodies must be a non-empty array");
      return;
    }
    const json& bodies = doc_["bodies"];
    // First pass: DOFs, so every map has its final size.
    struct Pending {
      const json* j;
      std::string ptr, label, kind, name;
      std::vector<int> dof;  // heave, pitch, roll | left, right | hop | beam pitch
    };
    std::vector<Pending> pend;
    std::set<std::string> names{"ground"};
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const json& b = bodies[i];
      Pending p{&b, "/bodies/" + std::to_string(i), "", "", "", {}};
      if (!b.is_object()) {
        d_.error(file_, p.ptr, "", "a body must be an object, got " + show(b));
        continue;
      }
      p.name = b.contains("name") && b["name"].is_string() ? b["name"].get<std::string>() : "";
      if (p.name.empty())
        d_.error(file_, p.ptr, "", "a body needs a non-empty string 'name'");
      else if (!names.insert(p.name).second)
        d_.error(file_, p.ptr + "/name", "", "duplicate body name '" + p.name + "' ('ground' is reserved)");
      p.kind = b.contains("kind") && b["kind"].is_string() ? b["kind"].get<std::string>() : "";
      p.label = "body '" + p.name + "'";
      const std::vector<std::string> kinds{"rigid", "axle", "wheel", "beam"};
      if (p.kind == "rigid") {
        check_keys(b, {"name", "kind", "mass", "pitch_inertia", "roll_inertia", "x", "y", "dofs"}, file_,
                   p.ptr, p.label, d_);
        p.dof = {-1, -1, -1};
        if (!b.contains("dofs") || !b["dofs"].is_object() || b["dofs"].empty()) {
          d_.error(
              file_, p.ptr, p.label,
              "a rigid body needs \"dofs\": {\"heave\": NAME, \"pitch\": NAME, \"roll\": NAME} (any subset)");
        } else {
          check_keys(b["dofs"], {"heave", "pitch", "roll"}, file_, p.ptr + "/dofs", p.label, d_);
          const char* c[3] = {"heave", "pitch", "roll"};
          for (int k = 0; k < 3; ++k)
            if (b["dofs"].contains(c[k]))
              p.dof[k] = declare_dof(b["dofs"][c[k]], p.ptr + "/dofs/" + c[k], p.label);
        }
      } else if (p.kind == "axle") {
        check_keys(b, {"name", "kind", "mass", "roll_inertia", "left", "right"}, file_, p.ptr, p.label, d_);
        for (const char* side : {"left", "right"}) {
          if (!b.contains(side) || !b[side].is_object() || !b[side].contains("dof")) {
            d_.error(file_, p.ptr, p.label,
                     std::string("an axle needs \"") + side + "\": {\"dof\": NAME, \"y\": m}");
            p.dof.push_back(-1);
          } else {
            check_keys(b[side], {"dof", "y"}, file_, p.ptr + "/" + side, p.label, d_);
            p.dof.push_back(declare_dof(b[side]["dof"], p.ptr + "/" + side + "/dof", p.label));
          }
        }
      } else if (p.kind == "wheel") {
        check_keys(b, {"name", "kind", "mass", "dof"}, file_, p.ptr, p.label, d_);
        p.dof = {b.contains("dof") ? declare_dof(b["dof"], p.ptr + "/dof", p.label) : -1};
        if (!b.contains("dof")) d_.error(file_, p.ptr, p.label, "a wheel needs \"dof\": NAME");
      } else if (p.kind == "beam") {
        check_keys(b, {"name", "kind", "mass", "pitch_inertia", "pivot", "dof"}, file_, p.ptr, p.label, d_);
        p.dof = {b.contains("dof") ? declare_dof(b["dof"], p.ptr + "/dof", p.label) : -1};
        if (!b.contains("dof"))
          d_.error(file_, p.ptr, p.label, "a beam needs \"dof\": NAME (its pitch angle)");
      } else {
        d_.error(file_, p.ptr + "/kind", p.label,
                 "kind = " + show(b.contains("kind") ? b["kind"] : json()) +
                     " must be one of: " + join(kinds) + (p.kind.empty() ? "" : did_you_mean(p.kind, kinds)));
        continue;
      }
      pend.push_back(p);
    }
    const int n = static_cast<int>(dofs_.size());
    mass_ = Eigen::MatrixXd::Zero(n, n);
    gravity_ = Eigen::VectorXd::Zero(n);
    auto unit = [&](int i) {
      Eigen::VectorXd e = zero();
      if (i >= 0) e[i] = 1.0;
      return e;
    };
    const std::vector<ParamSpec> inertia = {
        ParamSpec::real("mass", "kg", "mass").with_default(0.0).at_least(0),
        ParamSpec::real("pitch_inertia", "kg m^2", "pitch inertia about the reference point")
            .with_default(0.0)
            .at_least(0),
        ParamSpec::real("roll_inertia", "kg m^2", "roll inertia about the reference point")
            .with_default(0.0)
            .at_least(0),
        ParamSpec::real("x", "m", "reference point x").with_default(0.0),
        ParamSpec::real("y", "m", "reference point y").with_default(0.0)};
    // Second pass, in order: a beam's parent must come before it.
    for (const auto& p : pend) {
      const json& b = *p.j;
      const ParamValues v = read_fields(inertia, b, file_, p.ptr, p.label, table_, d_);
      BodyKinematics k;
      k.name = p.name;
      k.kind = p.kind;
      k.heave = zero();
      k.pitch = zero();
      k.roll = zero();
      if (p.kind == "rigid") {
        k.x0 = v.real("x");
        k.y0 = v.real("y");
        k.heave = unit(p.dof[0]);
        k.has_pitch = p.dof[1] >= 0;
        k.has_roll = p.dof[2] >= 0;
        k.pitch = unit(p.dof[1]);
        k.roll = unit(p.dof[2]);
      } else if (p.kind == "axle") {
        const std::vector<ParamSpec> ys = {ParamSpec::real("y", "m", "wheel-station y")};
        const ParamValues yl =
            read_fields(ys, b.value("left", json::object()), file_, p.ptr + "/left", p.label, table_, d_);
        const ParamValues yr =
            read_fields(ys, b.value("right", json::object()), file_, p.ptr + "/right", p.label, table_, d_);
        const double l = yl.real("y"), r = yr.real("y");
        if (!(l > r)) {
          d_.error(file_, p.ptr + "/left/y", p.label,
                   "left y = " + format_number(l) + " must exceed right y = " + format_number(r) +
                       " (y points left)");
        } else {
          // z(y) interpolates the two hops: heave and roll at the axle centre.
          k.y0 = 0.5 * (l + r);
          k.heave = 0.5 * (unit(p.dof[0]) + unit(p.dof[1]));
          k.roll = (unit(p.dof[0]) - unit(p.dof[1])) / (l - r);
          k.has_roll = true;
        }
      } else if (p.kind == "wheel") {
        k.heave = unit(p.dof[0]);
      } else if (p.kind == "beam") {
        if (!b.contains("pivot") || !b["pivot"].is_object()) {
          d_.error(file_, p.ptr, p.label, "a beam needs \"pivot\": {\"body\": PARENT, \"x\": m, \"y\": m}");
        } else {
          const Eigen::VectorXd piv = point(b["pivot"], p.ptr + "/pivot", p.label);
          const ParamValues pv = read_fields(
              {ParamSpec::real("x", "m", "pivot x"), ParamSpec::real("y", "m", "pivot y").with_default(0.0)},
              b["pivot"], file_, p.ptr + "/pivot", p.label, table_, d_);
          k.x0 = pv.real("x");
          k.y0 = pv.real("y");
          k.heave = piv;
          k.pitch = unit(p.dof[0]);
          k.has_pitch = true;
        }
      }
      // Inertia only in the coordinates the body can move in.
      mass_ += v.real("mass") * k.heave * k.heave.transpose();
      if (k.has_pitch)
        mass_ += v.real("pitch_inertia") * k.pitch * k.pitch.transpose();
      else if (v.real("pitch_inertia") > 0 && b.contains("pitch_inertia"))
        d_.error(file_, p.ptr + "/pitch_inertia", p.label, "the body has no pitch DOF; remove pitch_inertia");
      if (k.has_roll)
        mass_ += v.real("roll_inertia") * k.roll * k.roll.transpose();
      else if (v.real("roll_inertia") > 0 && b.contains("roll_inertia"))
        d_.error(file_, p.ptr + "/roll_inertia", p.label, "the body has no roll DOF; remove roll_inertia");
      bodies_[p.name] = k;
      if (p.kind == "axle") axle_rolls_.push_back(k.roll);
      gravity_ -= 9.80665 * v.real("mass") * k.heave;
    }
  }

  // z of a point {"body": NAME, "x": m, "y": m} as a linear map of x.
  Eigen::VectorXd point(const json& j, const std::string& ptr, const std::string& label) {
    if (!j.is_object() || !j.contains("body") || !j["body"].is_string()) {
      d_.error(file_, ptr, label, "a point must be {\"body\": NAME, \"x\": m, \"y\": m}, got " + show(j));
      return zero();
    }
    check_keys(j, {"body", "x", "y"}, file_, ptr, label, d_);
    const std::string body = j["body"].get<std::string>();
    const ParamValues v = read_fields({ParamSpec::real("x", "m", "point x").with_default(0.0),
                                       ParamSpec::real("y", "m", "point y").with_default(0.0)},
                                      j, file_, ptr, label, table_, d_);
    if (body == "ground") return zero();
    auto it = bodies_.find(body);
    if (it == bodies_.end()) {
      std::vector<std::string> names{"ground"};
      for (const auto& kv : bodies_) names.push_back(kv.first);
      d_.error(file_, ptr + "/body", label,
               "no body named '" + body + "'" + did_you_mean(body, names) +
                   " (a beam's parent must be listed before it); bodies: " + join(names));
      return zero();
    }
    const BodyKinematics& k = it->second;
    Eigen::VectorXd z = k.heave;
    if (k.has_pitch) z += (v.real("x") - k.x0) * k.pitch;
    if (k.has_roll) z += (v.real("y") - k.y0) * k.roll;
    return z;
  }

  void read_roads(VehicleModel& m) {
    if (!doc_.contains("road_inputs")) return;
    const json& r = doc_["road_inputs"];
    if (!r.is_array()) {
      d_.error(file_, "/road_inputs", "", "road_inputs must be an array of {name, x, y}");
      return;
    }
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string ptr = "/road_inputs/" + std::to_string(i);
      if (!r[i].is_object() || !r[i].contains("name") || !r[i]["name"].is_string()) {
        d_.error(file_, ptr, "", "a road input must be {\"name\": NAME, \"x\": m, \"y\": m}");
        continue;
      }
      check_keys(r[i], {"name", "x", "y"}, file_, ptr, "", d_);
      VehicleRoadInput in;
      in.name = r[i]["name"].get<std::string>();
      const ParamValues v =
          read_fields({ParamSpec::real("x", "m", "contact x"), ParamSpec::real("y", "m", "contact y")}, r[i],
                      file_, ptr, "road input '" + in.name + "'", table_, d_);
      in.x = v.real("x");
      in.y = v.real("y");
      for (const auto& e : m.road_inputs)
        if (e.name == in.name) d_.error(file_, ptr + "/name", "", "duplicate road input '" + in.name + "'");
      m.road_inputs.push_back(in);
    }
  }

  void read_elements(VehicleModel& m) {
    if (!doc_.contains("elements")) return;
    const json& es = doc_["elements"];
    if (!es.is_array()) {
      d_.error(file_, "/elements", "", "elements must be an array");
      return;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < es.size(); ++i) {
      const json& e = es[i];
      const std::string ptr = "/elements/" + std::to_string(i);
      if (!e.is_object()) {
        d_.error(file_, ptr, "", "an element must be an object");
        continue;
      }
      const std::string name =
          e.contains("name") && e["name"].is_string() ? e["name"].get<std::string>() : "";
      const std::string type =
          e.contains("type") && e["type"].is_string() ? e["type"].get<std::string>() : "";
      const std::string label = type + " '" + name + "'";
      if (name.empty())
        d_.error(file_, ptr, "", "an element needs a non-empty string 'name'");
      else if (!names.insert(name).second)
        d_.error(file_, ptr + "/name", "", "duplicate element name '" + name + "'");
      const std::vector<std::string> types{"spring", "damper", "tyre"};
      if (type == "spring" || type == "damper") {
        const char* key = type == "spring" ? "stiffness" : "damping";
        check_keys(e, {"name", "type", "a", "b", key}, file_, ptr, label, d_);
        const ParamValues v =
            read_fields({ParamSpec::real(key, type == "spring" ? "N m^-1" : "N s m^-1", key).at_least(0)}, e,
                        file_, ptr, label, table_, d_);
        if (!e.contains("a") || !e.contains("b")) {
          d_.error(file_, ptr, label, "a " + type + " needs points \"a\" and \"b\"");
          continue;
        }
        const Eigen::VectorXd g = point(e["a"], ptr + "/a", label) - point(e["b"], ptr + "/b", label);
        (type == "spring" ? m.stiffness : m.damping) += v.real(key) * g * g.transpose();
      } else if (type == "tyre") {
        check_keys(e, {"name", "type", "point", "road", "stiffness", "damping"}, file_, ptr, label, d_);
        const ParamValues v = read_fields(
            {ParamSpec::real("stiffness", "N m^-1", "tyre stiffness").at_least(0),
             ParamSpec::real("damping", "N s m^-1", "tyre damping").with_default(0.0).at_least(0)},
            e, file_, ptr, label, table_, d_);
        if (!e.contains("point")) {
          d_.error(file_, ptr, label, "a tyre needs \"point\" (on a body) and \"road\" (a road input name)");
          continue;
        }
        VehicleTyre t;
        t.name = name;
        t.g = point(e["point"], ptr + "/point", label);
        t.stiffness = v.real("stiffness");
        t.damping = v.real("damping");
        const std::string road =
            e.contains("road") && e["road"].is_string() ? e["road"].get<std::string>() : "";
        std::vector<std::string> road_names;
        for (std::size_t r = 0; r < m.road_inputs.size(); ++r) {
          road_names.push_back(m.road_inputs[r].name);
          if (m.road_inputs[r].name == road) t.road = static_cast<int>(r);
        }
        if (t.road < 0) {
          d_.error(file_, ptr + "/road", label,
                   "road = " + show(e.value("road", json())) + " names no road input" +
                       did_you_mean(road, road_names) + "; road inputs: " + join(road_names));
          continue;
        }
        m.stiffness += t.stiffness * t.g * t.g.transpose();
        m.damping += t.damping * t.g * t.g.transpose();
        m.road_stiffness.col(t.road) += t.stiffness * t.g;
        m.road_damping.col(t.road) += t.damping * t.g;
        m.tyres.push_back(t);
      } else {
        d_.error(file_, ptr + "/type", label,
                 "type = " + show(e.value("type", json())) + " must be one of: " + join(types) +
                     (type.empty() ? "" : did_you_mean(type, types)));
      }
    }
  }

  void read_struts(VehicleModel& m) {
    if (!doc_.contains("struts")) return;
    const json& ss = doc_["struts"];
    if (!ss.is_array()) {
      d_.error(file_, "/struts", "", "struts must be an array of {name, body_point, axle_point}");
      return;
    }
    for (std::size_t i = 0; i < ss.size(); ++i) {
      const json& s = ss[i];
      const std::string ptr = "/struts/" + std::to_string(i);
      if (!s.is_object() || !s.contains("name") || !s["name"].is_string() || !s.contains("body_point") ||
          !s.contains("axle_point")) {
        d_.error(file_, ptr, "",
                 "a strut must be {\"name\": NAME, \"body_point\": point, \"axle_point\": point}");
        continue;
      }
      check_keys(s, {"name", "body_point", "axle_point"}, file_, ptr, "", d_);
      VehicleStrut st;
      st.name = s["name"].get<std::string>();
      const std::string label = "strut '" + st.name + "'";
      st.g = point(s["axle_point"], ptr + "/axle_point", label) -
             point(s["body_point"], ptr + "/body_point", label);
      if (s["body_point"].is_object()) {
        Diagnostics ignore;  // already reported by point()
        const ParamValues v = read_fields({ParamSpec::real("x", "m", "x").with_default(0.0),
                                           ParamSpec::real("y", "m", "y").with_default(0.0)},
                                          s["body_point"], file_, ptr, label, table_, ignore);
        st.x = v.real("x");
        st.y = v.real("y");
      }
      if (m.strut_index(st.name) >= 0)
        d_.error(file_, ptr + "/name", "", "duplicate strut '" + st.name + "'");
      if (st.g.isZero(0.0))
        d_.error(file_, ptr, label, "the strut's two points move together: its deflection is always zero");
      m.struts.push_back(st);
    }
  }

  void read_wheel_stations(VehicleModel& m) {
    if (!doc_.contains("wheel_stations")) return;
    const json& w = doc_["wheel_stations"];
    const std::string ptr = "/wheel_stations";
    if (!w.is_object() || !w.contains("corners") || !w["corners"].is_array() || w["corners"].size() != 6) {
      d_.error(file_, ptr, "",
               "wheel_stations must be {\"corners\": [6 x {\"strut\", \"tyre\"}] in the order "
               "fl, fr, ml, mr, rl, rr, \"a\", \"b\", \"b_wm\", \"b_wr\"}");
      return;
    }
    check_keys(w, {"corners", "a", "b", "b_wm", "b_wr"}, file_, ptr, "", d_);
    const ParamValues v = read_fields({ParamSpec::real("a", "m", "CG to front axle").greater_than(0),
                                       ParamSpec::real("b", "m", "CG to bogie pivot").greater_than(0),
                                       ParamSpec::real("b_wm", "m", "pivot to middle axle").greater_than(0),
                                       ParamSpec::real("b_wr", "m", "pivot to rear axle").greater_than(0)},
                                      w, file_, ptr, "wheel_stations", table_, d_);
    WheelStations& ws = m.wheel_stations;
    double lateral[6] = {0, 0, 0, 0, 0, 0};
    bool ok = true;
    for (std::size_t i = 0; i < 6; ++i) {
      const json& c = w["corners"][i];
      const std::string cp = ptr + "/corners/" + std::to_string(i);
      const std::string strut =
          c.is_object() && c.contains("strut") && c["strut"].is_string() ? c["strut"].get<std::string>() : "";
      const std::string tyre =
          c.is_object() && c.contains("tyre") && c["tyre"].is_string() ? c["tyre"].get<std::string>() : "";
      const int si = m.strut_index(strut);
      int ti = -1;
      for (std::size_t t = 0; t < m.tyres.size(); ++t)
        if (m.tyres[t].name == tyre) ti = static_cast<int>(t);
      if (si < 0 || ti < 0) {
        d_.error(file_, cp, "",
                 "a corner must name a strut and a tyre of this vehicle (strut = '" + strut + "', tyre = '" +
                     tyre + "')");
        ok = false;
        continue;
      }
      ws.struts.push_back(si);
      ws.tyres.push_back(ti);
      lateral[i] = std::abs(m.struts[si].y);
    }
    if (!ok) return;
    ws.a = v.real("a");
    ws.b = v.real("b");
    ws.b_wm = v.real("b_wm");
    ws.b_wr = v.real("b_wr");
    wheel_station_transforms(ws.a, ws.b, ws.b_wm, ws.b_wr, lateral, ws.f_tcm, ws.dv_tcm);
    ws.defined = true;
  }

  const json& doc_;
  std::string file_;
  const ParameterTable& table_;
  Diagnostics& d_;
  std::vector<std::string> dofs_;
  Eigen::MatrixXd mass_;
  Eigen::VectorXd gravity_;
  std::map<std::string, BodyKinematics> bodies_;

 public:
  std::vector<Eigen::VectorXd> axle_rolls_;
  const Eigen::VectorXd& gravity() const { return gravity_; }
};

}  // namespace

VehicleModel Vehicle::build() const {
  Diagnostics d;
  Reader reader(doc_, file_, parameters_, d);
  VehicleModel m = reader.read();
  d.throw_if_any();
  m.axle_rolls = reader.axle_rolls_;
  m.gravity_force = reader.gravity();
  m.parameters = parameters_;
  return m;
}

}  // namespace hydronet

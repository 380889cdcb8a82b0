#include <hydronet/vehicle/vehicle.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <optional>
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

// A body's motion: heave, pitch, roll of its reference point as linear maps of x.
struct BodyKinematics {
  std::string name, kind;
  double x0 = 0, y0 = 0;
  bool has_pitch = false, has_roll = false;
  Eigen::VectorXd heave, pitch, roll;
};

// The ranges of a vehicle's numbers, beyond every road vehicle with margin
// (the heaviest, a bucket-wheel excavator, is 1.4e7 kg; a steel block of 1 m^2
// by 2 cm is 1e13 N/m stiff), so that the assembled matrices (masses and
// stiffnesses times lever arms squared) stay finite and their eigenvalues
// computable, whatever the file says.
constexpr double kMaxCoordinate = 1e3;  // |x|, |y| [m]
constexpr double kMaxMass = 1e8;        // [kg]
constexpr double kMaxInertia = 1e10;    // [kg m^2]
constexpr double kMaxStiffness = 1e13;  // [N m^-1]
constexpr double kMaxHeight = 100.0;    // a height above the ground [m] (lateral block)
constexpr double kMaxDamping = 1e11;    // [N s m^-1]

ParamSpec coordinate(const std::string& name, const std::string& doc) {
  return ParamSpec::real(name, "m", doc).at_least(-kMaxCoordinate).at_most(kMaxCoordinate).typical(0.01, 50);
}
ParamSpec height(const std::string& name, const std::string& doc) {
  return ParamSpec::real(name, "m", doc).at_most(kMaxHeight).typical(0.05, 5);
}
ParamList::Builder<double> coordinate(ParamList& p, const std::string& name, const std::string& doc) {
  return p.real(name, "m", doc).at_least(-kMaxCoordinate).at_most(kMaxCoordinate).typical(0.01, 50);
}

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

// What a body kind's reader uses from the vehicle reader (the body at `ptr`,
// named `label` in messages).
class BodyContext {
 public:
  virtual ~BodyContext() = default;
  // Declares the DOF named by `name` (a string); its index, or -1 after an error.
  virtual int declare_dof(const json& name, const std::string& ptr) = 0;
  // z of a point {"body", "x", "y"} of an earlier body as a linear map of x.
  virtual Eigen::VectorXd point(const json& j, const std::string& ptr) = 0;
  virtual ParamValues fields(const std::vector<ParamSpec>& specs, const json& obj,
                             const std::string& ptr) = 0;
  virtual void check_body_keys(const json& obj, const std::vector<std::string>& allowed,
                               const std::string& ptr) = 0;
  virtual void error(const std::string& ptr, const std::string& message) = 0;
  virtual Eigen::VectorXd zero() const = 0;
  Eigen::VectorXd unit(int dof) const {  // e_dof; zero for a DOF that failed (-1)
    Eigen::VectorXd e = zero();
    if (dof >= 0) e[dof] = 1.0;
    return e;
  }
};

// One body kind, declared once: its keys with units, defaults and docs (the
// spec drives reading, messages and docs/vehicle.schema.json), and how it
// reads its DOFs (first pass) and its motion (second pass, once every earlier
// body is placed).
struct BodyKind {
  BodyKindSpec spec;
  Param<double> mass;
  std::optional<Param<double>> pitch_inertia, roll_inertia;
  using Declare = std::function<std::vector<int>(BodyContext&, const json& body, const std::string& ptr)>;
  Declare declare;
  std::function<BodyKinematics(BodyContext&, const json& body, const std::string& ptr,
                               const std::vector<int>& dof, const ParamValues& values)>
      motion;

  std::vector<std::string> keys() const {
    std::vector<std::string> k{"name", "kind"};
    for (const auto& p : spec.params) k.push_back(p.name);
    for (const auto& f : spec.fields) k.push_back(f.key);
    return k;
  }
};

const json& dof_name_schema() {
  static const json s = {
      {"type", "string"}, {"minLength", 1}, {"description", "a DOF name, unique in the vehicle"}};
  return s;
}

Param<double> declare_mass(ParamList& p, const std::string& where) {
  return p.real("mass", "kg", "mass, " + where)
      .with_default(0.0)
      .at_least(0)
      .at_most(kMaxMass)
      .typical(5, 1e5);
}
Param<double> declare_inertia(ParamList& p, const std::string& axis, const std::string& about) {
  return p.real(axis + "_inertia", "kg m^2", axis + " inertia about " + about)
      .with_default(0.0)
      .at_least(0)
      .at_most(kMaxInertia)
      .typical(0.1, 1e6);
}

// The first pass of a kind with a single DOF named by "dof"; `missing` is
// the message when it is absent.
BodyKind::Declare one_dof(const std::string& missing) {
  return [missing](BodyContext& c, const json& b, const std::string& ptr) {
    std::vector<int> dof{b.contains("dof") ? c.declare_dof(b["dof"], ptr + "/dof") : -1};
    if (!b.contains("dof")) c.error(ptr, missing);
    return dof;
  };
}

BodyKind rigid_kind() {
  BodyKind k;
  k.spec.name = "rigid";
  k.spec.summary = "A rigid body: heave, pitch and roll of its reference point (any subset as DOFs)";
  ParamList p;
  k.mass = declare_mass(p, "at the reference point");
  k.pitch_inertia = declare_inertia(p, "pitch", "the reference point");
  k.roll_inertia = declare_inertia(p, "roll", "the reference point");
  const Param<double> x = coordinate(p, "x", "reference point x0").with_default(0.0);
  const Param<double> y = coordinate(p, "y", "reference point y0").with_default(0.0);
  k.spec.params = p.specs();
  static const char* motions[3] = {"heave", "pitch", "roll"};
  json dofs = {{"type", "object"},
               {"minProperties", 1},
               {"additionalProperties", false},
               {"properties", json::object()}};
  for (const char* m : motions) dofs["properties"][m] = dof_name_schema();
  k.spec.fields = {
      {"dofs", true, "{\"heave\": NAME, \"pitch\": NAME, \"roll\": NAME}, any non-empty subset", dofs}};
  k.declare = [](BodyContext& c, const json& b, const std::string& ptr) {
    std::vector<int> dof{-1, -1, -1};
    if (!b.contains("dofs") || !b["dofs"].is_object() || b["dofs"].empty()) {
      c.error(ptr,
              "a rigid body needs \"dofs\": {\"heave\": NAME, \"pitch\": NAME, \"roll\": NAME} (any subset)");
      return dof;
    }
    c.check_body_keys(b["dofs"], {"heave", "pitch", "roll"}, ptr + "/dofs");
    for (int m = 0; m < 3; ++m)
      if (b["dofs"].contains(motions[m]))
        dof[m] = c.declare_dof(b["dofs"][motions[m]], ptr + "/dofs/" + motions[m]);
    return dof;
  };
  k.motion = [x, y](BodyContext& c, const json&, const std::string&, const std::vector<int>& dof,
                    const ParamValues& v) {
    BodyKinematics m;
    m.x0 = v[x];
    m.y0 = v[y];
    m.heave = c.unit(dof[0]);
    m.has_pitch = dof[1] >= 0;
    m.has_roll = dof[2] >= 0;
    m.pitch = c.unit(dof[1]);
    m.roll = c.unit(dof[2]);
    return m;
  };
  return k;
}

BodyKind axle_kind() {
  BodyKind k;
  k.spec.name = "axle";
  k.spec.summary = "A beam axle: two wheel-hop DOFs at y_left, y_right; its heave and roll follow";
  ParamList p;
  k.mass = declare_mass(p, "at the axle centre");
  k.roll_inertia = declare_inertia(p, "roll", "the axle centre");
  k.spec.params = p.specs();
  ParamList station_params;
  const Param<double> y = coordinate(station_params, "y", "wheel-station y");
  const std::vector<ParamSpec> side_specs = station_params.specs();
  json station = {{"type", "object"},
                  {"required", {"dof", "y"}},
                  {"additionalProperties", false},
                  {"properties", {{"dof", dof_name_schema()}, {"y", param_json_schema(side_specs[0])}}}};
  k.spec.fields = {
      {"left", true, "{\"dof\": NAME, \"y\": m}: the left hop DOF and its y (y points left)", station},
      {"right", true, "{\"dof\": NAME, \"y\": m}: the right hop DOF and its y", station}};
  k.declare = [](BodyContext& c, const json& b, const std::string& ptr) {
    std::vector<int> dof;
    for (const char* s : {"left", "right"}) {
      const std::string side = s;
      if (!b.contains(side) || !b[side].is_object() || !b[side].contains("dof")) {
        c.error(ptr, "an axle needs \"" + side + "\": {\"dof\": NAME, \"y\": m}");
        dof.push_back(-1);
      } else {
        c.check_body_keys(b[side], {"dof", "y"}, ptr + "/" + side);
        dof.push_back(c.declare_dof(b[side]["dof"], ptr + "/" + side + "/dof"));
      }
    }
    return dof;
  };
  k.motion = [y, side_specs](BodyContext& c, const json& b, const std::string& ptr,
                             const std::vector<int>& dof, const ParamValues&) {
    BodyKinematics m;
    m.heave = m.pitch = m.roll = c.zero();
    const double l = c.fields(side_specs, b.value("left", json::object()), ptr + "/left")[y];
    const double r = c.fields(side_specs, b.value("right", json::object()), ptr + "/right")[y];
    if (!(l > r)) {
      c.error(ptr + "/left/y", "left y = " + format_number(l) + " must exceed right y = " + format_number(r) +
                                   " (y points left)");
      return m;
    }
    // z(y) interpolates the two hops: heave and roll at the axle centre.
    m.y0 = 0.5 * (l + r);
    m.heave = 0.5 * (c.unit(dof[0]) + c.unit(dof[1]));
    m.roll = (c.unit(dof[0]) - c.unit(dof[1])) / (l - r);
    m.has_roll = true;
    return m;
  };
  return k;
}

BodyKind wheel_kind() {
  BodyKind k;
  k.spec.name = "wheel";
  k.spec.summary = "A wheel: one hop DOF; every point on it moves by the hop";
  ParamList p;
  k.mass = declare_mass(p, "moving with the hop");
  k.spec.params = p.specs();
  k.spec.fields = {{"dof", true, "the hop DOF", dof_name_schema()}};
  k.declare = one_dof("a wheel needs \"dof\": NAME");
  k.motion = [](BodyContext& c, const json&, const std::string&, const std::vector<int>& dof,
                const ParamValues&) {
    BodyKinematics m;
    m.heave = c.unit(dof[0]);
    m.pitch = m.roll = c.zero();
    return m;
  };
  return k;
}

BodyKind beam_kind() {
  BodyKind k;
  k.spec.name = "beam";
  k.spec.summary =
      "A walking beam pivoted on a parent body listed before it: its pitch DOF is the beam's absolute angle";
  ParamList p;
  k.mass = declare_mass(p, "at the pivot");
  k.pitch_inertia = declare_inertia(p, "pitch", "the pivot");
  k.spec.params = p.specs();
  ParamList piv;
  const Param<double> px = coordinate(piv, "x", "pivot x");
  const Param<double> py = coordinate(piv, "y", "pivot y").with_default(0.0);
  const std::vector<ParamSpec> pivot_specs = piv.specs();
  k.spec.fields = {
      {"pivot",
       true,
       "{\"body\": PARENT, \"x\": m, \"y\": m}: the pivot, a point of the parent (x required)",
       {{"allOf", json::array({{{"$ref", "#/definitions/point"}}, {{"required", {"body", "x"}}}})}}},
      {"dof", true, "the beam's pitch DOF: its absolute angle, positive front end up [rad]",
       dof_name_schema()}};
  k.declare = one_dof("a beam needs \"dof\": NAME (its pitch angle)");
  k.motion = [px, py, pivot_specs](BodyContext& c, const json& b, const std::string& ptr,
                                   const std::vector<int>& dof, const ParamValues&) {
    BodyKinematics m;
    m.heave = m.pitch = m.roll = c.zero();
    if (!b.contains("pivot") || !b["pivot"].is_object()) {
      c.error(ptr, "a beam needs \"pivot\": {\"body\": PARENT, \"x\": m, \"y\": m}");
      return m;
    }
    const Eigen::VectorXd pivot = c.point(b["pivot"], ptr + "/pivot");
    const ParamValues pv = c.fields(pivot_specs, b["pivot"], ptr + "/pivot");
    m.x0 = pv[px];
    m.y0 = pv[py];
    m.heave = pivot;
    m.pitch = c.unit(dof[0]);
    m.has_pitch = true;
    return m;
  };
  return k;
}

const std::vector<BodyKind>& kinds() {
  static const std::vector<BodyKind> all{rigid_kind(), axle_kind(), wheel_kind(), beam_kind()};
  return all;
}

const BodyKind* find_kind(const std::string& name) {
  for (const auto& k : kinds())
    if (k.spec.name == name) return &k;
  return nullptr;
}

// Standard gravity g [m s^-2] for the generalised gravity load.
constexpr double kStandardGravity = 9.80665;

class Reader final : public BodyContext {
 public:
  Reader(const json& doc, const std::string& file, const ParameterTable& table, Diagnostics& d)
      : doc_(doc), file_(file), table_(table), d_(d) {}

  VehicleModel read() {
    VehicleModel m;
    m.file = file_;
    if (!doc_.is_object()) {
      d_.error(file_, "", "", "a vehicle file must be a JSON object, got " + show_json(doc_));
      return m;
    }
    check_keys(doc_,
               {"$schema", "description", "parameters", "bodies", "elements", "road_inputs", "struts",
                "wheel_stations", "lateral"},
               file_, "", "", d_);
    if (doc_.contains("description") &&
        check_type(doc_["description"], JsonType::string, file_, "/description", d_, "description"))
      m.description = doc_["description"].get<std::string>();
    read_bodies();
    const int n = static_cast<int>(dofs_.size());
    m.dofs = dofs_;
    m.mass = mass_;
    m.dof_inertia = dof_inertia_;
    m.damping = Eigen::MatrixXd::Zero(n, n);
    m.stiffness = Eigen::MatrixXd::Zero(n, n);
    read_roads(m);
    m.road_stiffness = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(m.road_inputs.size()));
    m.road_damping = m.road_stiffness;
    read_elements(m);
    read_struts(m);
    read_wheel_stations(m);
    read_lateral(m);
    if (n == 0) d_.error(file_, "/bodies", "", "the vehicle has no degrees of freedom");
    check_finite(m);
    return m;
  }

  // Every number is in range, but lever arms can still be extreme (an axle
  // whose wheel stations are 1e-300 m apart): the assembled matrices must
  // be finite, or every solve gets NaN.
  void check_finite(const VehicleModel& m) {
    const std::pair<const char*, const Eigen::MatrixXd*> mats[] = {{"mass", &m.mass},
                                                                   {"stiffness", &m.stiffness},
                                                                   {"damping", &m.damping},
                                                                   {"road stiffness", &m.road_stiffness},
                                                                   {"road damping", &m.road_damping}};
    for (const auto& [what, mat] : mats)
      for (Eigen::Index j = 0; j < mat->cols(); ++j)
        for (Eigen::Index i = 0; i < mat->rows(); ++i)
          if (!std::isfinite((*mat)(i, j))) {
            d_.error(
                file_, "", "",
                std::string("the ") + what + " matrix entry of DOF '" + m.dofs[i] + "' is " +
                    format_number((*mat)(i, j)) +
                    ": the geometry gives an extreme lever arm (points or wheel stations almost together?)");
            return;
          }
  }

 private:
  Eigen::VectorXd zero() const override {
    return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dofs_.size()));
  }

  // BodyContext, for the body being read (its label in messages).
  int declare_dof(const json& v, const std::string& ptr) override {
    if (!v.is_string() || v.get<std::string>().empty()) {
      d_.error(file_, ptr, label_, "a DOF name must be a non-empty string, got " + show_json(v));
      return -1;
    }
    const std::string name = v.get<std::string>();
    for (const auto& existing : dofs_)
      if (existing == name) {
        d_.error(file_, ptr, label_, "DOF '" + name + "' is already declared by another body");
        return -1;
      }
    dofs_.push_back(name);
    return static_cast<int>(dofs_.size()) - 1;
  }
  Eigen::VectorXd point(const json& j, const std::string& ptr) override { return point(j, ptr, label_); }
  ParamValues fields(const std::vector<ParamSpec>& specs, const json& obj, const std::string& ptr) override {
    return read_fields(specs, obj, file_, ptr, label_, table_, d_);
  }
  void check_body_keys(const json& obj, const std::vector<std::string>& allowed,
                       const std::string& ptr) override {
    check_keys(obj, allowed, file_, ptr, label_, d_);
  }
  void error(const std::string& ptr, const std::string& message) override {
    d_.error(file_, ptr, label_, message);
  }

  // A body after the first pass: its kind and declared DOFs.
  struct PendingBody {
    const json* j;
    std::string ptr, label, name;
    const BodyKind* kind;
    std::vector<int> dof;
  };

  // Bodies in two passes: DOFs first (so every map has its final size), then
  // motion and inertia in order (a beam's parent comes before it).
  void read_bodies() {
    if (!doc_.contains("bodies") || !doc_["bodies"].is_array() || doc_["bodies"].empty()) {
      d_.error(file_, "/bodies", "", "bodies must be a non-empty array");
      return;
    }
    std::vector<PendingBody> pending;
    std::set<std::string> names{"ground"};
    const json& bodies = doc_["bodies"];
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (auto p = declare_body(bodies[i], "/bodies/" + std::to_string(i), names)) pending.push_back(*p);
    const int n = static_cast<int>(dofs_.size());
    mass_ = Eigen::MatrixXd::Zero(n, n);
    gravity_ = Eigen::VectorXd::Zero(n);
    dof_inertia_.assign(static_cast<std::size_t>(n), "");
    for (const auto& p : pending) place_body(p);
  }

  // First pass: name, kind, keys and DOFs of one body; nullopt when its kind is unknown.
  std::optional<PendingBody> declare_body(const json& b, const std::string& ptr,
                                          std::set<std::string>& names) {
    label_ = "";
    if (!b.is_object()) {
      d_.error(file_, ptr, "", "a body must be an object, got " + show_json(b));
      return std::nullopt;
    }
    PendingBody p{&b, ptr, "", "", nullptr, {}};
    p.name = b.contains("name") && b["name"].is_string() ? b["name"].get<std::string>() : "";
    if (p.name.empty())
      d_.error(file_, ptr, "", "a body needs a non-empty string 'name'");
    else if (!names.insert(p.name).second)
      d_.error(file_, ptr + "/name", "", "duplicate body name '" + p.name + "' ('ground' is reserved)");
    const std::string kind = b.contains("kind") && b["kind"].is_string() ? b["kind"].get<std::string>() : "";
    p.label = label_ = "body '" + p.name + "'";
    p.kind = find_kind(kind);
    if (!p.kind) {
      std::vector<std::string> known;
      for (const auto& k : kinds()) known.push_back(k.spec.name);
      d_.error(file_, ptr + "/kind", p.label,
               "kind = " + show_json(b.contains("kind") ? b["kind"] : json()) +
                   " must be one of: " + join(known) + (kind.empty() ? "" : did_you_mean(kind, known)));
      return std::nullopt;
    }
    check_body_keys(b, p.kind->keys(), ptr);
    p.dof = p.kind->declare(*this, b, ptr);
    return p;
  }

  // Second pass: the body's motion, its inertia in the coordinates it can
  // move in, and its gravity load.
  void place_body(const PendingBody& p) {
    label_ = p.label;
    const json& b = *p.j;
    const BodyKind& kind = *p.kind;
    const ParamValues v = fields(kind.spec.params, b, p.ptr);
    BodyKinematics k = kind.motion(*this, b, p.ptr, p.dof, v);
    k.name = p.name;
    k.kind = kind.spec.name;
    const double mass = v[kind.mass];
    std::string inertia = p.label + ": " + v.show(kind.mass);
    for (const auto& axis : {kind.pitch_inertia, kind.roll_inertia})
      if (axis) inertia += ", " + v.show(*axis);
    for (int dof : p.dof)
      if (dof >= 0) dof_inertia_[static_cast<std::size_t>(dof)] = inertia;
    mass_ += mass * k.heave * k.heave.transpose();
    add_rotary_inertia(p, v, kind.pitch_inertia, k.has_pitch, k.pitch, "pitch");
    add_rotary_inertia(p, v, kind.roll_inertia, k.has_roll, k.roll, "roll");
    bodies_[p.name] = k;
    body_mass_[p.name] = mass;
    if (kind.spec.name == "axle") axle_rolls_.push_back(k.roll);
    gravity_ -= kStandardGravity * mass * k.heave;
  }

  void add_rotary_inertia(const PendingBody& p, const ParamValues& v,
                          const std::optional<Param<double>>& inertia, bool has_dof,
                          const Eigen::VectorXd& map, const std::string& axis) {
    if (!inertia) return;
    if (has_dof)
      mass_ += v[*inertia] * map * map.transpose();
    else if (v[*inertia] > 0 && v.given(*inertia))
      d_.error(file_, p.ptr + "/" + inertia->name(), p.label,
               "the body has no " + axis + " DOF; remove " + inertia->name());
  }

  // z of a point {"body": NAME, "x": m, "y": m} as a linear map of x.
  Eigen::VectorXd point(const json& j, const std::string& ptr, const std::string& label) {
    if (!j.is_object() || !j.contains("body") || !j["body"].is_string()) {
      d_.error(file_, ptr, label,
               "a point must be {\"body\": NAME, \"x\": m, \"y\": m}, got " + show_json(j));
      return zero();
    }
    check_keys(j, {"body", "x", "y"}, file_, ptr, label, d_);
    const std::string body = j["body"].get<std::string>();
    const ParamValues v = read_fields(
        {coordinate("x", "point x").with_default(0.0), coordinate("y", "point y").with_default(0.0)}, j,
        file_, ptr, label, table_, d_);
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
      const ParamValues v = read_fields({coordinate("x", "contact x"), coordinate("y", "contact y")}, r[i],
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
            read_fields({ParamSpec::real(key, type == "spring" ? "N m^-1" : "N s m^-1", key)
                             .at_least(0)
                             .at_most(type == "spring" ? kMaxStiffness : kMaxDamping)
                             .typical(type == "spring" ? 1e3 : 1e2, type == "spring" ? 1e7 : 1e6)},
                        e, file_, ptr, label, table_, d_);
        if (!e.contains("a") || !e.contains("b")) {
          d_.error(file_, ptr, label, "a " + type + " needs points \"a\" and \"b\"");
          continue;
        }
        const Eigen::VectorXd g = point(e["a"], ptr + "/a", label) - point(e["b"], ptr + "/b", label);
        (type == "spring" ? m.stiffness : m.damping) += v.real(key) * g * g.transpose();
      } else if (type == "tyre") {
        check_keys(e, {"name", "type", "point", "road", "stiffness", "damping"}, file_, ptr, label, d_);
        const ParamValues v = read_fields({ParamSpec::real("stiffness", "N m^-1", "tyre stiffness")
                                               .at_least(0)
                                               .at_most(kMaxStiffness)
                                               .typical(1e4, 1e7),
                                           ParamSpec::real("damping", "N s m^-1", "tyre damping")
                                               .with_default(0.0)
                                               .at_least(0)
                                               .at_most(kMaxDamping)},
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
                   "road = " + show_json(e.value("road", json())) + " names no road input" +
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
                 "type = " + show_json(e.value("type", json())) + " must be one of: " + join(types) +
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
        const ParamValues v =
            read_fields({coordinate("x", "x").with_default(0.0), coordinate("y", "y").with_default(0.0)},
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

  // A body of `kind` named by obj["body"], or nullptr after an error.
  const BodyKinematics* lateral_body(const json& obj, const std::string& ptr, const std::string& kind) {
    const std::string name = obj.is_object() && obj.contains("body") && obj["body"].is_string()
                                 ? obj["body"].get<std::string>()
                                 : "";
    auto it = bodies_.find(name);
    if (it == bodies_.end() || it->second.kind != kind || (kind == "rigid" && !it->second.has_roll)) {
      d_.error(file_, ptr + "/body", "lateral",
               "body = " + show_json(obj.is_object() && obj.contains("body") ? obj["body"] : json()) +
                   " must name " + (kind == "rigid" ? "a rigid body with a roll DOF" : "an axle body"));
      return nullptr;
    }
    return &it->second;
  }

  // "lateral": {"sprung": {"body", "cg_height"}, "axles": [{"body", "cg_height",
  // "roll_centre_height"}]}: heights above the ground [m].
  void read_lateral(VehicleModel& m) {
    if (!doc_.contains("lateral")) return;
    const json& l = doc_["lateral"];
    const std::string ptr = "/lateral";
    if (!l.is_object() || !l.contains("sprung") || !l.contains("axles") || !l["axles"].is_array() ||
        l["axles"].empty()) {
      d_.error(
          file_, ptr, "lateral",
          "lateral must be {\"sprung\": {\"body\", \"cg_height\"}, \"axles\": [{\"body\", \"cg_height\", "
          "\"roll_centre_height\"}, ...]} (at least one axle)");
      return;
    }
    check_keys(l, {"sprung", "axles"}, file_, ptr, "lateral", d_);
    VehicleLateral& lat = m.lateral;
    const json& sp = l["sprung"];
    if (const BodyKinematics* b = lateral_body(sp, ptr + "/sprung", "rigid")) {
      check_keys(sp, {"body", "cg_height"}, file_, ptr + "/sprung", "lateral", d_);
      const ParamValues v =
          read_fields({height("cg_height", "sprung-mass CG above the ground").greater_than(0)}, sp, file_,
                      ptr + "/sprung", "lateral", table_, d_);
      lat.sprung_body = b->name;
      lat.sprung_roll = b->roll;
      lat.sprung_mass = body_mass_[b->name];
      lat.sprung_cg_height = v.real("cg_height");
    }
    std::set<int> claimed;
    for (std::size_t i = 0; i < l["axles"].size(); ++i) {
      const json& a = l["axles"][i];
      const std::string ap = ptr + "/axles/" + std::to_string(i);
      const BodyKinematics* b = lateral_body(a, ap, "axle");
      if (!b) continue;
      check_keys(a, {"body", "cg_height", "roll_centre_height"}, file_, ap, "lateral", d_);
      const ParamValues v =
          read_fields({height("cg_height", "unsprung CG above the ground (wheel radius)").greater_than(0),
                       height("roll_centre_height", "roll centre above the ground").at_least(-kMaxHeight)},
                      a, file_, ap, "lateral", table_, d_);
      VehicleLateralAxle ax;
      ax.body = b->name;
      ax.roll = b->roll;
      ax.mass = body_mass_[b->name];
      ax.cg_height = v.real("cg_height");
      ax.roll_centre_height = v.real("roll_centre_height");
      // The axle's tyres: contact points that move with this axle's DOFs only.
      for (std::size_t t = 0; t < m.tyres.size(); ++t) {
        const Eigen::VectorXd& g = m.tyres[t].g;
        bool on = !g.isZero(0.0);
        for (Eigen::Index j = 0; j < g.size() && on; ++j)
          if (g[j] != 0.0 && b->heave[j] == 0.0 && b->roll[j] == 0.0) on = false;
        if (!on || m.tyres[t].road < 0) continue;
        if (!claimed.insert(static_cast<int>(t)).second)
          d_.error(file_, ap, "lateral", "axle '" + ax.body + "' is listed twice");
        (m.road_inputs[static_cast<std::size_t>(m.tyres[t].road)].y >= 0 ? ax.left : ax.right)
            .push_back(static_cast<int>(t));
      }
      if (ax.left.empty() || ax.right.empty())
        d_.error(file_, ap, "lateral",
                 "axle '" + ax.body +
                     "' needs a tyre on each side (contact y >= 0 and y < 0) for its load transfer");
      lat.axles.push_back(ax);
    }
    lat.defined = !lat.sprung_body.empty() && !lat.axles.empty();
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
    const ParamValues v = read_fields({coordinate("a", "CG to front axle").greater_than(0),
                                       coordinate("b", "CG to bogie pivot").greater_than(0),
                                       coordinate("b_wm", "pivot to middle axle").greater_than(0),
                                       coordinate("b_wr", "pivot to rear axle").greater_than(0)},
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
  std::vector<std::string> dof_inertia_;
  std::map<std::string, BodyKinematics> bodies_;
  std::map<std::string, double> body_mass_;  // [kg]
  std::string label_;                        // the body being read, for BodyContext's messages

 public:
  std::vector<Eigen::VectorXd> axle_rolls_;
  const Eigen::VectorXd& gravity() const { return gravity_; }
};

}  // namespace

std::vector<BodyKindSpec> body_kind_specs() {
  std::vector<BodyKindSpec> out;
  for (const auto& k : kinds()) out.push_back(k.spec);
  return out;
}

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

// Linear vehicle models with mechanical ports, read from JSON
// (docs/vehicle-format.md).
//
// Kinematics: all motion is vertical and small. x forward [m], y to the LEFT
// [m], z up. A rigid body with heave z, pitch theta (nose up positive) and roll
// phi (left side up positive) about its reference point (x0, y0) moves a point
// (x, y) by  z_p = z + (x - x0) theta + (y - y0) phi.
// Body kinds: "rigid" (any of heave/pitch/roll as DOFs), "axle" (two wheel-hop
// DOFs at y_left, y_right; heave and roll follow), "wheel" (one hop DOF),
// "beam" (a walking beam pivoted on a parent body: its pitch DOF is the beam's
// absolute angle; its pivot moves with the parent).
// Every point displacement is a linear map of the DOF vector x: z_p = g_p^T x.
// Equation of motion: (s^2 M + s C + K) x = (K_w + s C_w) w - G^T f, w the road
// displacements at the tyre contacts, f the strut forces. Struts: compression
// delta = z_axle_point - z_body_point = G x (positive when the strut shortens);
// f pushes body and axle apart. Massless DOFs (zero mass and inertia) are
// allowed; analyses handle them exactly (no fudge mass).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/parameter.hpp>
#include <hydronet/vehicle/wheel_stations.hpp>

namespace hydronet {

struct VehicleRoadInput {
  std::string name;
  double x = 0.0, y = 0.0;  // contact point [m]
};

struct VehicleTyre {
  std::string name;
  int road = -1;         // index into road_inputs
  Eigen::VectorXd g;     // contact-point displacement map (n_dof)
  double stiffness = 0;  // [N m^-1]
  double damping = 0;    // [N s m^-1]
};

struct VehicleStrut {
  std::string name;
  Eigen::VectorXd g;        // delta = g^T x [m], compression positive
  double x = 0.0, y = 0.0;  // body point [m]
};

// The optional "lateral" block (docs/vehicle-format.md, Lateral load): the
// heights that say how a lateral acceleration loads the DOFs. The analyses
// turn it into a generalised force per unit a_y (core/analysis/lateral_load.hpp).
struct VehicleLateralAxle {
  std::string body;
  Eigen::VectorXd roll;           // the axle's roll angle map [rad per x]
  double mass = 0;                // unsprung mass [kg]
  double cg_height = 0;           // unsprung CG above the ground [m] (the wheel radius)
  double roll_centre_height = 0;  // where the body's lateral force enters the axle [m]
  std::vector<int> left, right;   // its tyres (indices into tyres) with contact y >= 0 / y < 0
};
struct VehicleLateral {
  bool defined = false;
  std::string sprung_body;
  Eigen::VectorXd sprung_roll;  // the sprung body's roll angle map [rad per x]
  double sprung_mass = 0;       // [kg]
  double sprung_cg_height = 0;  // above the ground [m]
  std::vector<VehicleLateralAxle> axles;
};

struct VehicleModel {
  std::string file;
  std::string description;
  std::vector<std::string> dofs;
  Eigen::MatrixXd mass, damping, stiffness;      // M, C, K (n x n)
  Eigen::MatrixXd road_stiffness, road_damping;  // K_w, C_w (n x n_road)
  std::vector<VehicleRoadInput> road_inputs;
  std::vector<VehicleTyre> tyres;
  std::vector<VehicleStrut> struts;
  WheelStations wheel_stations;             // optional (tri-axle trucks)
  std::vector<Eigen::VectorXd> axle_rolls;  // roll angle map of each "axle" body [rad per x]
  Eigen::VectorXd gravity_force;            // generalised gravity load, -g sum_b m_b heave_b [N, N m]
  VehicleLateral lateral;                   // optional heights for lateral acceleration
  ParameterTable parameters;
  // Per DOF, the fields of the body that declares it and give it inertia
  // ("body 'axle': mass = $m_u = 40, roll_inertia = $I_u = 0"), for messages.
  std::vector<std::string> dof_inertia;

  int num_dofs() const { return static_cast<int>(dofs.size()); }
  int dof_index(const std::string& name) const;  // -1 if none
  int strut_index(const std::string& name) const;
  Eigen::MatrixXd strut_matrix() const;  // G (n_strut x n)
  // Mass-free DOFs (row and column of M all zero).
  std::vector<int> massless_dofs() const;
};

// A body kind of vehicle files ("rigid", "axle", "wheel", "beam"), declared
// once in vehicle.cpp: its numeric keys (units, defaults, rules) and its
// structural keys (DOF names, points). The declaration drives reading, the
// messages and the generated docs/vehicle.schema.json.
struct BodyField {
  std::string key;
  bool required = true;
  std::string doc;
  nlohmann::json schema;  // JSON Schema of the value (may refer to #/definitions/point)
};
struct BodyKindSpec {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;  // numbers or "$NAME" expressions
  std::vector<BodyField> fields;
};
// Every body kind, in the order of the messages ("must be one of: ...").
std::vector<BodyKindSpec> body_kind_specs();

// Generated JSON Schemas (draft 7) of vehicle and system files:
// docs/vehicle.schema.json and docs/system.schema.json, printed by
// `hydronet components --vehicle-schema` and `--system-schema`.
nlohmann::json vehicle_schema();
nlohmann::json system_schema();

class Vehicle {
 public:
  static Vehicle load(const std::string& path);
  static Vehicle parse(const std::string& text, const std::string& file_label);
  void set(const std::string& name, double value);
  void set_from_string(const std::string& assignment);
  // Throws InputError with every problem found.
  VehicleModel build() const;
  const std::string& file() const { return file_; }
  const ParameterTable& parameters() const { return parameters_; }

 private:
  std::string file_;
  nlohmann::json doc_;
  ParameterTable parameters_;
};

}  // namespace hydronet

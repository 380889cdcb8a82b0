// A system joins a vehicle (mechanical ports) and, optionally, a netlist whose
// Cylinder struts attach to the vehicle's struts (docs/vehicle-format.md):
//   {"vehicle": "../vehicles/tri_axle_truck.json",
//    "netlist": "../circuits/roll_resistant_tri_axle.json",
//    "attach": {"strut_fl": "fl", ...},          netlist mechanical node -> vehicle strut
//    "parameters": {"P_W": 3.5e6},               overrides of netlist/vehicle parameters
//    "operating_point": {"speed_kmh": 72},
//    "modes": {"lumped_segments": 4}}
// A vehicle without a netlist is a valid system (a conventional suspension).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <hydronet/network/netlist.hpp>
#include <hydronet/network/network.hpp>
#include <hydronet/network/registry.hpp>
#include <hydronet/vehicle/vehicle.hpp>

namespace hydronet {

// How System::build realises its networks: the network options plus what only
// a system has.
struct SystemBuildOptions : BuildOptions {
  SystemBuildOptions() = default;
  SystemBuildOptions(const BuildOptions& network) : BuildOptions(network) {}  // NOLINT: implicit on purpose
  // Skip the lumped realisation, which only modes need: every other analysis
  // (frequency and random-road responses, stiffness, sweeps) uses the
  // frequency-domain network alone, and the lumped one costs a network of
  // lumped_segments per line.
  bool skip_lumped_network = false;
  // The options of an analysis that does not need the lumped network.
  static SystemBuildOptions frequency_domain(const BuildOptions& network = {});
};

struct OperatingPoint {
  double speed_kmh = 72.0;
  // The speeds a road vehicle can have [km/h]: from a creep (below it the
  // road's spatial frequencies f/v leave every road spectrum and the delays
  // between axles overflow) to above the land speed record (1228 km/h).
  static constexpr double min_speed_kmh = 0.1;
  static constexpr double max_speed_kmh = 1500.0;
  static bool valid_speed(double kmh) { return kmh >= min_speed_kmh && kmh <= max_speed_kmh; }
};

struct Attachment {
  std::string node;  // mechanical node of the netlist
  int strut = -1;    // index into VehicleModel::struts
};

// A loaded system with its models built (immutable).
struct SystemModel {
  std::string file;
  std::string description;
  VehicleModel vehicle;
  std::shared_ptr<const Network> network;         // frequency-domain network (may be null)
  std::shared_ptr<const Network> lumped_network;  // lumped realisation for modes (may be null)
  std::vector<Attachment> attachments;            // one per netlist mechanical node
  OperatingPoint operating_point;
  int lumped_segments = 4;
  bool has_network() const { return network != nullptr; }
  std::vector<std::string> strut_nodes() const;
};

class System {
 public:
  static System load(const std::string& path);
  // Overrides a parameter of the netlist and/or the vehicle (whichever defines it).
  void set(const std::string& name, double value);
  void set_from_string(const std::string& assignment);
  // Lumped segments per distributed line for modal analysis, 1 ..
  // kMaxLumpedSegments (limits.hpp); InputError (field "lumped_segments") outside.
  void set_lumped_segments(int n);
  // options.lossless: the network without its resistances (undamped modes);
  // options.rigid_fluid: ideal lines, no fluid compliance (the paper's lumped
  // incompressible limit).
  // distributed_as_lumped_segments is ignored: the lumped network uses the
  // system's own segment count.
  SystemModel build(const Registry& registry, const SystemBuildOptions& options = {}) const;
  SystemModel build(const Registry& registry, bool lossless) const {
    BuildOptions o;
    o.lossless = lossless;
    return build(registry, o);
  }
  const std::string& file() const { return file_; }
  // Every file read: the system file, the vehicle, the netlist and its includes.
  std::vector<std::string> files() const;
  bool has_netlist() const { return netlist_.has_value(); }
  const Netlist* netlist() const { return netlist_ ? &*netlist_ : nullptr; }
  const Vehicle& vehicle() const { return vehicle_; }

 private:
  std::string file_;
  std::string description_;
  Vehicle vehicle_;
  std::optional<Netlist> netlist_;
  std::vector<std::pair<std::string, std::string>> attach_;  // node, vehicle strut name
  OperatingPoint op_;
  int lumped_segments_ = 4;
};

}  // namespace hydronet

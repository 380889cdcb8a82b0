// The interface every component implements, and the stamping tools it uses.
//
// Formulation: modified nodal analysis. The unknowns are the across variables of
// the nodes (pressure p [Pa] of hydraulic nodes) plus internal unknowns that a
// component declares (a branch flow q [m^3 s^-1] of a series element, the
// pressure of an internal node of a segmented line). Row i of the system is the
// balance at unknown i:
//     sum over components of the through variable INTO the component = injection,
// so Y(s) x = b with b the flow injected INTO the network at each node.
//
// Life cycle (the ngspice pattern): at setup() a component names its internal
// unknowns and reserves the matrix entries it will write (SetupContext::entry);
// the pattern is then fixed. At each complex frequency s the network zeroes the
// values and every component adds its contributions through Stamp into the
// reserved slots. Nothing is allocated per frequency.
#pragma once

#include <array>
#include <complex>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hydronet {

using cplx = std::complex<double>;

// Index of an unknown; kGround (-1) is the reference (tank): its row and column
// are dropped.
constexpr int kGround = -1;

enum class Domain { Hydraulic, Mechanical };

// What an internal unknown is (for names in messages and for analyses).
enum class UnknownKind { Pressure, Flow, Displacement, Force };

class SetupContext {
 public:
  virtual ~SetupContext() = default;
  // Unknown of the node that the component's i-th declared port connects to
  // (kGround for the reference node).
  virtual int port(std::size_t i) const = 0;
  // A new internal unknown, named "<component>.<suffix>" in messages.
  virtual int add_unknown(const std::string& suffix, UnknownKind kind) = 0;
  // Reserves matrix entry (row, col); returns its slot id, or -1 when either
  // index is kGround (writes to -1 are ignored).
  virtual int entry(int row, int col) = 0;
};

// The matrix entries one component writes, addressed by local indices into
// its unknowns u (its ports in declaration order, then its internal unknowns),
// so no slot integer is kept by hand. reserve() takes the stencil once at
// setup; operator()(i, j) is the slot of (u[i], u[j]), -1 when not reserved
// or on the reference (writes to -1 are ignored).
template <std::size_t N>
class LocalEntries {
 public:
  using Stencil = std::initializer_list<std::pair<std::size_t, std::size_t>>;
  LocalEntries() { slot_.fill(-1); }
  void reserve(SetupContext& ctx, const std::array<int, N>& u, Stencil stencil) {
    unknown_ = u;
    for (const auto& [i, j] : stencil) slot_[i * N + j] = ctx.entry(u[i], u[j]);
  }
  // Every entry of the N x N block (row by row).
  void reserve_all(SetupContext& ctx, const std::array<int, N>& u) {
    unknown_ = u;
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < N; ++j) slot_[i * N + j] = ctx.entry(u[i], u[j]);
  }
  int operator()(std::size_t i, std::size_t j) const { return slot_[i * N + j]; }
  // The network unknown of local index i (kGround for the reference): the row
  // a time-domain law adds to and the state it reads (LawState).
  int unknown(std::size_t i) const { return unknown_[i]; }

 private:
  std::array<int, N * N> slot_;
  std::array<int, N> unknown_{};
};

// Adds complex values into reserved slots (one frequency).
class Stamp {
 public:
  Stamp(cplx* values, const int* slot_to_value) : values_(values), map_(slot_to_value) {}
  void add(int slot, cplx v) {
    if (slot >= 0) values_[map_[slot]] += v;
  }
  cplx* values() const { return values_; }
  const int* map() const { return map_; }

 private:
  cplx* values_;
  const int* map_;
};

// Adds the two parts of y = g + s c. Targets either one frequency (complex
// values) or the real matrices G and C of a lumped realisation (G + sC) x = b.
// Lumped components write their stamp once, against this class, and it serves
// both the frequency solve and modal analysis.
class GCStamp {
 public:
  GCStamp(cplx s, cplx* values, const int* map) : s_(s), cvals_(values), map_(map) {}
  GCStamp(double* g_values, double* c_values, const int* map)
      : gvals_(g_values), cvals_real_(c_values), map_(map) {}
  void g(int slot, double v) {
    if (slot < 0) return;
    if (cvals_)
      cvals_[map_[slot]] += v;
    else
      gvals_[map_[slot]] += v;
  }
  void c(int slot, double v) {
    if (slot < 0) return;
    if (cvals_)
      cvals_[map_[slot]] += s_ * v;
    else
      cvals_real_[map_[slot]] += v;
  }

 private:
  cplx s_{};
  cplx* cvals_ = nullptr;
  double* gvals_ = nullptr;
  double* cvals_real_ = nullptr;
  const int* map_;
};

// Right-hand side of independent sources: b[row] += v.
class SourceStamp {
 public:
  explicit SourceStamp(cplx* rhs) : rhs_(rhs) {}
  void add(int row, cplx v) {
    if (row >= 0) rhs_[row] += v;
  }

 private:
  cplx* rhs_;
};

// A time-domain law's view of the network at time t [s]: the deviations u from
// the operating point of every network unknown and their rates u' (indexed by
// unknown; the reference reads 0).
class LawState {
 public:
  LawState(double t, const double* u, const double* du) : t_(t), u_(u), du_(du) {}
  double time() const { return t_; }
  double u(int unknown) const { return unknown >= 0 ? u_[unknown] : 0.0; }
  double du(int unknown) const { return unknown >= 0 ? du_[unknown] : 0.0; }

 private:
  double t_;
  const double* u_;
  const double* du_;
};

// Residual rows of a time-domain law: r[row] += v (the reference is dropped).
class LawResidual {
 public:
  explicit LawResidual(double* r) : r_(r) {}
  void add(int row, double v) {
    if (row >= 0) r_[row] += v;
  }

 private:
  double* r_;
};

// How a component connects its ports, for the structural check that every
// node has a path to the reference (a floating sub-network is singular).
struct Topology {
  bool joins_ports = true;           // its ports are connected through it
  bool shunts_to_reference = false;  // it has a compliance/path to the reference
};

// One fluid chamber of a transducer: the chamber at the component's port
// `hydraulic_port` changes volume by -area * delta when the mechanical port
// compresses by delta [m], and its gauge pressure p adds area * p to the port
// force f [N]. area [m^2] is signed: > 0 for a chamber that shrinks on
// compression (a cylinder's top), < 0 for one that grows (its bottom).
struct PistonArea {
  std::size_t hydraulic_port = 0;
  double area = 0.0;
};

// The gas charge of an accumulator at its fluid port `port`, for the static
// equilibrium (analysis/equilibrium.hpp). Pressures absolute [Pa], volumes
// [m^3]. The gas follows p V^gamma = P_W V_W^gamma through its working point,
// V_W the mean gas volume of its gas law (accumulator_mean_gas_volume).
struct GasCharge {
  std::size_t port = 0;
  double precharge_pressure = 0.0, precharge_volume = 0.0, working_pressure = 0.0;
  double polytropic_index = 1.4;
  bool polytropic_law = false;
};

// One two-terminal element of a component's Y(s), between the network
// unknowns a and b (pressures; kGround for the reference), with the flow q from
// a to b. `series`: p_a - p_b = (constant + s per_s) q, an impedance [Pa s m^-3]
// (a valve R, an inertance s L). Otherwise q = (constant + s per_s)(p_a - p_b),
// an admittance [m^3 s^-1 Pa^-1] (a volume's s V/beta, a linearised valve's
// conductance). A zero impedance is an ideal connection, a zero admittance no
// connection. Used by the series-parallel reduction (network/series_parallel.hpp).
struct TwoTerminalElement {
  int a = kGround, b = kGround;
  bool series = true;
  double constant = 0.0, per_s = 0.0;
};

class Component {
 public:
  Component(std::string type, std::string name) : type_(std::move(type)), name_(std::move(name)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& type() const { return type_; }
  const std::string& name() const { return name_; }
  std::string label() const { return type_ + " '" + name_ + "'"; }

  virtual void setup(SetupContext& ctx) = 0;
  // Adds Y(s) into the reserved slots. Must not allocate.
  virtual void stamp(cplx s, Stamp& out) const = 0;
  // Lumped components add G and C here and return true; the default stamp of
  // LumpedComponent is built on it. Distributed elements return false.
  virtual bool stamp_gc(GCStamp& out) const {
    (void)out;
    return false;
  }
  // Independent sources add their excitation; the impedance analysis skips this
  // (flow sources open, pressure sources shorted).
  virtual void stamp_source(SourceStamp& out) const { (void)out; }
  virtual bool is_source() const { return false; }
  virtual Topology topology() const { return {}; }
  // Transducers (a piston between fluid chambers and a mechanical port) list,
  // for their port `port` of the Mechanical domain, the hydraulic ports it
  // couples to (PistonArea); empty for every other port and component. Lets
  // analyses form closed-form checks without knowing the concrete type.
  virtual std::vector<PistonArea> piston_areas(std::size_t port) const {
    (void)port;
    return {};
  }
  // Gas-charged accumulators give their charge; every other component none.
  virtual std::optional<GasCharge> gas_charge() const { return std::nullopt; }
  // When the component's Y(s), with its independent sources zeroed (a flow
  // source open, a pressure source shorted), is exactly a set of two-terminal
  // elements: appends them (in terms of network unknowns, valid after setup)
  // and returns true. The default, false, is for everything else (distributed
  // lines, transducers): their networks keep the sparse solve.
  virtual bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const {
    (void)out;
    return false;
  }

  // Nonlinear components (issue 16): the time-domain law F(u_op + u, u') of
  // their rows, whose derivatives at the operating point are their own
  // stamp_gc (G = dF/du, C = dF/du'), so the frequency domain is its
  // linearisation. A transient with TransientOptions::model "nonlinear" adds
  //   F(u_op + u, u') - F(u_op, 0) - (G u + C u')
  // to the linear DAE: linear and nonlinear components mix, and the
  // zero-amplitude limit is the linear model exactly. Only components with a
  // law override these (has_law() true); the slots they write are the ones
  // they reserved at setup, each kept in the DAE's pattern.
  virtual bool has_law() const { return false; }
  // Adds F(u_op + u, u') - F(u_op, 0) on the component's rows. Outside the
  // law's domain (a gas volume <= 0, ...) returns false and says, in
  // `failure`, which component and state (allocates only then). Must not
  // allocate otherwise.
  virtual bool law_residual(const LawState& state, LawResidual& out, std::string* failure) const {
    (void)state, (void)out, (void)failure;
    return true;
  }
  // Adds dF/du (g) and dF/du' (c) at `state` into the reserved slots.
  virtual void law_jacobian(const LawState& state, GCStamp& out) const { (void)state, (void)out; }

 private:
  std::string type_;
  std::string name_;
};

// A component whose admittance is exactly G + sC.
class LumpedComponent : public Component {
 public:
  using Component::Component;
  void stamp(cplx s, Stamp& out) const final;
  bool stamp_gc(GCStamp& out) const override = 0;
};

}  // namespace hydronet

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

#include <complex>
#include <memory>
#include <string>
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

// How a component connects its ports, for the structural check that every
// node has a path to the reference (a floating sub-network is singular).
struct Topology {
  bool joins_ports = true;           // its ports are connected through it
  bool shunts_to_reference = false;  // it has a compliance/path to the reference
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

 private:
  std::string type_;
  std::string name_;
};

// Implemented by components that act on a mechanical strut through piston
// areas (Cylinder), so analyses can form closed-form checks without knowing
// the concrete type.
class StrutActuator {
 public:
  virtual ~StrutActuator() = default;
  virtual double area_top() const = 0;     // S_top [m^2], chamber shrinking on compression
  virtual double area_bottom() const = 0;  // S_bottom [m^2]
};

// A component whose admittance is exactly G + sC.
class LumpedComponent : public Component {
 public:
  using Component::Component;
  void stamp(cplx s, Stamp& out) const final;
  bool stamp_gc(GCStamp& out) const override = 0;
};

}  // namespace hydronet

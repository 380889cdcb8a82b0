#include <hydronet/analysis/transient.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <hydronet/analysis/handling.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/vehicle/outputs.hpp>

namespace hydronet {

namespace {

// What a state is, for its absolute tolerance and its name in messages.
enum class StateKind { Displacement, Velocity, Pressure, Flow, Force };

double typical_size(StateKind k) {
  switch (k) {
    case StateKind::Displacement:
      return 1e-2;  // m or rad
    case StateKind::Velocity:
      return 1e-1;  // m s^-1 or rad s^-1
    case StateKind::Pressure:
      return 1e5;  // Pa
    case StateKind::Flow:
      return 1e-4;  // m^3 s^-1
    case StateKind::Force:
      return 1e3;  // N
  }
  return 1.0;
}

// One input signal u_k(t) and the columns it drives: r += b0 u + b1 u'.
struct InputColumn {
  std::vector<std::pair<int, double>> b0, b1;
  std::function<double(double, double*)> signal;  // value, rate
};

// One output: sum of coefficients on y and y' plus the inputs' values and rates,
// or a tyre contact's load or lift flag, or an axle's load transfer ratio.
struct OutputRow {
  std::string name, unit;
  std::vector<std::pair<int, double>> y, yp;
  std::vector<std::pair<int, double>> u0, u1;  // input column, coefficient
  int contact = -1;                            // LinearDae::contacts: its load (0 while lifted)
  bool lift_flag = false;                      // ... or 1 while it is lifted, else 0
  std::vector<int> left, right;                // contacts: (sum right - sum left) / (sum right + sum left)
};

// A tyre's contact with the road: its total load
//   N = N_0 + k_t (w - g^T x) + c_t (w' - g^T x')
// as coefficients on the states and its road input. With lift-off, while the
// tyre is lifted the residual carries N_0 + (nothing) instead of its linear
// force: rows += g N (the linear rows hold -g (N - N_0)), Jacobian += g dN/dy.
struct Contact {
  std::string tyre;
  double n0 = 0;                                       // static load [N]
  int road = -1;                                       // input column of the road under it
  double k = 0, c = 0;                                 // [N m^-1], [N s m^-1]
  std::vector<std::pair<int, double>> y, yp;           // dN/dy, dN/dy'
  std::vector<std::pair<int, double>> rows;            // (row, g_i): where the force acts
  std::vector<std::pair<std::size_t, double>> ja, je;  // Jacobian positions: += ja + c_j je while lifted
};

// The nonlinear laws of a network's components (TransientOptions::model
// "nonlinear"), evaluated on the network's unknowns and scattered to the DAE.
// Per law position k (a pattern position of the network that a law component
// reserved): its network row and column, the component's linear g and c there
// (subtracted: the linear DAE already holds them) and the DAE entries it lands
// on with their coefficients (one for a plain column; G_a for a strut node,
// whose deviation is sum G_a x).
struct NetworkLaws {
  const Network* net = nullptr;
  std::vector<const Component*> comps;
  std::vector<int> col;                                    // network unknown -> DAE state, -1 for strut nodes
  std::vector<std::vector<std::pair<int, double>>> strut;  // strut node -> (x state, coefficient)
  std::vector<int> row_of;                                 // network row -> DAE row
  std::vector<int> pos, pos_row, pos_col;
  std::vector<double> g_lin, c_lin;
  std::vector<std::vector<std::pair<int, double>>> target;  // law position -> (DAE (row, col) index, coef)
  std::vector<std::vector<std::pair<std::size_t, double>>> nnz;  // law position -> (DAE value index, coef)
  bool active() const { return !comps.empty(); }
};

// The linear DAE E y' + A y = r(t) on one compressed-column pattern.
struct LinearDae {
  int n = 0;
  std::vector<sunindextype> col_ptr, row_idx;
  std::vector<double> e, a;
  std::vector<StateKind> kind;
  std::vector<std::string> state_name;
  std::vector<InputColumn> inputs;
  std::vector<double> breakpoints;  // [s]
  NetworkLaws laws;
  std::map<std::string, int> settable;  // initial-condition names -> state
  std::vector<Contact> contacts;        // one per tyre when its static load is known
  bool lift_off = false;                // contacts may leave the road (TransientOptions::tyre_lift_off)

  // Entries gathered before the pattern is fixed.
  std::map<std::pair<int, int>, std::pair<double, double>> pending;  // (col, row) -> (e, a)
  int add_state(StateKind k, std::string name) {
    kind.push_back(k);
    state_name.push_back(std::move(name));
    return n++;
  }
  void add_e(int row, int col, double v) {
    if (row >= 0 && col >= 0 && v != 0.0) pending[{col, row}].first += v;
  }
  void add_a(int row, int col, double v) {
    if (row >= 0 && col >= 0 && v != 0.0) pending[{col, row}].second += v;
  }
  // An entry in the pattern even when its linear value is 0 (a law writes it).
  void reserve(int row, int col) {
    if (row >= 0 && col >= 0) pending[{col, row}];
  }
  std::vector<std::pair<int, int>> law_entries;  // (row, col) of NetworkLaws::target
  std::size_t position(int row, int col) const {
    for (auto p = col_ptr[static_cast<std::size_t>(col)]; p < col_ptr[static_cast<std::size_t>(col) + 1]; ++p)
      if (row_idx[static_cast<std::size_t>(p)] == row) return static_cast<std::size_t>(p);
    throw std::logic_error("transient: a contact's Jacobian entry is not in the pattern");
  }
  void finish() {
    col_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
    for (const auto& [rc, v] : pending) {
      ++col_ptr[static_cast<std::size_t>(rc.first) + 1];
      row_idx.push_back(rc.second);
      e.push_back(v.first);
      a.push_back(v.second);
    }
    for (int j = 0; j < n; ++j) col_ptr[j + 1] += col_ptr[j];
    pending.clear();
    laws.nnz.assign(laws.target.size(), {});
    for (std::size_t k = 0; k < laws.target.size(); ++k)
      for (const auto& [e_idx, coef] : laws.target[k]) {
        const auto [row, col] = law_entries[static_cast<std::size_t>(e_idx)];
        const auto first = row_idx.begin() + col_ptr[col], last = row_idx.begin() + col_ptr[col + 1];
        laws.nnz[k].emplace_back(
            static_cast<std::size_t>(std::lower_bound(first, last, row) - row_idx.begin()), coef);
      }
  }
  bool differential(int j) const {
    for (auto p = col_ptr[j]; p < col_ptr[j + 1]; ++p)
      if (e[static_cast<std::size_t>(p)] != 0.0) return true;
    return false;
  }
};

// Scratch of one run, reached from IDA's callbacks.
struct Run {
  const LinearDae* dae;
  std::vector<double> u, du;  // input values and rates at the last evaluation
  std::string last_error;
  // The laws' workspace on the network's unknowns (sized once: no allocation per call).
  std::vector<double> net_u, net_du, net_r, net_g, net_c;
  std::string law_failure;  // the last law that refused its state (empty after a good evaluation)
  void inputs_at(double t) {
    for (std::size_t k = 0; k < dae->inputs.size(); ++k) u[k] = dae->inputs[k].signal(t, &du[k]);
  }
  // The network's deviations and rates from the DAE state (strut nodes: sum G_a x).
  void gather(const double* y, const double* dy) {
    const NetworkLaws& L = dae->laws;
    for (std::size_t i = 0; i < L.col.size(); ++i) {
      if (L.col[i] >= 0) {
        net_u[i] = y[L.col[i]];
        net_du[i] = dy[L.col[i]];
        continue;
      }
      double v = 0, dv = 0;
      for (const auto& [xc, coef] : L.strut[i]) v += coef * y[xc], dv += coef * dy[xc];
      net_u[i] = v;
      net_du[i] = dv;
    }
  }
  // r += F(u_op + u, u') - F(u_op, 0) - (G u + C u') of every law; false when
  // a law refuses its state (law_failure says why).
  bool add_laws(double t, const double* y, const double* dy, double* r) {
    const NetworkLaws& L = dae->laws;
    gather(y, dy);
    std::fill(net_r.begin(), net_r.end(), 0.0);
    const LawState state(t, net_u.data(), net_du.data());
    LawResidual out(net_r.data());
    for (const Component* c : L.comps)
      if (!c->law_residual(state, out, &law_failure)) return false;
    for (std::size_t k = 0; k < L.pos.size(); ++k) {
      const auto col = static_cast<std::size_t>(L.pos_col[k]);
      net_r[static_cast<std::size_t>(L.pos_row[k])] -= L.g_lin[k] * net_u[col] + L.c_lin[k] * net_du[col];
    }
    for (std::size_t i = 0; i < net_r.size(); ++i)
      if (L.row_of[i] >= 0) r[L.row_of[i]] += net_r[i];
    law_failure.clear();
    return true;
  }
  // jac += (dF/du - G) + cj (dF/du' - C) of every law, on the DAE's columns.
  void add_law_jacobian(double t, double cj, const double* y, const double* dy, double* v) {
    const NetworkLaws& L = dae->laws;
    gather(y, dy);
    std::fill(net_g.begin(), net_g.end(), 0.0);
    std::fill(net_c.begin(), net_c.end(), 0.0);
    const LawState state(t, net_u.data(), net_du.data());
    GCStamp out = L.net->real_stamp(net_g.data(), net_c.data());
    for (const Component* c : L.comps) c->law_jacobian(state, out);
    for (std::size_t k = 0; k < L.pos.size(); ++k) {
      const auto p = static_cast<std::size_t>(L.pos[k]);
      const double val = (net_g[p] - L.g_lin[k]) + cj * (net_c[p] - L.c_lin[k]);
      for (const auto& [q, coef] : L.nnz[k]) v[q] += coef * val;
    }
  }
  std::vector<char> lifted;  // per contact
  // A contact's total load N [N] (as if on the ground) at y, y' and the last inputs.
  double load(const Contact& c, const double* y, const double* yp) const {
    double n = c.n0 + c.k * u[static_cast<std::size_t>(c.road)] + c.c * du[static_cast<std::size_t>(c.road)];
    for (const auto& [j, a] : c.y) n += a * y[j];
    for (const auto& [j, a] : c.yp) n += a * yp[j];
    return n;
  }
};

int residual(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* data) {
  Run& run = *static_cast<Run*>(data);
  const LinearDae& d = *run.dae;
  const double* y = N_VGetArrayPointer(yy);
  const double* dy = N_VGetArrayPointer(yp);
  double* r = N_VGetArrayPointer(rr);
  std::fill(r, r + d.n, 0.0);
  for (int j = 0; j < d.n; ++j)
    for (auto p = d.col_ptr[j]; p < d.col_ptr[j + 1]; ++p) {
      const auto q = static_cast<std::size_t>(p);
      r[d.row_idx[q]] += d.e[q] * dy[j] + d.a[q] * y[j];
    }
  run.inputs_at(t);
  for (std::size_t k = 0; k < d.inputs.size(); ++k) {
    for (const auto& [row, b] : d.inputs[k].b0) r[row] -= b * run.u[k];
    for (const auto& [row, b] : d.inputs[k].b1) r[row] -= b * run.du[k];
  }
  // Lift-off: a lifted tyre's linear force replaced by none.
  for (std::size_t c = 0; c < d.contacts.size(); ++c)
    if (run.lifted[c]) {
      const double n = run.load(d.contacts[c], y, dy);
      for (const auto& [row, g] : d.contacts[c].rows) r[row] += g * n;
    }
  // A law outside its domain ends the run (an unrecoverable error). As a
  // recoverable one, IDA would creep up to the limit in ever smaller steps.
  if (d.laws.active() && !run.add_laws(t, y, dy, r)) return -1;
  return 0;
}

// Lift-off events: each contact's load, which falls through zero as it lifts
// and rises through zero as it lands.
int contact_roots(sunrealtype t, N_Vector yy, N_Vector yp, sunrealtype* gout, void* data) {
  Run& run = *static_cast<Run*>(data);
  run.inputs_at(t);
  for (std::size_t c = 0; c < run.dae->contacts.size(); ++c)
    gout[c] = run.load(run.dae->contacts[c], N_VGetArrayPointer(yy), N_VGetArrayPointer(yp));
  return 0;
}

int jacobian(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yp, N_Vector, SUNMatrix jac, void* data,
             N_Vector, N_Vector, N_Vector) {
  Run& run = *static_cast<Run*>(data);
  const LinearDae& d = *run.dae;
  sunindextype* cp = SUNSparseMatrix_IndexPointers(jac);
  sunindextype* ri = SUNSparseMatrix_IndexValues(jac);
  double* v = SUNSparseMatrix_Data(jac);
  std::copy(d.col_ptr.begin(), d.col_ptr.end(), cp);
  std::copy(d.row_idx.begin(), d.row_idx.end(), ri);
  for (std::size_t q = 0; q < d.e.size(); ++q) v[q] = d.a[q] + cj * d.e[q];
  if (d.laws.active()) run.add_law_jacobian(t, cj, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), v);
  for (std::size_t c = 0; c < d.contacts.size(); ++c)
    if (run.lifted[c]) {
      for (const auto& [q, a] : d.contacts[c].ja) v[q] += a;
      for (const auto& [q, e] : d.contacts[c].je) v[q] += cj * e;
    }
  return 0;
}

void error_handler(int, const char* module, const char* function, char* msg, void* data) {
  static_cast<Run*>(data)->last_error = std::string(module) + " " + function + ": " + msg;
}

// RAII for the SUNDIALS objects of one run.
struct Sundials {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  Sundials() {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  ~Sundials() {
    if (mem) IDAFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    for (N_Vector v : {y, yp, id, atol})
      if (v) N_VDestroy(v);
    SUNContext_Free(&ctx);
  }
  Sundials(const Sundials&) = delete;
  Sundials& operator=(const Sundials&) = delete;
};

void check_ida(int flag, const char* call, const Run& run) {
  if (flag < 0)
    throw std::runtime_error(std::string("transient: ") + call + " failed (" + std::to_string(flag) + ")" +
                             (run.last_error.empty() ? "" : ": " + run.last_error));
}

// The states set by TransientOptions::initial ("NAME=VALUE": a deviation from
// the operating point in SI units), as (state, value).
std::vector<std::pair<int, double>> initial_states(const LinearDae& dae,
                                                   const std::vector<std::string>& specs) {
  std::vector<std::pair<int, double>> out;
  std::set<int> seen;
  for (const auto& spec : specs) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError::for_field("initial",
                                  "'" + spec +
                                      "': expected NAME=VALUE (NAME a state such as pressure.NODE, "
                                      "flow.UNKNOWN or a DOF; VALUE in SI units)");
    const std::string name = spec.substr(0, eq), text = spec.substr(eq + 1);
    const auto it = dae.settable.find(name);
    if (it == dae.settable.end()) {
      std::string list;
      std::size_t k = 0;
      for (auto n = dae.settable.begin(); n != dae.settable.end() && k < 12; ++n, ++k)
        list += (k ? ", " : "") + n->first;
      throw InputError::for_field("initial",
                                  "'" + spec + "': no state named '" + name + "' (states: " + list +
                                      (dae.settable.size() > 12 ? ", ..." : "") +
                                      "; a strut node's pressure is not one: it follows the DOFs)");
    }
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
      throw InputError::for_field("initial", "'" + spec + "': value '" + text + "' is not a finite number");
    if (!seen.insert(it->second).second)
      throw InputError::for_field("initial", "'" + spec + "': state '" + name + "' set twice");
    out.emplace_back(it->second, value);
  }
  return out;
}

// Integrates `dae` and samples `outputs` every dt_output.
// `o` is checked by the caller (transient()).
TransientResult integrate(const LinearDae& dae, const std::vector<OutputRow>& outputs,
                          const TransientOptions& o) {
  const double dt = o.dt_output > 0 ? o.dt_output : o.t_end / 1000.0;
  const long samples = static_cast<long>(std::floor(o.t_end / dt * (1 + 1e-12))) + 1;
  if (samples > 100000000L)
    throw InputError::for_field(
        "dt_output", "t_end / dt_output = " + format_number(o.t_end / dt) + " samples is more than 1e8");
  TransientResult res;
  for (const auto& out : outputs) {
    res.names.push_back(out.name);
    res.units.push_back(out.unit);
  }
  res.values.assign(outputs.size(), {});
  for (auto& v : res.values) v.reserve(static_cast<std::size_t>(samples));
  res.time.reserve(static_cast<std::size_t>(samples));

  Run run{&dae,
          std::vector<double>(dae.inputs.size()),
          std::vector<double>(dae.inputs.size()),
          {},
          {},
          {},
          {},
          {},
          {},
          {},
          std::vector<char>(dae.contacts.size(), 0)};
  if (dae.laws.active()) {
    const auto nu = static_cast<std::size_t>(dae.laws.net->size());
    const auto nnz = static_cast<std::size_t>(dae.laws.net->pattern().nnz());
    run.net_u.assign(nu, 0.0);
    run.net_du.assign(nu, 0.0);
    run.net_r.assign(nu, 0.0);
    run.net_g.assign(nnz, 0.0);
    run.net_c.assign(nnz, 0.0);
    run.law_failure.reserve(256);
  }
  Sundials s;
  const auto n = static_cast<sunindextype>(dae.n);
  s.y = N_VNew_Serial(n, s.ctx);
  s.yp = N_VNew_Serial(n, s.ctx);
  s.id = N_VNew_Serial(n, s.ctx);
  s.atol = N_VNew_Serial(n, s.ctx);
  N_VConst(0.0, s.y);
  N_VConst(0.0, s.yp);
  // Initial deviations NAME=VALUE (checked by the caller: initial_states).
  for (const auto& [j, value] : initial_states(dae, o.initial)) N_VGetArrayPointer(s.y)[j] = value;
  bool any_algebraic = false;
  for (int j = 0; j < dae.n; ++j) {
    const bool diff = dae.differential(j);
    any_algebraic |= !diff;
    N_VGetArrayPointer(s.id)[j] = diff ? 1.0 : 0.0;
    N_VGetArrayPointer(s.atol)[j] =
        o.rtol * o.atol_scale * typical_size(dae.kind[static_cast<std::size_t>(j)]);
  }
  s.mem = IDACreate(s.ctx);
  if (!s.mem) throw std::runtime_error("transient: IDACreate failed");
  check_ida(IDASetErrHandlerFn(s.mem, error_handler, &run), "IDASetErrHandlerFn", run);
  check_ida(IDAInit(s.mem, residual, 0.0, s.y, s.yp), "IDAInit", run);
  check_ida(IDASVtolerances(s.mem, o.rtol, s.atol), "IDASVtolerances", run);
  check_ida(IDASetUserData(s.mem, &run), "IDASetUserData", run);
  check_ida(IDASetId(s.mem, s.id), "IDASetId", run);
  s.jac = SUNSparseMatrix(n, n, static_cast<sunindextype>(std::max<std::size_t>(dae.e.size(), 1)), CSC_MAT,
                          s.ctx);
  s.ls = SUNLinSol_KLU(s.y, s.jac, s.ctx);
  if (!s.jac || !s.ls) throw std::runtime_error("transient: the KLU linear solver could not be created");
  check_ida(IDASetLinearSolver(s.mem, s.ls, s.jac), "IDASetLinearSolver", run);
  check_ida(IDASetJacFn(s.mem, jacobian), "IDASetJacFn", run);
  check_ida(IDASetMaxNumSteps(s.mem, o.max_steps), "IDASetMaxNumSteps", run);
  check_ida(IDASetMaxStep(s.mem, dt), "IDASetMaxStep", run);
  check_ida(IDASetMaxOrd(s.mem, o.max_order), "IDASetMaxOrd", run);
  const bool roots = dae.lift_off && !dae.contacts.empty();
  std::vector<int> direction(dae.contacts.size(), -1), found(dae.contacts.size(), 0);
  auto set_directions = [&] {
    for (std::size_t c = 0; c < direction.size(); ++c) direction[c] = run.lifted[c] ? 1 : -1;
    check_ida(IDASetRootDirection(s.mem, direction.data()), "IDASetRootDirection", run);
  };
  if (roots) {
    check_ida(IDARootInit(s.mem, static_cast<int>(dae.contacts.size()), contact_roots), "IDARootInit", run);
    set_directions();
  }

  // Consistent start: the differential states at rest; the algebraic ones and
  // every rate from the equations (IDACalcIC), needed when an input is not
  // zero at t = 0 or at a breakpoint.
  auto consistent = [&](double t0, double t1) {
    if (!any_algebraic && o.initial.empty()) return IDA_SUCCESS;
    return IDACalcIC(s.mem, IDA_YA_YDP_INIT, t1 > t0 ? t1 : t0 + 1e-9);
  };
  auto sample = [&](double t) {
    run.inputs_at(t);
    const double* y = N_VGetArrayPointer(s.y);
    const double* yp = N_VGetArrayPointer(s.yp);
    res.time.push_back(t);
    auto load = [&](int c) {
      return run.lifted[static_cast<std::size_t>(c)]
                 ? 0.0
                 : run.load(dae.contacts[static_cast<std::size_t>(c)], y, yp);
    };
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const OutputRow& out = outputs[i];
      double v = 0;
      if (!out.left.empty()) {
        double l = 0, r = 0;
        for (int c : out.left) l += load(c);
        for (int c : out.right) r += load(c);
        v = (r - l) / (r + l);
      } else if (out.contact >= 0) {
        v = out.lift_flag ? static_cast<double>(run.lifted[static_cast<std::size_t>(out.contact)])
                          : load(out.contact);
      } else {
        for (const auto& [j, c] : out.y) v += c * y[j];
        for (const auto& [j, c] : out.yp) v += c * yp[j];
        for (const auto& [k, c] : out.u0) v += c * run.u[static_cast<std::size_t>(k)];
        for (const auto& [k, c] : out.u1) v += c * run.du[static_cast<std::size_t>(k)];
      }
      res.values[i].push_back(v);
    }
  };
  auto fail = [&](double t, int flag) {
    res.complete = false;
    std::string where;
    // The state whose weighted local error is largest: the one IDA could not follow.
    N_Vector ele = N_VClone(s.y), ewt = N_VClone(s.y);
    if (IDAGetEstLocalErrors(s.mem, ele) == IDA_SUCCESS && IDAGetErrWeights(s.mem, ewt) == IDA_SUCCESS) {
      int worst = -1;
      double big = -1;
      for (int j = 0; j < dae.n; ++j) {
        const double w = std::fabs(N_VGetArrayPointer(ele)[j] * N_VGetArrayPointer(ewt)[j]);
        if (std::isfinite(w) && w > big) big = w, worst = j;
      }
      if (worst >= 0)
        where = "; the state with the largest error is " + dae.state_name[static_cast<std::size_t>(worst)];
    }
    N_VDestroy(ele);
    N_VDestroy(ewt);
    // A singular iteration matrix (KLU found a zero pivot): the state of that
    // column is not determined by the equations there, whatever the step.
    const sun_klu_common* kc = SUNLinSol_KLUGetCommon(s.ls);
    if (kc && kc->status == KLU_SINGULAR && kc->singular_col >= 0 && kc->singular_col < dae.n)
      where = "; the iteration matrix is singular: nothing determines " +
              dae.state_name[static_cast<std::size_t>(kc->singular_col)] +
              " there (a square-law Orifice at zero flow has no slope: give it a laminar region, "
              "transition_pressure_drop)";
    res.failure = "the integration failed at t = " + format_number(t) + " s (IDA flag " +
                  std::to_string(flag) + (run.last_error.empty() ? "" : ": " + run.last_error) + ")" +
                  (run.law_failure.empty() ? where : "; " + run.law_failure);
  };

  std::vector<double> bps;
  for (double b : dae.breakpoints)
    if (b > 0 && b < o.t_end) bps.push_back(b);
  std::sort(bps.begin(), bps.end());
  // Breakpoints closer than this to one another, or to where the integration
  // stands, are one: IDA refuses a stop time it has already reached.
  const double close = 1e-12 * o.t_end;
  bps.erase(std::unique(bps.begin(), bps.end(), [&](double a, double b) { return b - a <= close; }),
            bps.end());
  std::size_t next_bp = 0;

  int flag = consistent(0.0, std::min(dt, bps.empty() ? dt : bps[0]));
  if (flag < 0) {
    fail(0.0, flag);
    return res;
  }
  if (any_algebraic || !o.initial.empty()) IDAGetConsistentIC(s.mem, s.y, s.yp);  // the first sample's state
  sample(0.0);
  double t = 0;
  long total_steps = 0;
  for (long k = 1; k < samples; ++k) {
    const double tout = std::min(static_cast<double>(k) * dt, o.t_end);
    while (true) {
      while (next_bp < bps.size() && bps[next_bp] <= t + close) ++next_bp;
      const bool stop = next_bp < bps.size() && bps[next_bp] <= tout;
      const double target = stop ? bps[next_bp] : tout;
      // A stop time stays set through IDAReInit: always set the next one (t_end
      // when no breakpoint is left), so that none lies behind t.
      IDASetStopTime(s.mem, stop ? target : std::max(o.t_end, tout));
      double tret = t;
      flag = IDASolve(s.mem, target, &tret, s.y, s.yp, IDA_NORMAL);
      long nst = 0;
      IDAGetNumSteps(s.mem, &nst);
      if (flag < 0 || total_steps + nst > o.max_steps) {
        if (flag >= 0) {
          run.last_error = "more than max_steps = " + std::to_string(o.max_steps) + " steps";
          flag = IDA_TOO_MUCH_WORK;
        }
        fail(tret, flag);
        res.steps = total_steps + nst;
        return res;
      }
      t = tret;
      if (flag == IDA_ROOT_RETURN) {
        // A tyre lifts or lands: switch it and restart from the state here.
        IDAGetRootInfo(s.mem, found.data());
        for (std::size_t c = 0; c < found.size(); ++c)
          if (found[c] != 0) run.lifted[c] = static_cast<char>(!run.lifted[c]);
        total_steps += nst;
        long nre = 0, nje = 0;
        IDAGetNumResEvals(s.mem, &nre);
        IDAGetNumJacEvals(s.mem, &nje);
        res.residual_evaluations += nre;
        res.jacobian_evaluations += nje;
        check_ida(IDAReInit(s.mem, t, s.y, s.yp), "IDAReInit", run);
        set_directions();
        flag = consistent(t, std::min(target, t + dt));
        if (flag < 0) {
          fail(t, flag);
          return res;
        }
        if (tout - t <= close) break;
        continue;
      }
      if (!stop) break;
      // At a breakpoint: restart from the state there, as after a discontinuity.
      total_steps += nst;
      long nre = 0, nje = 0;
      IDAGetNumResEvals(s.mem, &nre);
      IDAGetNumJacEvals(s.mem, &nje);
      res.residual_evaluations += nre;
      res.jacobian_evaluations += nje;
      ++next_bp;
      check_ida(IDAReInit(s.mem, t, s.y, s.yp), "IDAReInit", run);
      const double t1 = next_bp < bps.size() ? std::min(bps[next_bp], t + dt) : t + dt;
      flag = consistent(t, t1);
      if (flag < 0) {
        fail(t, flag);
        return res;
      }
      if (target == tout || tout - t <= close) break;  // at the sample (to rounding)
    }
    sample(tout);
  }
  long nst = 0, nre = 0, nje = 0;
  IDAGetNumSteps(s.mem, &nst);
  IDAGetNumResEvals(s.mem, &nre);
  IDAGetNumJacEvals(s.mem, &nje);
  res.steps = total_steps + nst;
  res.residual_evaluations += nre;
  res.jacobian_evaluations += nje;
  return res;
}

// The network's part of the DAE: its lumped G and C over the unknowns `col`
// (network unknown -> DAE column, or -1 for a strut node, whose columns go to
// x through G_a), and the source inputs.
struct NetworkPart {
  std::vector<int> col;                                    // network unknown -> DAE state, -1 for strut nodes
  std::vector<std::vector<std::pair<int, double>>> strut;  // network unknown -> (x column, G_a coefficient)
};

void add_laws(const Network& net, const NetworkPart& part, const std::vector<int>& row_of, LinearDae& dae);

void stamp_network(const Network& net, const NetworkPart& part, const std::vector<int>& row_of,
                   LinearDae& dae, bool nonlinear) {
  const SparsePattern& pat = net.pattern();
  std::vector<double> g(static_cast<std::size_t>(pat.nnz())), c(g.size());
  std::string culprit;
  if (!net.assemble_gc(g.data(), c.data(), &culprit))
    throw InputError(
        "transient: " + culprit +
        " is not lumped (a distributed line has no time-domain model; the system's lumped network "
        "realises lines in lumped_segments)");
  for (int j = 0; j < pat.n; ++j)
    for (int p = pat.col_ptr[j]; p < pat.col_ptr[j + 1]; ++p) {
      const int i = pat.row_idx[static_cast<std::size_t>(p)];
      const double gv = g[static_cast<std::size_t>(p)], cv = c[static_cast<std::size_t>(p)];
      const int row = row_of[static_cast<std::size_t>(i)];
      if (part.col[static_cast<std::size_t>(j)] >= 0) {
        dae.add_a(row, part.col[static_cast<std::size_t>(j)], gv);
        dae.add_e(row, part.col[static_cast<std::size_t>(j)], cv);
      } else {
        for (const auto& [xc, coef] : part.strut[static_cast<std::size_t>(j)]) {
          dae.add_a(row, xc, gv * coef);
          dae.add_e(row, xc, cv * coef);
        }
      }
    }
  if (nonlinear) add_laws(net, part, row_of, dae);
}

// The components with a time-domain law: their reserved positions, their
// linear stamp there (what the linear DAE already holds) and the DAE entries
// each position lands on, reserved even where the linear value is 0.
void add_laws(const Network& net, const NetworkPart& part, const std::vector<int>& row_of, LinearDae& dae) {
  const SparsePattern& pat = net.pattern();
  std::vector<int> col_of(static_cast<std::size_t>(pat.nnz()));
  for (int j = 0; j < pat.n; ++j)
    for (int p = pat.col_ptr[j]; p < pat.col_ptr[j + 1]; ++p) col_of[static_cast<std::size_t>(p)] = j;
  std::vector<double> g(col_of.size()), c(col_of.size());
  NetworkLaws& L = dae.laws;
  std::map<int, std::size_t> index;  // position -> law position k (two laws may share one)
  for (std::size_t i = 0; i < net.components().size(); ++i) {
    const Component& comp = *net.components()[i];
    if (!comp.has_law()) continue;
    L.comps.push_back(&comp);
    std::fill(g.begin(), g.end(), 0.0);
    std::fill(c.begin(), c.end(), 0.0);
    GCStamp st = net.real_stamp(g.data(), c.data());
    comp.stamp_gc(st);
    for (int p : net.component_positions(i)) {
      const auto P = static_cast<std::size_t>(p);
      auto [it, fresh] = index.emplace(p, L.pos.size());
      if (!fresh) {
        L.g_lin[it->second] += g[P];
        L.c_lin[it->second] += c[P];
        continue;
      }
      const int row = pat.row_idx[P], col = col_of[P];
      L.pos.push_back(p);
      L.pos_row.push_back(row);
      L.pos_col.push_back(col);
      L.g_lin.push_back(g[P]);
      L.c_lin.push_back(c[P]);
      std::vector<std::pair<int, double>> to;
      const int r = row_of[static_cast<std::size_t>(row)];
      auto reserve = [&](int dcol, double coef) {
        if (r < 0) return;
        dae.reserve(r, dcol);
        to.emplace_back(static_cast<int>(dae.law_entries.size()), coef);
        dae.law_entries.emplace_back(r, dcol);
      };
      if (part.col[static_cast<std::size_t>(col)] >= 0)
        reserve(part.col[static_cast<std::size_t>(col)], 1.0);
      else
        for (const auto& [xc, coef] : part.strut[static_cast<std::size_t>(col)]) reserve(xc, coef);
      L.target.push_back(std::move(to));
    }
  }
  if (!L.active()) return;
  L.net = &net;
  L.col = part.col;
  L.strut = part.strut;
  L.row_of = row_of;
}

// Sources: one input column each, scaled by the source's phasor (phase 0).
void add_sources(const Network& net, const std::vector<int>& row_of, const TransientInputs& in,
                 LinearDae& dae) {
  std::map<std::string, const Waveform*> wave;
  for (const auto& [name, w] : in.sources) {
    const Component* c = net.find_component(name);
    if (!c)
      throw InputError::for_field("input",
                                  "'" + name + "=" + w.spec() + "': no component named '" + name + "'");
    if (!c->is_source())
      throw InputError::for_field("input", "'" + name + "=" + w.spec() + "': " + c->label() +
                                               " is not a source (FlowSource, PressureSource)");
    if (!wave.emplace(name, &w).second)
      throw InputError::for_field("input", "source '" + name + "' has two waveforms");
  }
  std::vector<cplx> rhs(static_cast<std::size_t>(net.size()));
  for (const auto& comp : net.components()) {
    auto it = wave.find(comp->name());
    if (it == wave.end()) continue;
    std::fill(rhs.begin(), rhs.end(), cplx(0));
    SourceStamp st(rhs.data());
    comp->stamp_source(st);
    InputColumn col;
    for (std::size_t i = 0; i < rhs.size(); ++i) {
      if (rhs[i].imag() != 0.0)
        throw InputError::for_field("input", comp->label() +
                                                 " has a phase; a transient takes the amplitude at phase 0 "
                                                 "(the waveform gives the time course)");
      if (rhs[i].real() != 0.0 && row_of[i] >= 0) col.b0.emplace_back(row_of[i], rhs[i].real());
    }
    const Waveform w = *it->second;
    col.signal = [w](double t, double* rate) { return w.value(t, rate); };
    for (double b : w.breakpoints()) dae.breakpoints.push_back(b);
    dae.inputs.push_back(std::move(col));
  }
}

StateKind kind_of(const UnknownInfo& u) {
  switch (u.kind) {
    case UnknownKind::Pressure:
      return StateKind::Pressure;
    case UnknownKind::Flow:
      return StateKind::Flow;
    case UnknownKind::Displacement:
      return StateKind::Displacement;
    case UnknownKind::Force:
      return StateKind::Force;
  }
  return StateKind::Pressure;
}

std::string unknown_label(const UnknownInfo& u) {
  return (u.is_node ? "the pressure of node '" : "unknown '") + u.name + "'";
}

// Network outputs: pressure.<node>, flow.<unknown>.
void network_outputs(const Network& net, const NetworkPart& part, std::vector<OutputRow>* rows,
                     std::vector<TransientOutputInfo>* infos,
                     std::map<std::string, int>* settable = nullptr) {
  const auto& us = net.unknowns();
  for (std::size_t i = 0; i < us.size(); ++i) {
    const UnknownInfo& u = us[i];
    std::string name, unit;
    if (u.domain == Domain::Hydraulic && u.is_node && u.kind == UnknownKind::Pressure)
      name = "pressure." + u.name, unit = "Pa";
    else if (u.domain == Domain::Hydraulic && u.kind == UnknownKind::Flow)
      name = "flow." + u.name, unit = "m^3 s^-1";
    else
      continue;
    if (infos) infos->push_back({name, unit, u.is_node});
    if (rows && part.col[i] >= 0) {
      OutputRow r;
      r.name = name;
      r.unit = unit;
      r.y = {{part.col[i], 1.0}};
      rows->push_back(r);
    }
    if (settable && part.col[i] >= 0) (*settable)[name] = part.col[i];
  }
}

std::vector<OutputRow> select(std::vector<OutputRow> all, const std::vector<TransientOutputInfo>& infos,
                              const std::vector<std::string>& wanted) {
  std::vector<OutputRow> out;
  if (wanted.empty()) {
    for (std::size_t i = 0; i < all.size(); ++i)
      if (infos[i].is_default) out.push_back(all[i]);
    return out;
  }
  std::set<std::string> seen;
  for (const auto& w : wanted) {
    if (!seen.insert(w).second) throw InputError::for_field("outputs", "output '" + w + "' named twice");
    auto it = std::find_if(all.begin(), all.end(), [&](const OutputRow& r) { return r.name == w; });
    if (it == all.end()) {
      std::string list;
      for (std::size_t i = 0; i < infos.size() && i < 12; ++i) list += (i ? ", " : "") + infos[i].name;
      throw InputError::for_field("outputs", "no output named '" + w + "' (outputs: " + list +
                                                 (infos.size() > 12 ? ", ..." : "") + ")");
    }
    out.push_back(*it);
  }
  return out;
}

// Lateral inputs (one column: q a_y(t), handling.hpp) and the tyres' contacts
// (their total loads; the lift-off block). The static loads come from
// static_state(); a vehicle whose static stiffness is singular has no
// contacts, and then refuses lateral inputs and lift-off.
void add_lateral_and_contacts(const SystemModel& sys, const TransientInputs& in, bool lift_off,
                              const std::vector<int>& x, const std::vector<int>& vel, int first_road_input,
                              LinearDae& dae) {
  const VehicleModel& v = sys.vehicle;
  if (v.tyres.empty()) {
    if (lift_off) throw InputError::for_field("tyre_lift_off", v.file + ": the vehicle has no tyres to lift");
    if (!in.lateral.empty())
      throw InputError::for_field("input", "'" + in.lateral[0].spec() + "': the vehicle has no tyres");
    return;
  }
  StaticState st;
  try {
    st = static_state(sys);
  } catch (const InputError&) {
    if (lift_off || !in.lateral.empty()) throw;
    return;  // no static loads: no tyre_load outputs
  }
  if (!in.lateral.empty()) {
    if (!v.lateral.defined)
      throw InputError::for_field("input",
                                  "'" + in.lateral[0].spec() + "': " + v.file +
                                      " has no \"lateral\" block (docs/vehicle-format.md, Lateral load): "
                                      "no heights to apply a lateral acceleration with");
    const LateralLoad lat = lateral_load(v, st.tyre_loads);
    InputColumn col;
    for (int i = 0; i < v.num_dofs(); ++i)
      if (lat.force[i] != 0.0) col.b0.emplace_back(x[static_cast<std::size_t>(i)], lat.force[i]);
    std::vector<LateralInput> ays = in.lateral;
    for (const auto& a : ays)
      for (double b : a.breakpoints()) dae.breakpoints.push_back(b);
    col.signal = [ays](double t, double* rate) {
      double ay = 0, r = 0;
      for (const auto& a : ays) {
        double da = 0;
        ay += a.value(t, &da);
        r += da;
      }
      *rate = r;
      return ay;
    };
    dae.inputs.push_back(std::move(col));
  }
  dae.lift_off = lift_off;
  for (std::size_t t = 0; t < v.tyres.size(); ++t) {
    const VehicleTyre& tyre = v.tyres[t];
    Contact c;
    c.tyre = tyre.name;
    c.n0 = st.tyre_loads[static_cast<Eigen::Index>(t)];
    c.road = first_road_input + tyre.road;
    c.k = tyre.stiffness;
    c.c = tyre.damping;
    for (int j = 0; j < v.num_dofs(); ++j) {
      const double g = tyre.g[j];
      if (g == 0.0) continue;
      const auto J = static_cast<std::size_t>(j);
      c.rows.emplace_back(x[J], g);
      c.y.emplace_back(x[J], -c.k * g);
      if (c.c != 0.0) (vel[J] >= 0 ? c.y : c.yp).emplace_back(vel[J] >= 0 ? vel[J] : x[J], -c.c * g);
    }
    if (lift_off)
      for (const auto& [row, g] : c.rows) {
        for (const auto& [j, a] : c.y) dae.reserve(row, j);
        for (const auto& [j, a] : c.yp) dae.reserve(row, j);
      }
    dae.contacts.push_back(std::move(c));
  }
}

// tyre_load.<tyre> [N], lift.<tyre> (with lift-off) and lltr.<axle> (vehicles
// with a "lateral" block); in the default set when `lateral` (a lateral input).
void contact_outputs(const VehicleModel& v, const LinearDae& dae, bool lateral, std::vector<OutputRow>* rows,
                     std::vector<TransientOutputInfo>* infos) {
  if (dae.contacts.empty()) return;
  auto add = [&](OutputRow r, bool is_default) {
    if (infos) infos->push_back({r.name, r.unit, is_default});
    if (rows) rows->push_back(std::move(r));
  };
  for (std::size_t c = 0; c < dae.contacts.size(); ++c) {
    OutputRow r;
    r.name = "tyre_load." + dae.contacts[c].tyre;
    r.unit = "N";
    r.contact = static_cast<int>(c);
    add(r, lateral);
    if (dae.lift_off) {
      r.name = "lift." + dae.contacts[c].tyre;
      r.unit = "1";
      r.lift_flag = true;
      add(r, true);
    }
  }
  if (!v.lateral.defined) return;
  for (const auto& ax : v.lateral.axles) {
    OutputRow r;
    r.name = "lltr." + ax.body;
    r.unit = "1";
    r.left = ax.left;
    r.right = ax.right;
    add(r, lateral);
  }
}

// Builds the DAE of a system; `rows` gets every output.
LinearDae system_dae(const SystemModel& sys, const TransientInputs& in, bool lift_off,
                     std::vector<OutputRow>* rows, std::vector<TransientOutputInfo>* infos,
                     bool nonlinear = false) {
  const VehicleModel& v = sys.vehicle;
  const int nd = v.num_dofs();
  LinearDae dae;
  std::vector<bool> massless(static_cast<std::size_t>(nd), false);
  for (int j : v.massless_dofs()) massless[static_cast<std::size_t>(j)] = true;
  std::vector<int> x(static_cast<std::size_t>(nd)), vel(static_cast<std::size_t>(nd), -1);
  for (int j = 0; j < nd; ++j)
    x[static_cast<std::size_t>(j)] =
        dae.add_state(StateKind::Displacement, "DOF '" + v.dofs[static_cast<std::size_t>(j)] + "'");
  for (int j = 0; j < nd; ++j)
    dae.settable[v.dofs[static_cast<std::size_t>(j)]] = x[static_cast<std::size_t>(j)];
  for (int j = 0; j < nd; ++j)
    if (!massless[static_cast<std::size_t>(j)])
      vel[static_cast<std::size_t>(j)] =
          dae.add_state(StateKind::Velocity, "the rate of DOF '" + v.dofs[static_cast<std::size_t>(j)] + "'");
  // x'_j as E entries on x or A entries on v.
  auto add_rate = [&](int row, int j, double c) {
    if (vel[static_cast<std::size_t>(j)] >= 0)
      dae.add_a(row, vel[static_cast<std::size_t>(j)], c);
    else
      dae.add_e(row, x[static_cast<std::size_t>(j)], c);
  };
  for (int i = 0; i < nd; ++i) {
    const int row = x[static_cast<std::size_t>(i)];
    for (int j = 0; j < nd; ++j) {
      if (vel[static_cast<std::size_t>(j)] >= 0)
        dae.add_e(row, vel[static_cast<std::size_t>(j)], v.mass(i, j));
      add_rate(row, j, v.damping(i, j));
      dae.add_a(row, x[static_cast<std::size_t>(j)], v.stiffness(i, j));
    }
    if (vel[static_cast<std::size_t>(i)] >= 0) {  // x' - v = 0
      dae.add_e(vel[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)], 1.0);
      dae.add_a(vel[static_cast<std::size_t>(i)], vel[static_cast<std::size_t>(i)], -1.0);
    }
  }

  // The network: its unknowns except the strut nodes, then one force per strut.
  const Network* net = sys.lumped_network.get();
  if (sys.network && !net)
    throw std::logic_error("transient: the system was built without its lumped network");
  NetworkPart part;
  std::vector<int> row_of;
  if (net) {
    const auto nu = static_cast<std::size_t>(net->size());
    part.col.assign(nu, 0);
    part.strut.assign(nu, {});
    row_of.assign(nu, -1);
    std::vector<int> strut_node(sys.attachments.size());
    for (std::size_t a = 0; a < sys.attachments.size(); ++a) {
      const int idx = net->node_index(sys.attachments[a].node);
      if (idx < 0) throw std::logic_error("transient: attachment node not in the lumped network");
      strut_node[a] = idx;
      part.col[static_cast<std::size_t>(idx)] = -1;
      const Eigen::VectorXd& g = v.struts.at(static_cast<std::size_t>(sys.attachments[a].strut)).g;
      for (int j = 0; j < nd; ++j)
        if (g[j] != 0.0)
          part.strut[static_cast<std::size_t>(idx)].emplace_back(x[static_cast<std::size_t>(j)], g[j]);
    }
    for (std::size_t i = 0; i < nu; ++i)
      if (part.col[i] == 0) {
        const UnknownInfo& u = net->unknowns()[i];
        if (u.domain == Domain::Mechanical)
          throw InputError("transient: mechanical node '" + u.name +
                           "' of the netlist is attached to no strut");
        part.col[i] = dae.add_state(kind_of(u), unknown_label(u));
        row_of[i] = part.col[i];
      }
    for (std::size_t a = 0; a < sys.attachments.size(); ++a) {
      const VehicleStrut& st = v.struts.at(static_cast<std::size_t>(sys.attachments[a].strut));
      const int f = dae.add_state(StateKind::Force, "the force of strut '" + st.name + "'");
      row_of[static_cast<std::size_t>(strut_node[a])] = f;  // the strut node's balance: network force - f = 0
      dae.add_a(f, f, -1.0);
      for (int j = 0; j < nd; ++j) dae.add_a(x[static_cast<std::size_t>(j)], f, st.g[j]);  // G_a^T f
    }
    stamp_network(*net, part, row_of, dae, nonlinear);
    add_sources(*net, row_of, in, dae);
  } else if (!in.sources.empty()) {
    throw InputError::for_field("input",
                                "'" + in.sources[0].first + "': the system has no netlist, so no sources");
  }

  // Road inputs: w_i(t) = sum of the events on its track at s = v t - (x_lead - x_i).
  const double kmh = in.speed_kmh > 0 ? in.speed_kmh : sys.operating_point.speed_kmh;
  const double speed = kmh / 3.6;
  double x_lead = -std::numeric_limits<double>::infinity();
  for (const auto& r : v.road_inputs) x_lead = std::max(x_lead, r.x);
  // Random roads are realised once for the run: at its speed, for the track
  // separation the frequency domain uses (mean y of the left inputs minus mean
  // y of the right ones, road.hpp).
  std::vector<RoadEvent> road = in.road;
  {
    double yl = 0, yr = 0;
    int nl = 0, nr = 0;
    for (const auto& r : v.road_inputs) (r.y >= 0 ? (yl += r.y, ++nl) : (yr += r.y, ++nr));
    const double b = nl > 0 && nr > 0 ? yl / nl - yr / nr : 0.0;
    for (auto& e : road) e.realise(speed, b);
  }
  const std::size_t first_road_input = dae.inputs.size();
  for (std::size_t k = 0; k < v.road_inputs.size(); ++k) {
    InputColumn col;
    for (int i = 0; i < nd; ++i) {
      if (v.road_stiffness(i, static_cast<Eigen::Index>(k)) != 0.0)
        col.b0.emplace_back(x[static_cast<std::size_t>(i)],
                            v.road_stiffness(i, static_cast<Eigen::Index>(k)));
      if (v.road_damping(i, static_cast<Eigen::Index>(k)) != 0.0)
        col.b1.emplace_back(x[static_cast<std::size_t>(i)], v.road_damping(i, static_cast<Eigen::Index>(k)));
    }
    const int track = v.road_inputs[k].y >= 0 ? 0 : 1;
    const double lag = x_lead - v.road_inputs[k].x;
    std::vector<RoadEvent> events;
    for (const auto& e : road)
      if (e.on_track(track)) events.push_back(e);
    for (const auto& e : events)
      for (double s : e.breakpoints()) dae.breakpoints.push_back((s + lag) / speed);
    col.signal = [events, speed, lag, track](double t, double* rate) {
      double h = 0, r = 0;
      for (const auto& e : events) {
        double slope = 0;
        h += e.height(speed * t - lag, track, &slope);
        r += speed * slope;
      }
      *rate = r;
      return h;
    };
    dae.inputs.push_back(std::move(col));
  }
  add_lateral_and_contacts(sys, in, lift_off, x, vel, static_cast<int>(first_road_input), dae);
  dae.finish();
  for (Contact& c : dae.contacts)  // the Jacobian positions a lifted tyre changes
    for (const auto& [row, g] : c.rows) {
      for (const auto& [j, a] : c.y) c.ja.emplace_back(dae.position(row, j), g * a);
      for (const auto& [j, a] : c.yp) c.je.emplace_back(dae.position(row, j), g * a);
    }

  // Outputs: the vehicle's, then the network's.
  std::vector<OutputRow> all;
  std::vector<TransientOutputInfo> info;
  for (const OutputDef& d : standard_outputs(v)) {
    OutputRow r;
    r.name = d.name;
    r.unit = d.unit;
    bool usable = true;
    for (int j = 0; j < nd; ++j) {
      const auto J = static_cast<std::size_t>(j);
      if (d.c0[j] != 0.0) r.y.emplace_back(x[J], d.c0[j]);
      if (d.c1[j] != 0.0) {
        if (vel[J] >= 0)
          r.y.emplace_back(vel[J], d.c1[j]);
        else
          r.yp.emplace_back(x[J], d.c1[j]);
      }
      if (d.c2[j] != 0.0) {
        if (vel[J] >= 0)
          r.yp.emplace_back(vel[J], d.c2[j]);
        else
          usable = false;  // the acceleration of a massless DOF is not a state rate
      }
    }
    for (std::size_t k = 0; k < v.road_inputs.size(); ++k) {
      const auto K = static_cast<int>(first_road_input + k);
      if (d.w0[static_cast<Eigen::Index>(k)] != 0.0) r.u0.emplace_back(K, d.w0[static_cast<Eigen::Index>(k)]);
      if (d.w1[static_cast<Eigen::Index>(k)] != 0.0) r.u1.emplace_back(K, d.w1[static_cast<Eigen::Index>(k)]);
    }
    if (!usable) continue;
    all.push_back(r);
    info.push_back({d.name, d.unit, true});
  }
  if (net) {
    const std::size_t before = info.size();
    network_outputs(*net, part, &all, &info, &dae.settable);
    for (std::size_t i = before; i < info.size(); ++i) info[i].is_default = false;
  }
  contact_outputs(v, dae, !in.lateral.empty(), &all, &info);
  if (rows) *rows = std::move(all);
  if (infos) *infos = std::move(info);
  return dae;
}

LinearDae network_dae(const Network& net, const TransientInputs& in, std::vector<OutputRow>* rows,
                      std::vector<TransientOutputInfo>* infos, bool nonlinear = false) {
  LinearDae dae;
  NetworkPart part;
  const auto nu = static_cast<std::size_t>(net.size());
  part.col.assign(nu, -1);
  part.strut.assign(nu, {});
  for (std::size_t i = 0; i < nu; ++i) {
    const UnknownInfo& u = net.unknowns()[i];
    if (u.domain == Domain::Mechanical)
      throw InputError("transient: node '" + u.name +
                       "' is a mechanical port (a cylinder's strut); a netlist alone leaves it free: run the "
                       "system that attaches it to a vehicle");
    part.col[i] = dae.add_state(kind_of(u), unknown_label(u));
  }
  if (!in.road.empty())
    throw InputError::for_field("input", "'" + in.road[0].spec() + "': a netlist has no road");
  if (!in.lateral.empty())
    throw InputError::for_field("input", "'" + in.lateral[0].spec() + "': a netlist has no vehicle");
  stamp_network(net, part, part.col, dae, nonlinear);
  add_sources(net, part.col, in, dae);
  dae.finish();
  std::vector<OutputRow> all;
  std::vector<TransientOutputInfo> info;
  network_outputs(net, part, &all, &info, &dae.settable);
  if (rows) *rows = std::move(all);
  if (infos) *infos = std::move(info);
  return dae;
}

}  // namespace

// "bump:...", "pothole:...", "ramp:...", "table:file=..." are road events;
// "NAME=WAVEFORM" drives the source NAME.
TransientInputs parse_transient_inputs(const std::vector<std::string>& specs) {
  TransientInputs in;
  for (const auto& spec : specs) {
    // KIND or KIND:... is a road event; NAME=... a source's waveform.
    const auto sep = spec.find_first_of(":=");
    if (sep == std::string::npos || spec[sep] == ':') {
      const std::string head = spec.substr(0, sep);
      if (LateralInput::is_kind(head)) {
        in.lateral.push_back(LateralInput::parse(spec));
        continue;
      }
      if (head != "bump" && head != "pothole" && head != "ramp" && head != "table" && head != "random")
        throw InputError::for_field("input",
                                    "'" + spec + "': unknown road event '" + head +
                                        "' (bump, pothole, ramp, table, random) or lateral input (turn, "
                                        "step_steer, sine_dwell, fishhook, ay_table); a source's waveform is "
                                        "SOURCE=step|pulse|sine|table:...");
      in.road.push_back(RoadEvent::parse(spec));
      continue;
    }
    const auto eq = sep;
    if (eq == 0)
      throw InputError::for_field("input",
                                  "'" + spec +
                                      "': expected a road event (bump:..., pothole:..., ramp:..., "
                                      "table:file=...) or SOURCE=WAVEFORM (step:..., pulse:..., sine:..., "
                                      "table:file=...)");
    in.sources.emplace_back(spec.substr(0, eq), Waveform::parse(spec.substr(eq + 1)));
  }
  return in;
}

void check_transient_options(const TransientOptions& o) {
  if (!(o.t_end > 0 && o.t_end <= 1e6))
    throw InputError::for_field("t_end",
                                "t_end = " + format_number(o.t_end) + " violates 0 < t_end <= 1e6 [s]");
  if (!(o.dt_output >= 0 && o.dt_output <= o.t_end))
    throw InputError::for_field(
        "dt_output", "dt_output = " + format_number(o.dt_output) + " violates 0 <= dt_output <= t_end [s]");
  if (!(o.rtol >= 1e-12 && o.rtol <= 1e-2))
    throw InputError::for_field("rtol",
                                "rtol = " + format_number(o.rtol) + " violates 1e-12 <= rtol <= 1e-2");
  if (!(o.max_steps >= 1))
    throw InputError::for_field("max_steps",
                                "max_steps = " + std::to_string(o.max_steps) + " violates max_steps >= 1");
  if (!(o.max_order >= 1 && o.max_order <= 5))
    throw InputError::for_field(
        "max_order", "max_order = " + std::to_string(o.max_order) + " violates 1 <= max_order <= 5");
  if (o.model != "nonlinear" && o.model != "linear")
    throw InputError::for_field("model", "model = '" + o.model + "' is not one of nonlinear, linear");
  if (!(o.atol_scale > 0 && o.atol_scale <= 1e6))
    throw InputError::for_field(
        "atol_scale", "atol_scale = " + format_number(o.atol_scale) + " violates 0 < atol_scale <= 1e6");
}

std::vector<TransientOutputInfo> transient_outputs(const SystemModel& system) {
  std::vector<TransientOutputInfo> info;
  system_dae(system, {}, true, nullptr, &info);
  return info;
}

std::vector<TransientOutputInfo> transient_outputs(const Network& network) {
  std::vector<TransientOutputInfo> info;
  network_dae(network, {}, nullptr, &info);
  return info;
}

TransientResult transient(const SystemModel& system, const TransientInputs& inputs,
                          const TransientOptions& options) {
  check_transient_options(options);
  if (inputs.speed_kmh != 0 && !OperatingPoint::valid_speed(inputs.speed_kmh))
    throw InputError::for_field("speed_kmh",
                                "speed_kmh = " + format_number(inputs.speed_kmh) + " violates " +
                                    format_number(OperatingPoint::min_speed_kmh) +
                                    " <= speed_kmh <= " + format_number(OperatingPoint::max_speed_kmh));
  std::vector<OutputRow> rows;
  std::vector<TransientOutputInfo> info;
  const LinearDae dae =
      system_dae(system, inputs, options.tyre_lift_off, &rows, &info, options.model == "nonlinear");
  return integrate(dae, select(std::move(rows), info, options.outputs), options);
}

TransientResult transient(const Network& network, const TransientInputs& inputs,
                          const TransientOptions& options) {
  check_transient_options(options);
  std::vector<OutputRow> rows;
  std::vector<TransientOutputInfo> info;
  if (options.tyre_lift_off)
    throw InputError::for_field("tyre_lift_off", "a netlist alone has no tyres to lift");
  const LinearDae dae = network_dae(network, inputs, &rows, &info, options.model == "nonlinear");
  if (dae.inputs.empty() && options.initial.empty())
    throw InputError::for_field("input",
                                "nothing drives the transient: give a waveform to a source (SOURCE=step:...) "
                                "or an initial state (initial NAME=VALUE)");
  return integrate(dae, select(std::move(rows), info, options.outputs), options);
}

}  // namespace hydronet

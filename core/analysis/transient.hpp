// Transient (time-domain) response of a system or a netlist.
//
// The model is the one the frequency domain linearises: the lumped
// realisation's real G and C (component.hpp, Y(s) = G + sC) with s -> d/dt,
// joined to the vehicle's M, C, K. For a system the unknowns are
//   y = [x; v; u; f]:  x the vehicle DOFs [m, rad], v the rates of the DOFs that
//   have mass, u the lumped network's unknowns except its strut nodes (which
//   are delta = G_a x, substituted), f the strut forces [N],
// and the equations the linear DAE  E y' + A y = r(t):
//   M v' + C x' + K x + G_a^T f = K_w w(t) + C_w w'(t)   (x' = v where M has mass)
//   x' - v = 0                                            (DOFs with mass)
//   C_n u' + G_n u = b(t)                                 (network rows)
//   strut rows of the network  - f = 0                    (the force balance)
// A massless DOF keeps x' in the damping terms and no v; with no damping its
// row is algebraic. Deviations from the static equilibrium: gravity and the
// working pressure are the linearisation point, not inputs. For a netlist
// alone y = u, driven by its sources.
//
// SUNDIALS IDA (variable-order BDF, orders 1-5) integrates it with its KLU
// sparse direct solver on the fixed pattern of A + c_j E. Input breakpoints
// (where a road event or a waveform begins, ends or has a corner) are stop
// times: IDA stops there, restarts and recomputes consistent algebraic
// values (IDACalcIC), as ngspice does at its breakpoints. The system starts
// at rest at t = 0 (the inputs vanish at t = 0 unless a table says otherwise).
//
// Outputs: the vehicle's named outputs (outputs.hpp; an output with x'' on a
// massless DOF is refused), pressure.<node> [Pa] for every hydraulic node of
// the lumped network and flow.<unknown> [m^3 s^-1] for its branch flows;
// tyre_load.<tyre> [N] the total tyre load (static, handling.hpp's
// static_state, plus dynamic), lltr.<axle> [1] the lateral load transfer
// ratio (N_right - N_left) / (N_right + N_left) of each axle of the "lateral"
// block and lift.<tyre> [1] (1 while the tyre is off the ground; with
// tyre_lift_off). They are in the default set when a lateral input is given.
//
// Lateral inputs: a_y(t) loads the DOFs with the generalised force q a_y
// (handling.hpp, lateral_load), q from the static tyre loads. The gravity
// stiffness of the rolled body (P-delta) is not in the transient (it is not in
// the frequency domain either): compare with handling(p_delta = false).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <hydronet/analysis/road_event.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

struct TransientOptions {
  double t_end = 1.0;      // [s], 0 < t_end <= 1e6
  double dt_output = 0.0;  // output interval [s]; 0: t_end / 1000
  double rtol = 1e-6;      // IDA's relative tolerance, 1e-12 <= rtol <= 1e-2
  // Absolute tolerance of each state: rtol * atol_scale * its typical size
  // (1e-2 m or rad, 0.1 m s^-1, 1e5 Pa, 1e-4 m^3 s^-1, 1e3 N).
  double atol_scale = 1.0;
  long max_steps = 10000000;  // IDA steps in all before the run is called failed
  // Highest BDF order, 1..5. BDF1 and BDF2 are A-stable; orders 3-5 are not,
  // and a lumped line's lightly damped modes (kHz, damping ratio 1e-4) then
  // hold the step to their period whatever the tolerance. With 2, IDA steps
  // over them (damping them numerically, like ngspice's gear 2).
  int max_order = 2;
  std::vector<std::string> outputs;  // names; empty: the default set (transient_outputs)
  // "nonlinear": components with a time-domain law (Component::has_law: the
  // turbulent Orifice, the Accumulator's gas) follow it; "linear": every
  // component is its linearisation G + sC, the model the frequency domain solves.
  std::string model = "nonlinear";
  // Initial deviations from the operating point, "NAME=VALUE" in SI units:
  // NAME a state's output name (pressure.NODE, flow.UNKNOWN) or a DOF's name.
  // The other differential states start at 0; the algebraic ones and every
  // rate are made consistent (IDACalcIC).
  std::vector<std::string> initial;
  // Unilateral tyre contact: a tyre's total load is
  //   N = max(0, N_0 + k_t (w - z) + c_t (w' - z'))  [N]
  // (N_0 static, handling.hpp's static_state). IDA locates each instant the
  // linear load crosses zero (root finding) and switches the tyre there; the
  // lift.<tyre> outputs are 1 while it is off. Off: linear tyres.
  bool tyre_lift_off = false;
};

struct TransientInputs {
  std::vector<RoadEvent> road;                            // summed on each track
  std::vector<std::pair<std::string, Waveform>> sources;  // source component name, waveform
  std::vector<LateralInput> lateral;                      // a_y(t), summed (the vehicle's "lateral" block)
  double speed_kmh = 0;                                   // 0: the system's operating point
};

// The inputs as the CLI and Python give them: "bump:...", "pothole:...",
// "ramp:...", "table:file=..." (KIND or KIND:... is a road event), "turn:...",
// "step_steer:...", "sine_dwell:...", "fishhook:...", "ay_table:file=..." (a
// lateral acceleration, road_event.hpp) and "SOURCE=WAVEFORM" (a netlist
// source's waveform). InputError::for_field("input").
TransientInputs parse_transient_inputs(const std::vector<std::string>& specs);

struct TransientResult {
  std::vector<double> time;  // [s]
  std::vector<std::string> names, units;
  std::vector<std::vector<double>> values;  // [output][time sample]
  bool complete = true;
  std::string failure;  // when !complete: why, at which time, which state
  long steps = 0, residual_evaluations = 0, jacobian_evaluations = 0;
};

struct TransientOutputInfo {
  std::string name, unit;
  bool is_default = true;  // in the set reported when no outputs are named
};

// Every output a transient of this system (or netlist network) can report.
std::vector<TransientOutputInfo> transient_outputs(const SystemModel& system);
std::vector<TransientOutputInfo> transient_outputs(const Network& network);

// The options a caller chose, checked before any work: InputError::for_field
// "t_end", "dt_output", "rtol", "atol_scale", "model" ("initial" is checked
// against the states when the DAE is built).
void check_transient_options(const TransientOptions& options);

// A system built with its lumped network (not SystemBuildOptions::frequency_domain()).
// Throws InputError for bad inputs or outputs; a failed integration returns
// the samples up to the failure with complete = false.
TransientResult transient(const SystemModel& system, const TransientInputs& inputs,
                          const TransientOptions& options);
// A lumped network alone (every component lumped; no mechanical node), driven by
// its sources.
TransientResult transient(const Network& network, const TransientInputs& inputs,
                          const TransientOptions& options);

}  // namespace hydronet

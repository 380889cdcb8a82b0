// Analysis results and their JSON (and CSV) layout: one writer per result
// type, used by the CLI's --json and by the golden-file regression alike.
//
// nlohmann::json keeps object keys sorted, so a front end that adds its own
// keys (the netlist file, the parameters) to a writer's object still dumps
// the same bytes as before. Complex numbers are [re, im]; matrices are rows.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/network/network.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

nlohmann::json complex_json(cplx z);                    // [re, im]
cplx complex_from_json(const nlohmann::json& j);        // from [re, im]
nlohmann::json matrix_json(const Eigen::MatrixXd& m);   // [[row 0], [row 1], ...]
nlohmann::json matrix_json(const Eigen::MatrixXcd& m);  // rows of [re, im]

// Port impedance Z(f) (p = Z q, q injected into the network) [Pa s m^-3].
struct ImpedanceResult {
  std::vector<double> frequencies_hz;
  std::vector<std::string> ports;
  std::vector<Eigen::MatrixXcd> impedance;  // one ports x ports matrix per frequency
};
// Solves every frequency first (SingularError propagates; nothing is half done).
// `jobs` threads share the frequencies (field "jobs"; 0: every core); the
// numbers are identical for any count (base/parallel.hpp).
ImpedanceResult port_impedance(const Network& network, const std::vector<std::string>& ports,
                               const std::vector<double>& frequencies_hz, int jobs = 1);
// {"frequencies_hz", "ports", "impedance"}
nlohmann::json to_json(const ImpedanceResult& r);
// frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3 (17 digits)
std::string to_csv(const ImpedanceResult& r);

// Pressure transfer ratios p_to/p_from for a unit flow injected at `from` [1].
struct TransferResult {
  std::vector<double> frequencies_hz;
  std::string from;
  std::vector<std::string> to;
  std::vector<Eigen::VectorXcd> transfer;  // one entry per `to` node, per frequency
};
// `jobs` as for port_impedance.
TransferResult transfer_ratios(const Network& network, const std::string& from,
                               const std::vector<std::string>& to, const std::vector<double>& frequencies_hz,
                               int jobs = 1);
// {"frequencies_hz", "from", "to", "transfer"}
nlohmann::json to_json(const TransferResult& r);

// Modes: Summary has frequency_hz, damping_ratio, dominant_dof; Full adds the
// eigenvalue [1/s] and the shape per DOF name.
enum class ModeDetail { Summary, Full };
nlohmann::json modes_json(const std::vector<Mode>& modes, const std::vector<std::string>& dofs,
                          ModeDetail detail);

// [{"body": {"stiffness", "damping"}, "wheel_station": {...}}, ...] per frequency.
nlohmann::json to_json(const std::vector<ModeStiffnessResult>& results);
// {"body": {"stiffness", "damping"}, "capacity", "sum_s_hat", "sum_s_tilde_l"}
nlohmann::json to_json(const PaperClosedForm& cf);

// Frequency responses of vehicle outputs to the road inputs, per metre of road input.
struct FrfResult {
  std::vector<double> frequencies_hz;
  std::vector<OutputDef> outputs;
  std::vector<std::string> roads;  // the road inputs shown
  std::vector<int> road_index;     // their columns in the response
  // response[k][o]: 1 x n_road (every road input) at frequency k for output o.
  std::vector<std::vector<Eigen::RowVectorXcd>> response;
};
// `outputs` empty or {"all"}: every standard output; `road` empty: every road
// input. Unknown names are InputError for the fields "outputs" and "road".
FrfResult frequency_responses(const SystemModel& system, const std::vector<std::string>& outputs,
                              const std::string& road, const std::vector<double>& frequencies_hz);
// {"frequencies_hz", "roads", "outputs": {NAME: {"unit", "response"}}}
nlohmann::json to_json(const FrfResult& r);
// frequency_hz,output,road,re,im (17 digits)
std::string to_csv(const FrfResult& r);

// RMS values keyed "family.member" ("sws.fl"): Flat keeps the keys; Nested
// gives {"sws": {"fl": ...}} (keys without a dot stay at the top).
enum class RmsLayout { Flat, Nested };
nlohmann::json rms_json(const std::map<std::string, double>& rms, RmsLayout layout);

}  // namespace hydronet

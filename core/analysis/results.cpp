#include <hydronet/analysis/results.hpp>

#include <cmath>
#include <memory>
#include <sstream>

#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/parallel.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/vehicle/coupled_response.hpp>

namespace hydronet {

using nlohmann::json;

json complex_json(cplx z) { return json::array({z.real(), z.imag()}); }

cplx complex_from_json(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json matrix_json(const Eigen::MatrixXcd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(complex_json(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

namespace {
cplx s_at(double f_hz) { return {0.0, 2.0 * M_PI * f_hz}; }
}  // namespace

ImpedanceResult port_impedance(const Network& network, const std::vector<std::string>& ports,
                               const std::vector<double>& frequencies_hz, int jobs) {
  check_frequencies(frequencies_hz, "frequencies_hz");
  const auto np = static_cast<Eigen::Index>(ports.size());
  ImpedanceResult r;
  r.frequencies_hz = frequencies_hz;
  r.ports = ports;
  r.impedance.assign(frequencies_hz.size(), Eigen::MatrixXcd(np, np));
  for_each_parallel(
      frequencies_hz.size(), resolve_jobs(jobs),
      [&] { return std::make_unique<PortImpedance>(network, ports); },
      [&](auto& pz) {
        Eigen::MatrixXcd z;
        pz->compute(s_at(frequencies_hz.front()), z);
      },
      [&](auto& pz, std::size_t k) { pz->compute(s_at(frequencies_hz[k]), r.impedance[k]); });
  return r;
}

json to_json(const ImpedanceResult& r) {
  json imp = json::array();
  for (const auto& z : r.impedance) imp.push_back(matrix_json(z));
  return {{"frequencies_hz", r.frequencies_hz}, {"ports", r.ports}, {"impedance", imp}};
}

namespace {
// A NaN without its sign bit: the CSV says "nan", as the tables do, never "-nan".
double csv_value(double v) { return std::isnan(v) ? std::fabs(v) : v; }
}  // namespace

std::string to_csv(const ImpedanceResult& r) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3\n";
  const std::size_t np = r.ports.size();
  for (std::size_t k = 0; k < r.frequencies_hz.size(); ++k)
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < np; ++j) {
        const cplx z = r.impedance[k](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        csv << r.frequencies_hz[k] << ',' << r.ports[i] << ',' << r.ports[j] << ',' << csv_value(z.real())
            << ',' << csv_value(z.imag()) << '\n';
      }
  return csv.str();
}

TransferResult transfer_ratios(const Network& network, const std::string& from,
                               const std::vector<std::string>& to, const std::vector<double>& frequencies_hz,
                               int jobs) {
  check_frequencies(frequencies_hz, "frequencies_hz");
  TransferResult r;
  r.frequencies_hz = frequencies_hz;
  r.from = from;
  r.to = to;
  r.transfer.assign(frequencies_hz.size(), Eigen::VectorXcd(static_cast<Eigen::Index>(to.size())));
  for_each_parallel(
      frequencies_hz.size(), resolve_jobs(jobs),
      [&] { return std::make_unique<TransferRatio>(network, from, to); },
      [&](auto& tr) {
        Eigen::VectorXcd h;
        tr->compute(s_at(frequencies_hz.front()), h);
      },
      [&](auto& tr, std::size_t k) { tr->compute(s_at(frequencies_hz[k]), r.transfer[k]); });
  return r;
}

json to_json(const TransferResult& r) {
  json t = json::array();
  for (const auto& h : r.transfer) {
    json row = json::array();
    for (Eigen::Index i = 0; i < h.size(); ++i) row.push_back(complex_json(h[i]));
    t.push_back(row);
  }
  return {{"frequencies_hz", r.frequencies_hz}, {"from", r.from}, {"to", r.to}, {"transfer", t}};
}

json modes_json(const std::vector<Mode>& modes, const std::vector<std::string>& dofs, ModeDetail detail) {
  json list = json::array();
  for (const Mode& m : modes) {
    json e = {{"frequency_hz", m.frequency_hz},
              {"damping_ratio", m.damping_ratio},
              {"dominant_dof", m.dominant_dof}};
    if (detail == ModeDetail::Full) {
      json shape = json::object();
      for (std::size_t j = 0; j < dofs.size() && j < m.shape.size(); ++j)
        shape[dofs[j]] = complex_json(m.shape[j]);
      e["eigenvalue"] = complex_json(m.eigenvalue);
      e["shape"] = shape;
    }
    list.push_back(e);
  }
  return list;
}

json to_json(const std::vector<ModeStiffnessResult>& results) {
  json list = json::array();
  for (const auto& r : results) {
    json e;
    e["body"] = {{"stiffness", matrix_json(Eigen::MatrixXd(r.body_stiffness))},
                 {"damping", matrix_json(Eigen::MatrixXd(r.body_damping))}};
    if (r.has_wheel_stations)
      e["wheel_station"] = {{"stiffness", matrix_json(Eigen::MatrixXd(r.wheel_station_stiffness))},
                            {"damping", matrix_json(Eigen::MatrixXd(r.wheel_station_damping))}};
    list.push_back(e);
  }
  return list;
}

json to_json(const PaperClosedForm& cf) {
  return {{"body",
           {{"stiffness", matrix_json(Eigen::MatrixXd(cf.stiffness))},
            {"damping", matrix_json(Eigen::MatrixXd(cf.damping))}}},
          {"capacity", cf.capacity},
          {"sum_s_hat", cf.sum_s_hat},
          {"sum_s_tilde_l", cf.roll_term}};
}

namespace {

std::vector<OutputDef> chosen_outputs(const VehicleModel& v, const std::vector<std::string>& names) {
  std::vector<OutputDef> all = standard_outputs(v);
  if (names.empty() || (names.size() == 1 && names[0] == "all")) return all;
  std::vector<std::string> known;
  for (const auto& d : all) known.push_back(d.name);
  std::vector<OutputDef> chosen;
  std::string bad;  // one line per unknown name
  for (const auto& name : names) {
    const OutputDef* found = nullptr;
    for (const auto& d : all)
      if (d.name == name) found = &d;
    if (found)
      chosen.push_back(*found);
    else
      bad += (bad.empty() ? "" : "\n") + ("no output named '" + name + "'") + did_you_mean(name, known) +
             "; outputs: " + join(known);
  }
  if (!bad.empty()) throw InputError::for_field("outputs", bad);
  return chosen;
}

}  // namespace

FrfResult frequency_responses(const SystemModel& system, const std::vector<std::string>& outputs,
                              const std::string& road, const std::vector<double>& frequencies_hz) {
  check_frequencies(frequencies_hz, "frequencies_hz");
  const VehicleModel& v = system.vehicle;
  FrfResult r;
  r.frequencies_hz = frequencies_hz;
  r.outputs = chosen_outputs(v, outputs);
  if (v.road_inputs.empty()) throw InputError(v.file + ": the vehicle has no road inputs to respond to");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < v.road_inputs.size(); ++i) {
    names.push_back(v.road_inputs[i].name);
    if (road.empty() || v.road_inputs[i].name == road) {
      r.roads.push_back(v.road_inputs[i].name);
      r.road_index.push_back(static_cast<int>(i));
    }
  }
  if (r.roads.empty())
    throw InputError::for_field("road", "no road input named '" + road + "'" + did_you_mean(road, names) +
                                            "; road inputs: " + join(names));
  r.response.resize(frequencies_hz.size());
  CoupledResponse resp(system);
  Eigen::MatrixXcd x;
  for (std::size_t k = 0; k < frequencies_hz.size(); ++k) {
    const cplx s = s_at(frequencies_hz[k]);
    resp.compute(s, x);
    for (const OutputDef& d : r.outputs) {
      r.response[k].push_back(evaluate_output(d, s, x));
      const Eigen::RowVectorXcd& h = r.response[k].back();
      require_finite(h.data(), static_cast<std::size_t>(h.size()), frequencies_hz[k], [&](std::size_t c) {
        return "output '" + d.name + "' per m of road input '" + v.road_inputs[c].name + "'";
      });
    }
  }
  return r;
}

json to_json(const FrfResult& r) {
  json outs = json::object();
  for (std::size_t o = 0; o < r.outputs.size(); ++o) {
    json per_f = json::array();
    for (std::size_t k = 0; k < r.frequencies_hz.size(); ++k) {
      json row = json::array();
      for (int c : r.road_index) row.push_back(complex_json(r.response[k][o][c]));
      per_f.push_back(row);
    }
    outs[r.outputs[o].name] = {{"unit", r.outputs[o].unit + " m^-1"}, {"response", per_f}};
  }
  return {{"frequencies_hz", r.frequencies_hz}, {"roads", r.roads}, {"outputs", outs}};
}

std::string to_csv(const FrfResult& r) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "frequency_hz,output,road,re,im\n";
  for (std::size_t k = 0; k < r.frequencies_hz.size(); ++k)
    for (std::size_t o = 0; o < r.outputs.size(); ++o)
      for (std::size_t i = 0; i < r.roads.size(); ++i) {
        const cplx h = r.response[k][o][r.road_index[i]];
        csv << r.frequencies_hz[k] << ',' << r.outputs[o].name << ',' << r.roads[i] << ','
            << csv_value(h.real()) << ',' << csv_value(h.imag()) << '\n';
      }
  return csv.str();
}

json rms_json(const std::map<std::string, double>& rms, RmsLayout layout) {
  json out = json::object();
  for (const auto& kv : rms) {
    const auto dot = kv.first.find('.');
    if (layout == RmsLayout::Flat || dot == std::string::npos)
      out[kv.first] = kv.second;
    else
      out[kv.first.substr(0, dot)][kv.first.substr(dot + 1)] = kv.second;
  }
  return out;
}

}  // namespace hydronet

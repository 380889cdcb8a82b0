// The Python module `hydronet` (pybind11): the library's calls with NumPy
// arrays in and out. Every number comes from the same C++ functions the CLI
// calls, so results are bit-identical to `hydronet ... --json`.
//
// Conventions kept from the C++ API: SI units, frequencies in Hz, complex
// phasors; Z has shape (F, P, P) with Z[k, i, j] = p_i / q_j at freqs_hz[k].
// Errors: hydronet::InputError -> hydronet.InputError (a ValueError) with the
// message the CLI prints after "hydronet: error: ". Long calls release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <hydronet/hydronet.hpp>

namespace py = pybind11;
using namespace hydronet;

namespace {

using CArray = py::array_t<std::complex<double>>;
using DArray = py::array_t<double>;

// str or os.PathLike -> path string.
std::string fspath(const py::object& path) {
  return py::cast<std::string>(py::module_::import("os").attr("fspath")(path));
}

// Frequencies as the library checks them: finite and > 0 Hz.
std::vector<double> frequencies(const std::vector<double>& freqs_hz) {
  check_frequencies(freqs_hz, "freqs_hz");
  return freqs_hz;
}

py::dict parameters_dict(const ParameterTable& table) {
  py::dict d;
  for (const auto& [name, p] : table) d[py::str(name)] = p.value;
  return d;
}

CArray complex_array(const std::vector<py::ssize_t>& shape) { return CArray(shape); }

// ---------------------------------------------------------------------------
// Netlist-level analyses

CArray impedance(const Netlist& nl, const std::vector<std::string>& ports,
                 const std::vector<double>& freqs_hz) {
  const std::vector<double> freqs = frequencies(freqs_hz);
  ImpedanceResult r;
  {
    py::gil_scoped_release release;
    const Network net = nl.build(default_registry(), BuildOptions::port_analyses());
    solve_all(nl.file(), [&] { r = port_impedance(net, ports, freqs); });
  }
  const auto nf = static_cast<py::ssize_t>(freqs.size()), np = static_cast<py::ssize_t>(ports.size());
  CArray out = complex_array({nf, np, np});
  auto a = out.mutable_unchecked<3>();
  for (py::ssize_t k = 0; k < nf; ++k)
    for (py::ssize_t i = 0; i < np; ++i)
      for (py::ssize_t j = 0; j < np; ++j) a(k, i, j) = r.impedance[k](i, j);
  return out;
}

CArray transfer(const Netlist& nl, const std::string& from, const std::vector<std::string>& to,
                const std::vector<double>& freqs_hz) {
  const std::vector<double> freqs = frequencies(freqs_hz);
  TransferResult r;
  {
    py::gil_scoped_release release;
    const Network net = nl.build(default_registry(), BuildOptions::port_analyses());
    solve_all(nl.file(), [&] { r = transfer_ratios(net, from, to, freqs); });
  }
  const auto nf = static_cast<py::ssize_t>(freqs.size()), nt = static_cast<py::ssize_t>(to.size());
  CArray out = complex_array({nf, nt});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < nf; ++k)
    for (py::ssize_t i = 0; i < nt; ++i) a(k, i) = r.transfer[k](i);
  return out;
}

// ---------------------------------------------------------------------------
// System-level analyses

std::vector<int> choose_roads(const VehicleModel& v, const std::vector<std::string>& wanted) {
  if (v.road_inputs.empty()) throw InputError(v.file + ": the vehicle has no road inputs to respond to");
  std::vector<std::string> names;
  for (const auto& r : v.road_inputs) names.push_back(r.name);
  std::vector<int> roads;
  if (wanted.empty()) {
    for (std::size_t r = 0; r < names.size(); ++r) roads.push_back(static_cast<int>(r));
    return roads;
  }
  for (const auto& w : wanted) {
    int found = -1;
    for (std::size_t r = 0; r < names.size(); ++r)
      if (names[r] == w) found = static_cast<int>(r);
    if (found < 0)
      throw InputError::for_field("inputs", "inputs: no road input named '" + w + "'" +
                                                did_you_mean(w, names) + "; road inputs: " + join(names));
    roads.push_back(found);
  }
  return roads;
}

py::dict frf(const System& sys, const std::vector<std::string>& outputs,
             const std::vector<std::string>& inputs, const std::vector<double>& freqs_hz) {
  const std::vector<double> freqs = frequencies(freqs_hz);
  FrfResult r;
  std::vector<int> roads;
  std::vector<std::string> road_names;
  {
    py::gil_scoped_release release;
    const SystemModel model = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
    roads = choose_roads(model.vehicle, inputs);
    for (int c : roads) road_names.push_back(model.vehicle.road_inputs[c].name);
    solve_all(sys.file(), [&] { r = frequency_responses(model, outputs, "", freqs); });
  }
  const auto nf = static_cast<py::ssize_t>(freqs.size()), no = static_cast<py::ssize_t>(r.outputs.size()),
             nr = static_cast<py::ssize_t>(roads.size());
  CArray arr = complex_array({nf, no, nr});
  auto a = arr.mutable_unchecked<3>();
  for (py::ssize_t k = 0; k < nf; ++k)
    for (py::ssize_t o = 0; o < no; ++o)
      for (py::ssize_t c = 0; c < nr; ++c) a(k, o, c) = r.response[k][o][roads[c]];
  py::list onames, units, rnames;
  for (const OutputDef& d : r.outputs) {
    onames.append(d.name);
    units.append(d.unit + " m^-1");
  }
  for (const auto& name : road_names) rnames.append(name);
  py::dict out;
  out["frequencies_hz"] = DArray(nf, freqs.data());
  out["outputs"] = onames;
  out["units"] = units;
  out["inputs"] = rnames;
  out["response"] = arr;
  return out;
}

py::list modes(const System& sys_in, bool undamped, int segments) {
  System sys = sys_in;
  if (segments < 0 || segments > 1000)
    throw InputError::for_field("segments",
                                "segments = " + std::to_string(segments) + " violates 1 <= segments <= 1000");
  if (segments > 0) sys.set_lumped_segments(segments);
  std::vector<Mode> ms;
  std::vector<std::string> dofs;
  {
    py::gil_scoped_release release;
    BuildOptions bo;
    bo.lossless = undamped;
    const SystemModel model = sys.build(default_registry(), bo);
    ModeOptions mo;
    mo.undamped = undamped;
    solve_all(sys.file(), [&] { ms = compute_modes(model, mo); });
    dofs = model.vehicle.dofs;
  }
  py::list out;
  for (const Mode& m : ms) {
    py::dict d, shape;
    d["frequency_hz"] = m.frequency_hz;
    d["damping_ratio"] = m.damping_ratio;
    d["eigenvalue"] = m.eigenvalue;
    d["dominant_dof"] = m.dominant_dof;
    for (std::size_t j = 0; j < dofs.size(); ++j) shape[py::str(dofs[j])] = m.shape[j];
    d["shape"] = shape;
    out.append(d);
  }
  return out;
}

// One n x n matrix per frequency, stacked (n: the matrix's size).
template <class Matrix>
DArray stack(const std::vector<ModeStiffnessResult>& rs, Matrix ModeStiffnessResult::*m) {
  const Eigen::Index n = rs.empty() ? 0 : (rs.front().*m).rows();
  DArray out({static_cast<py::ssize_t>(rs.size()), static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(n)});
  auto a = out.mutable_unchecked<3>();
  for (std::size_t k = 0; k < rs.size(); ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) a(static_cast<py::ssize_t>(k), i, j) = (rs[k].*m)(i, j);
  return out;
}

py::dict stiffness(const System& sys, const std::vector<double>& freqs_hz) {
  const std::vector<double> freqs = frequencies(freqs_hz);
  std::vector<ModeStiffnessResult> res;
  {
    py::gil_scoped_release release;
    if (!sys.netlist()) throw InputError(sys.file() + ": the system has no netlist: nothing adds stiffness");
    const SystemModel model = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
    solve_all(sys.file(), [&] { res = added_mode_stiffness(model, freqs); });
  }
  py::dict out;
  out["frequencies_hz"] = DArray(static_cast<py::ssize_t>(freqs.size()), freqs.data());
  // The body modes the vehicle has (a roll-plane half car: bounce, roll).
  out["body_order"] = res.empty() ? std::vector<std::string>{} : res.front().body_modes;
  out["body_stiffness"] = stack(res, &ModeStiffnessResult::body_stiffness);
  out["body_damping"] = stack(res, &ModeStiffnessResult::body_damping);
  if (!res.empty() && res.front().has_wheel_stations) {
    out["wheel_station_order"] = std::vector<std::string>{"bounce", "pitch", "roll", "warp"};
    out["wheel_station_stiffness"] = stack(res, &ModeStiffnessResult::wheel_station_stiffness);
    out["wheel_station_damping"] = stack(res, &ModeStiffnessResult::wheel_station_damping);
  }
  return out;
}

py::dict response(const System& sys, std::optional<double> speed_kmh, const std::string& road,
                  const std::string& coherence, double band_min_hz, double band_max_hz, double tolerance) {
  RandomResponse r;
  double speed = 0;
  {
    py::gil_scoped_release release;
    const SystemModel m = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
    speed = speed_kmh ? *speed_kmh : m.operating_point.speed_kmh;
    check_speed_kmh(speed);
    const RoadInputs inputs(m.vehicle, RoadSpectrum::parse(road), speed / 3.6, parse_coherence(coherence));
    RandomResponseOptions ro;
    ro.f_min_hz = band_min_hz;
    ro.f_max_hz = band_max_hz;
    ro.tolerance = tolerance;
    solve_all(sys.file(), [&] { r = random_response(m, inputs, ro); });
  }
  py::dict out, rms, loads, psd;
  for (const auto& [k, v] : r.rms) rms[py::str(k)] = v;
  for (const auto& [k, v] : r.static_load) loads[py::str(k)] = v;
  for (const auto& [k, v] : r.psd) psd[py::str(k)] = DArray(static_cast<py::ssize_t>(v.size()), v.data());
  out["speed_kmh"] = speed;
  out["rms"] = rms;
  out["static_load"] = loads;
  out["grid_points"] = r.grid_points;
  out["converged"] = r.converged;
  out["last_change"] = r.last_change;
  out["psd_frequencies_hz"] = DArray(static_cast<py::ssize_t>(r.psd_freqs_hz.size()), r.psd_freqs_hz.data());
  out["psd"] = psd;
  return out;
}

// ---------------------------------------------------------------------------
// Transient

TransientOptions transient_options(double t_end, double dt, double rtol,
                                   const std::vector<std::string>& outputs, int max_order, long max_steps,
                                   const std::string& model, const std::vector<std::string>& initial) {
  TransientOptions o;
  o.model = model;
  o.initial = initial;
  o.t_end = t_end;
  o.dt_output = dt;
  o.rtol = rtol;
  o.outputs = outputs;
  o.max_order = max_order;
  o.max_steps = max_steps;
  check_transient_options(o);
  return o;
}

// The result as the CLI's --json has it, with NumPy arrays; a failed run
// returns its samples with complete = False and 'failure' (the CLI's message).
py::dict transient_dict(const TransientResult& r) {
  py::dict out, series, units;
  out["time"] = DArray(static_cast<py::ssize_t>(r.time.size()), r.time.data());
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    series[py::str(r.names[i])] = DArray(static_cast<py::ssize_t>(r.values[i].size()), r.values[i].data());
    units[py::str(r.names[i])] = r.units[i];
  }
  units["time"] = "s";
  out["outputs"] = series;
  out["units"] = units;
  out["complete"] = r.complete;
  if (!r.complete) out["failure"] = r.failure;
  out["steps"] = r.steps;
  return out;
}

py::dict transient_system(const System& sys_in, const std::vector<std::string>& inputs, double t_end,
                          double dt, double rtol, const std::optional<std::vector<std::string>>& outputs,
                          int max_order, long max_steps, std::optional<double> speed_kmh, int segments,
                          const std::string& model_kind, const std::vector<std::string>& initial,
                          bool lift_off) {
  System sys = sys_in;
  if (segments > 0) sys.set_lumped_segments(segments);
  TransientInputs in = parse_transient_inputs(inputs);
  in.speed_kmh = speed_kmh.value_or(0.0);
  TransientOptions o = transient_options(t_end, dt, rtol, outputs.value_or(std::vector<std::string>{}),
                                         max_order, max_steps, model_kind, initial);
  o.tyre_lift_off = lift_off;
  TransientResult r;
  {
    py::gil_scoped_release release;
    const SystemModel model = sys.build(default_registry());
    solve_all(sys.file(), [&] { r = transient(model, in, o); });
  }
  return transient_dict(r);
}

py::dict transient_netlist(const Netlist& nl, const std::vector<std::string>& inputs, double t_end, double dt,
                           double rtol, const std::optional<std::vector<std::string>>& outputs, int max_order,
                           long max_steps, int segments, const std::string& model,
                           const std::vector<std::string>& initial) {
  const TransientInputs in = parse_transient_inputs(inputs);
  const TransientOptions o = transient_options(t_end, dt, rtol, outputs.value_or(std::vector<std::string>{}),
                                               max_order, max_steps, model, initial);
  TransientResult r;
  {
    py::gil_scoped_release release;
    BuildOptions b;
    b.distributed_as_lumped_segments = segments > 0 ? segments : 4;
    const Network net = nl.build(default_registry(), b);
    solve_all(nl.file(), [&] { r = transient(net, in, o); });
  }
  return transient_dict(r);
}

// The keys of `hydronet equilibrium --json`.
py::dict equilibrium_dict(const System& sys) {
  Equilibrium eq;
  {
    py::gil_scoped_release release;
    solve_all(sys.file(), [&] { eq = static_equilibrium(sys, default_registry()); });
  }
  py::dict out, dofs, tyres;
  out["system"] = sys.file();
  out["iterations"] = eq.iterations;
  out["converged"] = eq.converged;
  for (const auto& d : eq.dofs) dofs[py::str(d.name)] = d.value;
  out["dofs"] = dofs;
  py::list struts, accs, nodes;
  for (const auto& st : eq.struts)
    struts.append(py::dict(py::arg("name") = st.name, py::arg("node") = st.node,
                           py::arg("compression") = st.compression, py::arg("force") = st.force,
                           py::arg("preload") = st.preload));
  out["struts"] = struts;
  for (const auto& t : eq.tyres) tyres[py::str(t.name)] = t.load;
  out["tyre_loads"] = tyres;
  for (const auto& a : eq.accumulators)
    accs.append(py::dict(py::arg("name") = a.name, py::arg("node") = a.node, py::arg("island") = a.island,
                         py::arg("charge_pressure") = a.charge_pressure, py::arg("pressure") = a.pressure,
                         py::arg("gas_volume") = a.gas_volume,
                         py::arg("charge_gas_volume") = a.charge_gas_volume));
  out["accumulators"] = accs;
  for (const auto& n : eq.nodes)
    nodes.append(py::dict(py::arg("name") = n.name, py::arg("island") = n.island,
                          py::arg("charge") = n.charge, py::arg("pressure") = n.pressure));
  out["nodes"] = nodes;
  return out;
}

System at_equilibrium_py(const System& sys) {
  py::gil_scoped_release release;
  Equilibrium eq;
  solve_all(sys.file(), [&] { eq = static_equilibrium(sys, default_registry()); });
  return at_equilibrium(sys, eq);
}

// ---------------------------------------------------------------------------
// Handling

py::dict handling_dict(const HandlingResult& r) {
  py::dict out, share, lltr;
  const auto col = [](const std::vector<double>& v) {
    return DArray(static_cast<py::ssize_t>(v.size()), v.data());
  };
  out["file"] = r.file;
  out["weight"] = r.weight;
  out["roll_gradient_deg_per_g"] = r.roll_gradient * standard_gravity * (180.0 / M_PI);  // as the CLI
  for (std::size_t i = 0; i < r.axles.size(); ++i) {
    share[py::str(r.axles[i])] = r.roll_share[i];
    lltr[py::str(r.axles[i])] = col(r.lltr[i]);
  }
  out["roll_moment_share"] = share;
  out["ay"] = col(r.ay);
  out["lltr"] = lltr;
  out["roll"] = col(r.roll);
  py::dict loads;
  for (std::size_t t = 0; t < r.tyres.size(); ++t) loads[py::str(r.tyres[t])] = col(r.tyre_load[t]);
  out["tyre_load"] = loads;
  py::list lifts;
  for (const auto& l : r.lifts) lifts.append(py::make_tuple(l.tyre, l.ay));
  out["lifts"] = lifts;
  out["first_lift_ay"] = r.first_lift_ay;
  out["rollover_ay"] = r.rollover_ay;
  out["circuit_convergence"] = r.circuit_convergence;
  return out;
}

py::object handling_py(const System& sys, const std::optional<System>& compare, bool p_delta, double ay_max_g,
                       int points) {
  HandlingOptions o;
  o.p_delta = p_delta;
  o.ay_max = ay_max_g * standard_gravity;
  o.table_points = points;
  std::vector<HandlingResult> rs;
  {
    py::gil_scoped_release release;
    for (const System* s : {&sys, compare ? &*compare : nullptr}) {
      if (!s) continue;
      const SystemModel model = s->build(default_registry(), SystemBuildOptions::frequency_domain());
      solve_all(s->file(), [&] { rs.push_back(handling(model, o)); });
    }
  }
  if (rs.size() == 1) return handling_dict(rs[0]);
  return py::make_tuple(handling_dict(rs[0]), handling_dict(rs[1]));
}

// ---------------------------------------------------------------------------
// Sweeps

// vary: {name: "START:STOP:COUNT[:log]" | [v1, v2, ...]}, in the dict's order
// (the last variable runs fastest, as on the CLI).
std::vector<SweepVariable> sweep_variables(const py::dict& vary) {
  std::vector<SweepVariable> vars;
  for (const auto& [key, value] : vary) {
    const std::string name = py::cast<std::string>(key);
    std::string spec;
    if (py::isinstance<py::str>(value)) {
      spec = name + "=" + py::cast<std::string>(value);
    } else {
      std::vector<double> values;
      try {
        values = py::cast<std::vector<double>>(value);
      } catch (const py::cast_error&) {
        throw InputError::for_field(
            "vary", "vary['" + name + "']: expected \"START:STOP:COUNT[:log]\" or a list of numbers");
      }
      spec = name + "=";
      for (std::size_t i = 0; i < values.size(); ++i) spec += (i ? "," : "") + format_number(values[i]);
    }
    vars.push_back(parse_sweep_variable(spec));
  }
  return vars;
}

py::str sweep(const std::string& system, const py::dict& vary, const std::vector<std::string>& metrics,
              int jobs, const std::vector<std::string>& sets, std::optional<double> speed_kmh,
              const std::string& road, const std::string& coherence, const std::string& checkpoint,
              bool resume) {
  SweepSpec spec;
  spec.system = system;
  spec.sets = sets;
  spec.variables = sweep_variables(vary);
  spec.metrics = metrics;
  spec.road = road;
  spec.coherence = coherence;
  spec.speed_kmh = speed_kmh;
  std::optional<SweepResult> result;
  {
    py::gil_scoped_release release;
    const SweepEvaluator evaluator(spec, default_registry());
    std::atomic<bool> cancel{false};
    SweepRunnerOptions ro;
    ro.jobs = jobs;  // 0: every core
    ro.cancel = &cancel;
    ro.checkpoint = checkpoint;
    ro.resume = resume;
    SweepRunner runner(evaluator, ro);
    // The runner works on its own thread; this one looks for Ctrl-C, which
    // Python sees only on the main thread with the GIL held.
    SweepStatus status = SweepStatus::finished;
    std::exception_ptr failure;
    std::atomic<bool> done{false};
    std::thread worker([&] {
      try {
        status = runner.evaluate();
      } catch (...) {
        failure = std::current_exception();
      }
      done = true;
    });
    bool interrupted = false;
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      py::gil_scoped_acquire acquire;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        cancel = true;  // the workers finish their current points; the checkpoint is kept
        interrupted = true;
      }
    }
    worker.join();
    if (interrupted) {
      py::gil_scoped_acquire acquire;
      throw py::error_already_set();
    }
    if (failure) std::rethrow_exception(failure);
    if (status != SweepStatus::finished) throw InputError("sweep: stopped before every point was evaluated");
    result = runner.finish({});
  }
  return py::str(dump_json(result->to_json()));
}

}  // namespace

PYBIND11_MODULE(_hydronet, m) {
  m.doc() = "hydronet: hydraulic networks coupled to vehicles, in the frequency domain (C++ core).";
  m.attr("__version__") = HYDRONET_VERSION_STRING;

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() = py::str(
      "Bad input (a ValueError): the message is what the CLI prints after 'hydronet: error: ', naming "
      "the file, JSON pointer, component, value and the rule broken; one problem per line.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  py::class_<Netlist>(m, "Netlist",
                      "A netlist file with its includes and parameters (docs/netlist-format.md).")
      .def_static(
          "load", [](const py::object& path) { return Netlist::load(fspath(path)); }, py::arg("path"),
          "Reads a netlist and its includes. Raises InputError naming every problem found.")
      .def("set", &Netlist::set, py::arg("name"), py::arg("value"),
           "Overrides a named parameter [SI] (the CLI's --set NAME=VALUE).")
      .def(
          "set",
          [](Netlist& nl, const std::string& name, const std::string& value) {
            nl.set_from_string(name + "=" + value);
          },
          py::arg("name"), py::arg("value"),
          "Overrides a named parameter with a quantity such as \"35 bar\" (checked against its unit).")
      .def_property_readonly(
          "parameters", [](const Netlist& nl) { return parameters_dict(nl.parameters()); },
          "The named parameters and their values [SI], overrides applied.")
      .def_property_readonly("file", &Netlist::file, "The netlist's path as given.")
      .def_property_readonly("files", &Netlist::files, "Every file read: the netlist and its includes.")
      .def_property_readonly("description", &Netlist::description, "The netlist's \"description\".")
      .def(
          "check",
          [](const Netlist& nl) {
            NetlistCheck c;
            {
              py::gil_scoped_release release;
              c = check_netlist(nl, default_registry());
            }
            py::dict d, fluid;
            d["description"] = c.description;
            d["num_components"] = c.num_components;
            d["components_by_type"] = c.components_by_type;
            d["num_nodes"] = c.num_nodes;
            d["unknowns"] = c.unknowns;
            d["nonzeros"] = c.nonzeros;
            fluid["density"] = c.density;
            fluid["kinematic_viscosity"] = c.kinematic_viscosity;
            fluid["bulk_modulus"] = c.bulk_modulus;
            d["fluid"] = fluid;
            d["single_connection_nodes"] = c.single_connection_nodes;
            d["notes"] = c.notes;
            return d;
          },
          "Validates the netlist as `hydronet check` does: raises InputError with every problem, else "
          "returns the summary (components by type, nodes, unknowns, non-zeros, fluid [SI]) and the "
          "notes `hydronet check` prints.")
      .def(
          "to_dot", [](const Netlist& nl) { return netlist_diagram(nl, default_registry()); },
          "The circuit diagram as Graphviz DOT text, as `hydronet draw NETLIST` writes it: components "
          "labelled with their parameters, nodes, the tank, one cluster per sub-circuit instance. Raises "
          "InputError when the netlist does not build.")
      .def("__repr__", [](const Netlist& nl) { return "<hydronet.Netlist '" + nl.file() + "'>"; });

  py::class_<System>(m, "System", "A vehicle, optionally with a netlist attached (docs/vehicle-format.md).")
      .def_static(
          "load", [](const py::object& path) { return System::load(fspath(path)); }, py::arg("path"),
          "Reads a system file (or a vehicle file) with its vehicle and netlist. Raises InputError.")
      .def("set", &System::set, py::arg("name"), py::arg("value"),
           "Overrides a parameter of the netlist and/or the vehicle, whichever defines it [SI].")
      .def(
          "set",
          [](System& sys, const std::string& name, const std::string& value) {
            sys.set_from_string(name + "=" + value);
          },
          py::arg("name"), py::arg("value"),
          "Overrides a parameter with a quantity such as \"35 bar\" (checked against its unit).")
      .def_property_readonly(
          "parameters",
          [](const System& s) {
            py::dict d = parameters_dict(s.vehicle().parameters());
            if (s.netlist())
              for (const auto& [k, v] : s.netlist()->parameters()) d[py::str(k)] = v.value;
            return d;
          },
          "The vehicle's and the netlist's named parameters [SI].")
      .def_property_readonly("file", &System::file, "The system's path as given.")
      .def_property_readonly("files", &System::files,
                             "Every file read: the system, the vehicle, the netlist and its includes.")
      .def_property_readonly("has_netlist", &System::has_netlist, "Whether a netlist is attached.")
      .def(
          "to_dot", [](const System& s) { return system_diagram(s, default_registry()); },
          "The circuit diagram as Graphviz DOT text, as `hydronet draw SYSTEM` writes it: the netlist's "
          "diagram with each cylinder's strut node tied to the vehicle strut it is attached to.")
      .def("__repr__", [](const System& s) { return "<hydronet.System '" + s.file() + "'>"; });

  m.def("impedance", &impedance, py::arg("netlist"), py::arg("ports"), py::arg("freqs_hz"),
        "Port impedance matrices Z [Pa s m^-3], complex array (F, P, P): p = Z q with q injected into the "
        "network at the ports.");
  m.def("transfer", &transfer, py::arg("netlist"), py::arg("from_node"), py::arg("to"), py::arg("freqs_hz"),
        "Pressure transfer ratios p_to / p_from for a flow injected at from_node, complex array (F, T).");
  m.def(
      "frf",
      [](const System& sys, const std::optional<std::vector<std::string>>& outputs,
         const std::optional<std::vector<std::string>>& inputs, const std::vector<double>& freqs_hz) {
        return frf(sys, outputs.value_or(std::vector<std::string>{}),
                   inputs.value_or(std::vector<std::string>{}), freqs_hz);
      },
      py::arg("system"), py::arg("outputs"), py::arg("inputs"), py::arg("freqs_hz"),
      "Frequency responses of named outputs per metre of each road input: a dict with 'response' "
      "(complex array (F, O, I)), 'frequencies_hz', 'outputs', 'units', 'inputs'. None or []: all.");
  m.def("modes", &modes, py::arg("system"), py::arg("undamped") = false, py::arg("segments") = 0,
        "Natural frequencies [Hz], damping ratios, eigenvalues and shapes of the coupled lumped system, as "
        "a list of dicts sorted by frequency. segments: lumped segments per distributed line (0: the "
        "system's).");
  m.def("stiffness", &stiffness, py::arg("system"), py::arg("freqs_hz"),
        "Added mode stiffness [N m^-1, N m rad^-1] and damping [N s m^-1, N m s rad^-1] of the system's "
        "network: body (F, 3, 3) [bounce, pitch, roll] and, with wheel stations, (F, 4, 4). Positive = the "
        "circuit stiffens / damps the mode.");
  m.def("response", &response, py::arg("system"), py::arg("speed_kmh") = py::none(),
        py::arg("road") = "gravel", py::arg("coherence") = "isotropic", py::arg("band_min_hz") = 0.5,
        py::arg("band_max_hz") = 80.0, py::arg("tolerance") = 1e-3,
        "Random-road response: a dict with 'rms' (keys of `hydronet response --json`), 'static_load' [N], "
        "'psd_frequencies_hz' and 'psd' (one-sided PSDs, NumPy arrays), 'grid_points', 'converged'.");
  m.def(
      "transient", &transient_system, py::arg("system"), py::arg("inputs"), py::arg("t_end"),
      py::arg("dt") = 0.0, py::arg("rtol") = 1e-6, py::arg("outputs") = py::none(), py::arg("max_order") = 2,
      py::arg("max_steps") = 10000000L, py::arg("speed_kmh") = py::none(), py::arg("segments") = 0,
      py::arg("model") = "nonlinear", py::arg("initial") = std::vector<std::string>{},
      py::arg("lift_off") = false,
      "Time-domain response (IDA) to road events, e.g. inputs=['bump:height=50 mm,track=left'], or lateral "
      "accelerations, e.g. ['step_steer:ay=3'] (lift_off: tyres may leave the ground): a dict with "
      "'time' [s], 'outputs' (NumPy arrays), 'units', 'complete', 'steps' and, when the integration failed, "
      "'failure' (the samples up to it are kept). model='linear' linearises every component (as the "
      "frequency domain); initial=['pressure.NODE=VALUE', ...] sets initial deviations. docs/transient.md.");
  m.def("transient", &transient_netlist, py::arg("netlist"), py::arg("inputs"), py::arg("t_end"),
        py::arg("dt") = 0.0, py::arg("rtol") = 1e-6, py::arg("outputs") = py::none(),
        py::arg("max_order") = 2, py::arg("max_steps") = 10000000L, py::arg("segments") = 0,
        py::arg("model") = "nonlinear", py::arg("initial") = std::vector<std::string>{},
        "Time-domain response of a netlist to its sources' waveforms, e.g. inputs=['src=step:t0=1 ms'], "
        "or from initial deviations, e.g. initial=['pressure.n=1e6'].");
  m.def("static_equilibrium", &equilibrium_dict, py::arg("system"),
        "Static equilibrium under gravity with the circuit (the gas law exact), as `hydronet equilibrium "
        "--json`: a dict with 'dofs' [m, rad], 'struts' (compression [m], force and preload [N]), "
        "'tyre_loads' [N], 'accumulators' and 'nodes' (absolute pressures [Pa]). docs/equilibrium.md.");
  m.def("at_equilibrium", &at_equilibrium_py, py::arg("system"),
        "A copy of the system linearised about its static equilibrium: each accumulator's working_pressure "
        "set to its pressure there (what --operating-point equilibrium does on the command line).");
  m.def("handling", &handling_py, py::arg("system"), py::arg("compare") = py::none(),
        py::arg("p_delta") = true, py::arg("ay_max_g") = 1.0, py::arg("points") = 21,
        "Steady-state handling (docs/handling.md): a dict with 'roll_gradient_deg_per_g', "
        "'roll_moment_share' per axle, 'ay' [m s^-2] with 'lltr' per axle and body 'roll' [rad], 'lifts' "
        "(tyre, a_y) in order, 'first_lift_ay' and 'rollover_ay' [m s^-2]; with compare, a pair of dicts.");
  m.def("_sweep", &sweep, py::arg("system"), py::arg("vary"), py::arg("metrics"), py::arg("jobs"),
        py::arg("sets"), py::arg("speed_kmh"), py::arg("road"), py::arg("coherence"), py::arg("checkpoint"),
        py::arg("resume"));
}

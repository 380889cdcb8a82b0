// hydronet: everything a user program needs, in one include.
//   #include <hydronet/hydronet.hpp>   // link hydronet::hydronet
// Layers (docs/architecture.md): base -> network -> vehicle -> analysis; the
// component library sits on network. Include single headers to build less.
// tools/check_layers.py checks that this lists every public header.
#pragma once

#include <hydronet/version.hpp>

#include <hydronet/base/constants.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/expression.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/limits.hpp>
#include <hydronet/base/parallel.hpp>
#include <hydronet/base/parameter.hpp>
#include <hydronet/base/parameter_table.hpp>
#include <hydronet/base/sha256.hpp>
#include <hydronet/base/units.hpp>

#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/component.hpp>
#include <hydronet/network/diagram.hpp>
#include <hydronet/network/fluid.hpp>
#include <hydronet/network/linear_solver.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/network/netlist_check.hpp>
#include <hydronet/network/network.hpp>
#include <hydronet/network/reference_docs.hpp>
#include <hydronet/network/registry.hpp>
#include <hydronet/network/series_parallel.hpp>
#include <hydronet/network/strut_stiffness.hpp>

#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/system.hpp>
#include <hydronet/vehicle/system_diagram.hpp>
#include <hydronet/vehicle/vehicle.hpp>
#include <hydronet/vehicle/wheel_stations.hpp>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/equilibrium.hpp>
#include <hydronet/analysis/handling.hpp>
#include <hydronet/analysis/iso2631.hpp>
#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/regression.hpp>
#include <hydronet/analysis/results.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/analysis/road_event.hpp>
#include <hydronet/analysis/sweep.hpp>
#include <hydronet/analysis/sweep/evaluator.hpp>
#include <hydronet/analysis/sweep/grid.hpp>
#include <hydronet/analysis/sweep/result_io.hpp>
#include <hydronet/analysis/sweep/runner.hpp>
#include <hydronet/analysis/sweep/selection.hpp>
#include <hydronet/analysis/transient.hpp>

#include <hydronet/components/register.hpp>

// Components that couple the hydraulic and mechanical domains.
#pragma once

#include <string>

#include <hydronet/network/registry.hpp>

namespace hydronet {

ComponentType cylinder_type();

// Chamber areas S_top, S_bottom [m^2] from either form of the Cylinder's
// parameters; false with a message (and the parameter to blame, or "").
bool cylinder_areas(const ParamValues& params, double& s_top, double& s_bottom, std::string& problem,
                    std::string& param);

}  // namespace hydronet

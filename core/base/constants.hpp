// Physical and unit-conversion constants, one definition each. Standard-specific
// factors live beside the code of their standard (ISO 2631 in
// analysis/iso2631.hpp, ISO 8608 in analysis/road.cpp).
#pragma once

namespace hydronet {

// 2 pi [rad per cycle]: omega [rad/s] = two_pi f [Hz]. Written as 2.0 * M_PI so
// that two_pi * x rounds exactly as the former 2.0 * M_PI * x did.
inline constexpr double two_pi = 2.0 * 3.14159265358979323846;

// Standard acceleration of gravity g_n [m s^-2] (3rd CGPM 1901; ISO 80000-3:2019, 3-9.1).
inline constexpr double standard_gravity = 9.80665;

// Speed conversion: v [m/s] = v [km/h] / kmh_per_m_per_s (1 km/h = 1000 m / 3600 s).
inline constexpr double kmh_per_m_per_s = 3.6;

}  // namespace hydronet

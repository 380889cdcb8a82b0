// Fluid transmission line: propagation operator and characteristic impedance
// of a uniform line for three friction models, and its two-port forms.
//
// With A = pi r^2, c = sqrt(beta_e/rho), Z0 = rho c / A, shunt admittance per
// unit length Y' = s A / beta_e and series impedance per unit length Z'(s):
//   Gamma = l sqrt(Z' Y')   [1],     Z_c = sqrt(Z' / Y')   [Pa s m^-3]
//   lossless:    Z' = s rho / A
//   linear:      Z' = s rho / A + 8 mu / (pi r^4)        (laminar, quasi-steady)
//   dissipative: Z' = (s rho / A) / (1 - B(kappa)),  B = 2 I1(kappa)/(kappa I0(kappa)),
//                kappa = r sqrt(s/nu)                    (laminar, frequency dependent)
// (Brown 1962; D'Souza & Oldenburger 1964; Stecki & Davis 1986.) For the
// dissipative model 1 - B = I2/I0 is evaluated as a product of Bessel ratios,
// which avoids the cancellation of 1 - B at low frequency.
//
// Transfer matrix (state v = [p, q], q positive from end 1 to end 2):
//   v2 = T v1,  T = [[cosh G, -Z_c sinh G], [-sinh G / Z_c, cosh G]],  det T = 1.
// Nodal admittance (flows INTO the line at each end):
//   [q1; q2] = (1/Z_c) [[coth G, -csch G], [-csch G, coth G]] [p1; p2].
#pragma once

#include <complex>

namespace hydronet::line {

using cplx = std::complex<double>;

enum class Friction { Lossless, Linear, Dissipative };

struct Geometry {
  double length;               // l [m]
  double radius;               // r [m], inner
  double density;              // rho [kg m^-3]
  double kinematic_viscosity;  // nu [m^2 s^-1]
  double bulk_modulus;         // beta_e [Pa], effective (fluid, air, wall)
};

struct Propagation {
  cplx gamma;  // Gamma = l sqrt(Z' Y') [1]
  cplx zc;     // Z_c [Pa s m^-3]
};

Propagation propagate(const Geometry& g, Friction friction, cplx s);

// Series impedance per unit length Z'(s) [Pa s m^-4].
cplx series_impedance_per_length(const Geometry& g, Friction friction, cplx s);

struct TwoPort {
  cplx a, b, c, d;  // v2 = [[a, b], [c, d]] v1
};
TwoPort transfer_matrix(const Propagation& p);

// y_self = coth(G)/Z_c, y_mutual = -csch(G)/Z_c, stable for large Re G.
void nodal_admittance(const Propagation& p, cplx& y_self, cplx& y_mutual);
// Exact Pi equivalent: y_shunt = tanh(G/2)/Z_c at each end, y_series = csch(G)/Z_c.
void pi_admittances(const Propagation& p, cplx& y_shunt, cplx& y_series);

// Ratios of modified Bessel functions of the first kind, complex argument with
// Re z >= 0: r0 = I1(z)/I0(z), r1 = I2(z)/I1(z). Continued fraction (backward
// recurrence) for moderate |z|, Hankel asymptotic series for large |z|.
void bessel_i_ratios(cplx z, cplx& r0, cplx& r1);

}  // namespace hydronet::line

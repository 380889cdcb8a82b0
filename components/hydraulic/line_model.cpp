#include <hydronet/components/hydraulic/line_model.hpp>

#include <cmath>

namespace hydronet::line {

void bessel_i_ratios(cplx z, cplx& r0, cplx& r1) {
  const double az = std::abs(z);
  if (az == 0.0) {
    r0 = 0.0;
    r1 = 0.0;
    return;
  }
  if (az >= 30.0 && z.real() >= 0.5 * az) {
    // I_nu(z) ~ e^z / sqrt(2 pi z) * sum_k (-1)^k a_k(nu) z^-k,
    // a_k(nu) = prod_{j=1..k} (4 nu^2 - (2j-1)^2) / (k! 8^k). The common
    // prefactor cancels in the ratios; the e^-z branch is negligible here.
    cplx sum[3] = {1.0, 1.0, 1.0};
    for (int nu = 0; nu < 3; ++nu) {
      cplx term = 1.0;
      const double mu = 4.0 * nu * nu;
      for (int k = 1; k <= 30; ++k) {
        term *= -(mu - (2.0 * k - 1) * (2.0 * k - 1)) / (k * 8.0 * z);
        sum[nu] += term;
        if (std::abs(term) < 1e-17 * std::abs(sum[nu])) break;
      }
    }
    r0 = sum[1] / sum[0];
    r1 = sum[2] / sum[1];
    return;
  }
  // r_nu = I_{nu+1}/I_nu = z / (2(nu+1) + z r_{nu+1}), evaluated from a depth
  // where the tail no longer matters (the ratio is the recurrence's minimal
  // solution, so backward evaluation is stable).
  const int depth = 40 + static_cast<int>(3.0 * az);
  cplx r = 0.0;
  for (int nu = depth; nu >= 1; --nu) r = z / (2.0 * (nu + 1) + z * r);
  r1 = r;                   // I2/I1
  r0 = z / (2.0 + z * r1);  // I1/I0
}

cplx series_impedance_per_length(const Geometry& g, Friction friction, cplx s) {
  const double area = M_PI * g.radius * g.radius;
  const cplx inertive = s * g.density / area;
  switch (friction) {
    case Friction::Lossless:
      return inertive;
    case Friction::Linear:
      return inertive + 8.0 * g.density * g.kinematic_viscosity / (M_PI * std::pow(g.radius, 4));
    case Friction::Dissipative: {
      const cplx kappa = g.radius * std::sqrt(s / g.kinematic_viscosity);
      cplx r0, r1;
      bessel_i_ratios(kappa, r0, r1);
      return inertive / (r0 * r1);  // 1 - B = I2/I0
    }
  }
  return inertive;
}

Propagation propagate(const Geometry& g, Friction friction, cplx s) {
  const double area = M_PI * g.radius * g.radius;
  const cplx zp = series_impedance_per_length(g, friction, s);
  const cplx yp = s * area / g.bulk_modulus;
  Propagation p;
  p.gamma = g.length * std::sqrt(zp * yp);
  if (p.gamma.real() < 0.0) p.gamma = -p.gamma;  // the decaying root
  p.zc = zp * g.length / p.gamma;                // = sqrt(Z'/Y') on the branch consistent with Gamma
  return p;
}

TwoPort transfer_matrix(const Propagation& p) {
  const cplx ch = std::cosh(p.gamma), sh = std::sinh(p.gamma);
  return {ch, -p.zc * sh, -sh / p.zc, ch};
}

void nodal_admittance(const Propagation& p, cplx& y_self, cplx& y_mutual) {
  // coth G = (1 + e^-2G)/(1 - e^-2G), csch G = 2 e^-G/(1 - e^-2G): no overflow
  // for long or lossy lines (Re G >= 0).
  const cplx e1 = std::exp(-p.gamma);
  const cplx e2 = e1 * e1;
  const cplx den = 1.0 - e2;
  y_self = (1.0 + e2) / den / p.zc;
  y_mutual = -2.0 * e1 / den / p.zc;
}

void pi_admittances(const Propagation& p, cplx& y_shunt, cplx& y_series) {
  const cplx e1 = std::exp(-p.gamma);
  y_shunt = (1.0 - e1) / (1.0 + e1) / p.zc;      // tanh(G/2)/Z_c
  y_series = 2.0 * e1 / (1.0 - e1 * e1) / p.zc;  // csch(G)/Z_c
}

}  // namespace hydronet::line

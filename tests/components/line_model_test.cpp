// line_model: the transmission-line two-port of a uniform line. Oracles: the
// closed forms of Gamma and Z_c (lossless, linear), the two-port identities
// det T = 1, T11 = T22, T(l1) T(l2) = T(l1 + l2), the lumped small-|Gamma|
// limit, the dissipative model's low- and high-frequency limits, and a direct
// power series of I0, I1, I2 (long double) for the Bessel ratios.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <hydronet/components/hydraulic/line_model.hpp>
#include "support/test_support.hpp"

namespace hydronet {
using cplx = std::complex<double>;

namespace {

using line::Friction;
using line::Geometry;
using test::s_at;

const double kFreqsHz[] = {0.1, 3.0, 70.0, 900.0};
const Friction kFrictions[] = {Friction::Lossless, Friction::Linear, Friction::Dissipative};

// 10 mm bore, 3 m, oil rho 870, nu 3.2e-5, beta 1.1 GPa (c = 1124 m/s).
constexpr double kRho = 870.0, kNu = 3.2e-5, kBeta = 1.1e9, kR = 5e-3, kL = 3.0;
const Geometry kLine{kL, kR, kRho, kNu, kBeta};
const double kArea = M_PI * kR * kR;
const double kC = std::sqrt(kBeta / kRho);
const double kZ0 = kRho * kC / kArea;
const double kRp = 8.0 * kRho * kNu / (M_PI * std::pow(kR, 4));  // R' [Pa s m^-4]

Geometry with_length(double l) { return {l, kR, kRho, kNu, kBeta}; }

line::TwoPort tm(const Geometry& g, Friction f, cplx s) {
  return line::transfer_matrix(line::propagate(g, f, s));
}

double rel(cplx a, cplx b) { return std::abs(a - b) / std::abs(b); }

// Largest entry error of a against b, relative to b's largest entry.
double rel(const line::TwoPort& a, const line::TwoPort& b) {
  const double scale =
      std::max(std::max(std::abs(b.a), std::abs(b.b) / kZ0), std::max(std::abs(b.c) * kZ0, std::abs(b.d)));
  return std::max(std::max(std::abs(a.a - b.a), std::abs(a.b - b.b) / kZ0),
                  std::max(std::abs(a.c - b.c) * kZ0, std::abs(a.d - b.d))) /
         scale;
}

line::TwoPort product(const line::TwoPort& x, const line::TwoPort& y) {
  return {x.a * y.a + x.b * y.c, x.a * y.b + x.b * y.d, x.c * y.a + x.d * y.c, x.c * y.b + x.d * y.d};
}

using cld = std::complex<long double>;

// I_nu(z) = sum_k (z/2)^(2k+nu) / (k! (k+nu)!), summed in long double.
cld bessel_i_series(int nu, cplx z) {
  const cld h = cld(z.real(), z.imag()) / 2.0L;
  cld term = 1.0L;
  for (int j = 1; j <= nu; ++j) term *= h / static_cast<long double>(j);
  cld sum = term;
  for (int k = 1; k < 2000; ++k) {
    term *= h * h / static_cast<long double>(k * (k + nu));
    sum += term;
    if (static_cast<long double>(k) > std::abs(h) && std::abs(term) < 1e-22L * std::abs(sum)) break;
  }
  return sum;
}

cplx to_cplx(cld v) { return {static_cast<double>(v.real()), static_cast<double>(v.imag())}; }

void expect_ratios_match_series(cplx z, double tol) {
  cplx r0, r1;
  line::bessel_i_ratios(z, r0, r1);
  const cld i0 = bessel_i_series(0, z), i1 = bessel_i_series(1, z), i2 = bessel_i_series(2, z);
  EXPECT_LE(rel(r0, to_cplx(i1 / i0)), tol) << "z = " << z;
  EXPECT_LE(rel(r1, to_cplx(i2 / i1)), tol) << "z = " << z;
}

}  // namespace

// Oracle: lossless Gamma = s l/c, Z_c = Z0; linear Gamma = (s l/c) sqrt(1 + 8 nu/(s r^2)),
// Z_c = Z0 sqrt(1 + 8 nu/(s r^2)) (notes 1.2 (a), (b)).
TEST(LineModel, LosslessAndLinearClosedForms) {
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const line::Propagation lossless = line::propagate(kLine, Friction::Lossless, s);
    EXPECT_LE(rel(lossless.gamma, s * kL / kC), 1e-13) << f;
    EXPECT_LE(rel(lossless.zc, kZ0), 1e-13) << f;
    const cplx k = std::sqrt(1.0 + 8.0 * kNu / (s * kR * kR));
    const line::Propagation linear = line::propagate(kLine, Friction::Linear, s);
    EXPECT_LE(rel(linear.gamma, s * kL / kC * k), 1e-13) << f;
    EXPECT_LE(rel(linear.zc, kZ0 * k), 1e-13) << f;
    EXPECT_GT(linear.gamma.real(), 0.0) << f;  // the decaying root
  }
}

// Oracle: a passive reciprocal symmetric line has det T = 1 and T11 = T22.
TEST(LineModel, TransferMatrixIsReciprocalAndSymmetric) {
  for (Friction fr : kFrictions)
    for (double f : {0.1, 3.0, 70.0, 900.0, 5000.0}) {
      const line::TwoPort t = tm(kLine, fr, s_at(f));
      const double scale = std::max(1.0, std::norm(t.a));
      EXPECT_LE(std::abs(t.a * t.d - t.b * t.c - 1.0) / scale, 1e-12) << f;
      EXPECT_LE(std::abs(t.a - t.d), 1e-15 * std::abs(t.a)) << f;
    }
}

// Oracle: cascading a 1.2 m and a 1.8 m line equals one 3 m line.
TEST(LineModel, CascadeOfTwoLinesIsOneLine) {
  for (Friction fr : kFrictions)
    for (double f : kFreqsHz) {
      const cplx s = s_at(f);
      const line::TwoPort joined = product(tm(with_length(1.8), fr, s), tm(with_length(1.2), fr, s));
      EXPECT_LE(rel(joined, tm(kLine, fr, s)), 1e-12) << static_cast<int>(fr) << " " << f;
    }
}

// Oracle: |Gamma| << 1: T -> [[1, -s rho l/A], [-s A l/beta, 1]] (error O(|Gamma|^2)).
TEST(LineModel, ShortLosslessLineIsLumped) {
  const cplx s = s_at(1e-3);  // |Gamma| = omega l / c ~ 1.7e-5
  const line::TwoPort t = tm(kLine, Friction::Lossless, s);
  EXPECT_LE(std::abs(t.a - 1.0), 1e-9);
  EXPECT_LE(std::abs(t.d - 1.0), 1e-9);
  EXPECT_LE(rel(t.b, -s * kRho * kL / kArea), 1e-9);
  EXPECT_LE(rel(t.c, -s * kArea * kL / kBeta), 1e-9);
}

// Oracle: the nodal admittance is (1/B)[[-A, 1], [1, -D]] of T (notes 1.7);
// for a long lossy line (Re Gamma ~ 850, cosh overflows) it stays finite:
// y_self -> 1/Z_c, y_mutual -> 0.
TEST(LineModel, NodalAdmittance) {
  for (Friction fr : kFrictions)
    for (double f : kFreqsHz) {
      const line::Propagation p = line::propagate(kLine, fr, s_at(f));
      const line::TwoPort t = line::transfer_matrix(p);
      cplx y_self, y_mut;
      line::nodal_admittance(p, y_self, y_mut);
      EXPECT_LE(rel(y_self, -t.a / t.b), 1e-12) << f;
      EXPECT_LE(rel(y_mut, 1.0 / t.b), 1e-12) << f;
    }
  const line::Propagation p =
      line::propagate({300.0, 1e-3, kRho, kNu, kBeta}, Friction::Dissipative, s_at(1e5));
  ASSERT_GT(p.gamma.real(), 750.0);
  cplx y_self, y_mut;
  line::nodal_admittance(p, y_self, y_mut);
  EXPECT_LE(std::abs(y_self * p.zc - 1.0), 1e-14);
  EXPECT_TRUE(std::isfinite(y_mut.real()) && std::isfinite(y_mut.imag()));
  EXPECT_LE(std::abs(y_mut * p.zc), 1e-300);
}

// Oracle: dissipative Z' = (s rho/A) I0(k)/I2(k), k = r sqrt(s/nu), by the
// power series, for |k| <= 25 (10 mm bore up to 70 Hz).
TEST(LineModel, DissipativeAgainstBesselSeries) {
  for (double f : {0.1, 3.0, 70.0}) {
    const cplx s = s_at(f);
    const cplx k = kR * std::sqrt(s / kNu);
    const cplx expected = s * kRho / kArea * to_cplx(bessel_i_series(0, k) / bessel_i_series(2, k));
    EXPECT_LE(rel(line::series_impedance_per_length(kLine, Friction::Dissipative, s), expected), 1e-12) << f;
  }
}

// Oracle: s -> 0: Z' -> 8 mu/(pi r^4) + (4/3) s rho/A (relative corrections
// O((omega r^2/nu)^2) ~ 2e-8 at 1 mHz); Re Z' rises above R' with frequency.
TEST(LineModel, DissipativeLowFrequencyLimit) {
  const cplx s = s_at(1e-3);
  const cplx z = line::series_impedance_per_length(kLine, Friction::Dissipative, s);
  EXPECT_LE(std::abs(z.real() / kRp - 1.0), 1e-6);
  EXPECT_LE(std::abs(z.imag() / (4.0 / 3.0 * s.imag() * kRho / kArea) - 1.0), 1e-6);
  double previous = kRp;
  for (double f : {0.5, 5.0, 50.0, 500.0}) {
    const double re = line::series_impedance_per_length(kLine, Friction::Dissipative, s_at(f)).real();
    EXPECT_GT(re, previous) << f;
    previous = re;
  }
}

// Oracle (notes 1.3, 10 mm, 3 m): the linear T12 equals -(R_p + j omega L_p)
// within 2 % at 0.5-20 Hz; the dissipative T12 has 4/3 the imaginary part at
// low f and a markedly larger real part from ~5 Hz (ratio 1.005 at 0.5 Hz, 1.31 at 5 Hz).
TEST(LineModel, DissipativeVersusLinearFriction) {
  const double rp = kRp * kL, lp = kRho * kL / kArea;
  for (double f : {0.5, 2.0, 5.0, 20.0}) {
    const cplx s = s_at(f);
    EXPECT_LE(rel(-tm(kLine, Friction::Linear, s).b, rp + s * lp), 0.02) << f;
  }
  const cplx low = s_at(0.01);
  EXPECT_NEAR(
      (-tm(kLine, Friction::Dissipative, low).b).imag() / (-tm(kLine, Friction::Linear, low).b).imag(),
      4.0 / 3.0, 1e-3);
  auto re_ratio = [&](double f) {
    return (-tm(kLine, Friction::Dissipative, s_at(f)).b).real() /
           (-tm(kLine, Friction::Linear, s_at(f)).b).real();
  };
  EXPECT_LT(re_ratio(0.5), 1.01);
  for (double f : {5.0, 10.0, 20.0}) EXPECT_GT(re_ratio(f), 1.25) << f;
}

// Oracle: s -> inf (|k| >> 1): 1 - B -> 1 - 2/k, so Z_c -> Z0, Im Gamma -> omega l/c and
// Re Gamma -> (l/(c r)) sqrt(omega nu/2), growing as sqrt(omega) (corrections O(1/|k|)).
TEST(LineModel, DissipativeHighFrequencyLimit) {
  for (double f : {1e4, 4e4}) {
    const double omega = 2.0 * M_PI * f;
    const line::Propagation p = line::propagate(kLine, Friction::Dissipative, s_at(f));
    const double k = kR * std::sqrt(omega / kNu);  // 221 at 10 kHz
    EXPECT_LE(rel(p.zc, kZ0), 1.5 / k) << f;
    EXPECT_LE(std::abs(p.gamma.imag() / (omega * kL / kC) - 1.0), 1.5 / k) << f;
    EXPECT_LE(std::abs(p.gamma.real() / (kL / (kC * kR) * std::sqrt(omega * kNu / 2.0)) - 1.0), 1.5 / k) << f;
  }
  const double ratio = line::propagate(kLine, Friction::Dissipative, s_at(4e4)).gamma.real() /
                       line::propagate(kLine, Friction::Dissipative, s_at(1e4)).gamma.real();
  EXPECT_NEAR(ratio, 2.0, 0.02);
}

// Oracle: r0 = I1/I0 and r1 = I2/I1 from the power series, |z| up to 25 on
// arg z = 0, pi/8, pi/4, 3pi/8 (continued-fraction regime).
TEST(LineModel, BesselRatiosAgainstPowerSeries) {
  for (double arg : {0.0, M_PI / 8.0, M_PI / 4.0, 3.0 * M_PI / 8.0})
    for (double mag : {1e-3, 0.1, 1.0, 2.5, 5.0, 10.0, 15.0, 20.0, 25.0, 29.0})
      expect_ratios_match_series(std::polar(mag, arg), 1e-12);
  cplx r0, r1;
  line::bessel_i_ratios(0.0, r0, r1);
  EXPECT_EQ(r0, cplx(0.0));
  EXPECT_EQ(r1, cplx(0.0));
}

// Oracle: the asymptotic (Hankel) regime |z| >= 30 against the series, and
// continuity across the switch at |z| = 30 on arg pi/4.
TEST(LineModel, BesselRatiosAsymptoticRegime) {
  for (double mag : {30.0, 35.0, 40.0}) expect_ratios_match_series(std::polar(mag, M_PI / 4.0), 1e-12);
  expect_ratios_match_series(50.0, 1e-12);  // real axis
  const cplx below = std::polar(30.0 - 1e-10, M_PI / 4.0), above = std::polar(30.0 + 1e-10, M_PI / 4.0);
  ASSERT_LT(std::abs(below), 30.0);
  ASSERT_GE(std::abs(above), 30.0);
  cplx r0_lo, r1_lo, r0_hi, r1_hi;
  line::bessel_i_ratios(below, r0_lo, r1_lo);
  line::bessel_i_ratios(above, r0_hi, r1_hi);
  EXPECT_LE(rel(r0_hi, r0_lo), 1e-12);
  EXPECT_LE(rel(r1_hi, r1_lo), 1e-12);
}

}  // namespace hydronet

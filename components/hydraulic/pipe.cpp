// Pipe — a hydraulic line (pipe or hose) between ports a and b. Model and
// signs: kEquations below (also docs/components.md).
#include <cmath>
#include <vector>

#include <hydronet/base/limits.hpp>
#include <hydronet/components/hydraulic/line_model.hpp>
#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o==================o b     length l, inner diameter d = 2r

model "distributed": the exact transmission-line two-port (line_model.hpp)
  [q_a; q_b] = (1/Z_c) [[coth G, -csch G], [-csch G, coth G]] [p_a; p_b]
  G = l sqrt(Z' Y'), Z_c = sqrt(Z'/Y'), Y' = s A/beta_e, A = pi r^2, and
  friction "lossless":    Z' = s rho/A
           "linear":      Z' = s rho/A + 8 mu/(pi r^4)   (laminar quasi-steady)
           "dissipative": Z' = (s rho/A)/(1 - 2 I1(k)/(k I0(k))), k = r sqrt(s/nu)
                          (laminar frequency-dependent, Bessel functions).
model "lumped": `segments` Pi sections, each C/2N | R/N + sL/N | C/2N with
  R = 128 mu l/(pi d^4), L = rho l/A, C = A l/beta_e ("lossless": R = 0).
  Lumped error against the exact line falls as 1/N^2. impedance and transfer
  stamp the N sections as their exact two-port (G = N g, cosh g = 1 + z y/2
  for one section's z = (R + sL)/N, y = sC/N): the same result, at a cost
  per frequency independent of N.
Effective bulk modulus: the pipe's bulk_modulus if given, else the fluid's;
a compliant hose wall (thickness e, modulus E) adds 1/beta_e += d/(E e).
When a network is built for modal analysis (BuildOptions) a distributed line
is realised as N lumped segments; "dissipative" then uses its low-frequency
limit R = 128 mu l/(pi d^4), L = (4/3) rho l/A.
)";

// A line stamped as the exact Pi equivalent of its two-port: shunt
// y_sh = tanh(G/2)/Z_c at each end and a series branch of admittance
// y_se = csch(G)/Z_c carrying the flow q (a -> b):
//   row a: y_sh p_a + q    row b: y_sh p_b - q    row q: y_se (p_a - p_b) - q = 0.
// Same admittance as (1/Z_c)[[coth, -csch], [-csch, coth]], but the shunt is
// computed directly: the nodal form loses ~1/|G|^2 digits to cancellation
// (coth - csch) at low frequency, this does not; and no term overflows for
// long lossy lines.
class PiTwoPort : public Component {
 public:
  using Component::Component;
  void setup(SetupContext& ctx) final {
    const int q = ctx.add_unknown("q", UnknownKind::Flow);
    e_.reserve(ctx, {ctx.port(0), ctx.port(1), q},
               {{kA, kA}, {kB, kB}, {kA, kQ}, {kB, kQ}, {kQ, kA}, {kQ, kB}, {kQ, kQ}});
  }
  Topology topology() const final { return {true, true}; }

 protected:
  void stamp_pi(Stamp& out, cplx y_shunt, cplx y_series) const {
    out.add(e_(kA, kA), y_shunt);
    out.add(e_(kB, kB), y_shunt);
    out.add(e_(kA, kQ), 1.0);
    out.add(e_(kB, kQ), -1.0);
    out.add(e_(kQ, kA), y_series);
    out.add(e_(kQ, kB), -y_series);
    out.add(e_(kQ, kQ), -1.0);
  }

 private:
  enum : std::size_t { kA, kB, kQ };  // local unknowns: ports a, b, then the flow q
  LocalEntries<3> e_;
};

class DistributedPipe final : public PiTwoPort {
 public:
  DistributedPipe(std::string name, line::Geometry g, line::Friction f)
      : PiTwoPort("Pipe", std::move(name)), g_(g), f_(f) {}
  void stamp(cplx s, Stamp& out) const override {
    cplx y_shunt, y_series;
    line::pi_admittances(line::propagate(g_, f_, s), y_shunt, y_series);
    stamp_pi(out, y_shunt, y_series);
  }

 private:
  line::Geometry g_;
  line::Friction f_;
};

class LumpedPipe final : public LumpedComponent {
 public:
  // Totals for the whole line; split evenly over `segments` Pi sections.
  LumpedPipe(std::string name, double r, double l, double c, int segments)
      : LumpedComponent("Pipe", std::move(name)), r_(r), l_(l), c_(c), n_(segments) {}
  void setup(SetupContext& ctx) override {
    std::vector<int> nodes{ctx.port(0)};
    for (int k = 1; k < n_; ++k)
      nodes.push_back(ctx.add_unknown("n" + std::to_string(k), UnknownKind::Pressure));
    nodes.push_back(ctx.port(1));
    seg_.resize(n_);
    for (int k = 0; k < n_; ++k) {
      const int q = ctx.add_unknown("q" + std::to_string(k + 1), UnknownKind::Flow);
      seg_[k].reserve(ctx, {nodes[k], nodes[k + 1], q},
                      {{kI, kI}, {kJ, kJ}, {kI, kQ}, {kJ, kQ}, {kQ, kI}, {kQ, kJ}, {kQ, kQ}});
    }
  }
  bool stamp_gc(GCStamp& out) const override {
    const double rs = r_ / n_, ls = l_ / n_, cs = c_ / (2.0 * n_);
    for (const LocalEntries<3>& e : seg_) {
      out.c(e(kI, kI), cs);
      out.c(e(kJ, kJ), cs);
      stamp_series_branch(out, e, rs, ls);
    }
    return true;
  }
  // Each section: C/2N at both of its nodes, (R + sL)/N between them.
  bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const override {
    const double rs = r_ / n_, ls = l_ / n_, cs = c_ / (2.0 * n_);
    for (const LocalEntries<3>& e : seg_) {
      out.push_back({e.unknown(kI), kGround, false, 0.0, cs});
      out.push_back({e.unknown(kJ), kGround, false, 0.0, cs});
      out.push_back({e.unknown(kI), e.unknown(kJ), true, rs, ls});
    }
    return true;
  }
  Topology topology() const override { return {true, true}; }

 private:
  enum : std::size_t { kI, kJ, kQ };  // local unknowns of a segment: its two nodes, its flow
  double r_, l_, c_;
  int n_;
  std::vector<LocalEntries<3>> seg_;
};

// The same N sections condensed to their two-port (BuildOptions::
// condense_lumped_lines), exact for the discrete ladder. One section has
// series impedance z = (R + sL)/N and shunt y = sC/N (C/2N at each end); N
// identical symmetric sections cascade to the line two-port of
//   G = N g,  g = 2 asinh(sqrt(z y)/2)   (cosh g = 1 + z y/2, no cancellation)
//   Z_c = z / sinh g = z / (sqrt(z y) sqrt(1 + z y/4))
// (the branch of sqrt(z y) cancels in y11 = coth(G)/Z_c, y12 = -csch(G)/Z_c),
// stamped as the exact Pi equivalent like DistributedPipe.
class CondensedLumpedPipe final : public PiTwoPort {
 public:
  CondensedLumpedPipe(std::string name, double r, double l, double c, int segments)
      : PiTwoPort("Pipe", std::move(name)), r_(r), l_(l), c_(c), n_(segments) {}
  void stamp(cplx s, Stamp& out) const override {
    const double n = n_;
    const cplx z = (r_ + s * l_) / n, zy = z * (s * c_ / n);
    const cplx root = std::sqrt(zy);
    line::Propagation p;
    p.gamma = n * 2.0 * std::asinh(root / 2.0);
    p.zc = z / (root * std::sqrt(1.0 + zy / 4.0));
    cplx y_shunt, y_series;
    if (std::abs(p.gamma.real()) < 20.0) {
      // tanh(G/2), csch(G) directly: exact for small |G| (low frequency).
      y_shunt = std::tanh(p.gamma / 2.0) / p.zc;
      y_series = 1.0 / (std::sinh(p.gamma) * p.zc);
    } else {
      line::pi_admittances(p, y_shunt, y_series);  // e^-G form: no overflow
    }
    stamp_pi(out, y_shunt, y_series);
  }

 private:
  double r_, l_, c_;
  int n_;
};

// The pipe's declaration: the parameter handles its factory reads.
struct PipeParams {
  Param<double> length, diameter, bulk_modulus, wall_thickness, wall_modulus;
  Param<std::string> model, friction;
  Param<long> segments;
};

// Cross-parameter rules the declaration cannot state; false after reporting.
bool check_pipe(const PipeParams& d, ComponentContext& ctx) {
  const ParamValues& p = ctx.params();
  bool ok = true;
  if (p[d.model] == "distributed" && p.given(d.segments)) {
    ctx.error(d.segments, p.show(d.segments) + " applies only to model \"lumped\"");
    ok = false;
  }
  if (p[d.model] == "lumped" && !ctx.options().condense_lumped_lines) {
    // The only limit below the index bound: what this machine can hold (the
    // condensed two-port holds no sections).
    const double need = static_cast<double>(p[d.segments]) * kBytesPerLumpedSection;
    const double have = static_cast<double>(physical_memory_bytes());
    if (have > 0 && need > have) {
      ctx.error(d.segments, p.show(d.segments) + " would need about " + format_number(need / 1e9) + " GB (" +
                                std::to_string(kBytesPerLumpedSection) +
                                " B per section); this machine has " + format_number(have / 1e9) + " GB");
      ok = false;
    }
  }
  if (p[d.model] == "lumped" && p[d.friction] == "dissipative") {
    ctx.error(d.friction, "friction \"dissipative\" is frequency dependent and needs model \"distributed\"");
    ok = false;
  }
  if (p.given(d.wall_thickness) != p.given(d.wall_modulus)) {
    ctx.error(p.given(d.wall_thickness) ? d.wall_thickness : d.wall_modulus,
              "give both " + d.wall_thickness.name() + " and " + d.wall_modulus.name() +
                  " for a compliant hose wall");
    ok = false;
  }
  return ok;
}

std::unique_ptr<Component> make_pipe(const PipeParams& d, ComponentContext& ctx) {
  if (!check_pipe(d, ctx)) return nullptr;
  if (ctx.options().rigid_fluid) return std::make_unique<SeriesBranch>("Pipe", ctx.name(), 0.0, 0.0);
  const ParamValues& p = ctx.params();
  const Fluid& fluid = ctx.fluid();
  const double dia = p[d.diameter], l = p[d.length];
  double inv_beta = 1.0 / (p.given(d.bulk_modulus) ? p[d.bulk_modulus] : fluid.effective_bulk_modulus());
  if (p.given(d.wall_thickness)) inv_beta += dia / (p[d.wall_modulus] * p[d.wall_thickness]);
  const double beta = 1.0 / inv_beta;
  const std::string& friction = p[d.friction];
  const line::Friction f = friction == "lossless" || ctx.options().lossless ? line::Friction::Lossless
                           : friction == "linear"                           ? line::Friction::Linear
                                                                            : line::Friction::Dissipative;
  const int lumped_n =
      p[d.model] == "lumped" ? static_cast<int>(p[d.segments]) : ctx.options().distributed_as_lumped_segments;
  // The line's totals, for either model (the distributed line is built from
  // the same per-length terms): each must be a finite, non-zero number.
  const double area = M_PI * dia * dia / 4.0;
  const double r_total = 128.0 * fluid.dynamic_viscosity() * l / (M_PI * std::pow(dia, 4));
  const double inert = (f == line::Friction::Dissipative ? 4.0 / 3.0 : 1.0) * fluid.density * l / area;
  const double travel = l * std::sqrt(fluid.density / beta);  // l / c
  const std::vector<std::string> geometry{d.length.name(), d.diameter.name()};
  std::vector<std::string> wall = geometry;
  if (p.given(d.bulk_modulus)) wall.push_back(d.bulk_modulus.name());
  if (p.given(d.wall_thickness)) wall.insert(wall.end(), {d.wall_thickness.name(), d.wall_modulus.name()});
  bool ok = ctx.check_derived("bulk modulus beta_e", beta, wall);
  ok = ctx.check_derived("area pi d^2/4", area, {d.diameter.name()}) && ok;
  ok = ctx.check_derived("inertance rho l/A", inert, geometry) && ok;
  ok = ctx.check_derived("compliance A l/beta_e", area * l / beta, wall) && ok;
  ok = ctx.check_derived("wave travel time l/c", travel, wall) && ok;
  if (f != line::Friction::Lossless)
    ok =
        ctx.check_derived("resistance 128 mu l/(pi d^4)", r_total, geometry, fluid.kinematic_viscosity > 0) &&
        ok;
  if (!ok) return nullptr;
  if (lumped_n == 0)
    return std::make_unique<DistributedPipe>(
        ctx.name(), line::Geometry{l, dia / 2, fluid.density, fluid.kinematic_viscosity, beta}, f);
  const double r = f == line::Friction::Lossless ? 0.0 : r_total;
  if (p[d.model] == "lumped" && ctx.options().condense_lumped_lines)
    return std::make_unique<CondensedLumpedPipe>(ctx.name(), r, inert, area * l / beta, lumped_n);
  return std::make_unique<LumpedPipe>(ctx.name(), r, inert, area * l / beta, lumped_n);
}

}  // namespace

ComponentType pipe_type() {
  TypeDecl t("Pipe", "Hydraulic line: exact distributed two-port or lumped Pi sections", kEquations);
  t.port("a", Domain::Hydraulic, "end 1").port("b", Domain::Hydraulic, "end 2");
  PipeParams d;
  d.length = t.real("length", "m", "Line length l").greater_than(0).typical(0.01, 100);
  d.diameter = t.real("diameter", "m", "Inner diameter d").greater_than(0).typical(1e-3, 0.5);
  d.model = t.choice("model", {"distributed", "lumped"}, "Line model").with_default("distributed");
  d.friction = t.choice("friction", {"linear", "lossless", "dissipative"},
                        "Wall friction: laminar quasi-steady, none, or laminar frequency-dependent")
                   .with_default("linear");
  d.segments = t.integer("segments", "Number of lumped Pi sections (model \"lumped\")")
                   .with_default(1)
                   .at_least(1)
                   .at_most(static_cast<double>(kMaxLumpedPipeSections));
  d.bulk_modulus = t.real("bulk_modulus", "Pa", "Effective bulk modulus (default: the fluid's)")
                       .optional()
                       .greater_than(0)
                       .typical(1e8, 1e10);
  d.wall_thickness = t.real("wall_thickness", "m", "Hose wall thickness e (with wall_modulus)")
                         .optional()
                         .greater_than(0)
                         .typical(1e-4, 0.05);
  d.wall_modulus = t.real("wall_modulus", "Pa", "Hose wall elastic modulus E (with wall_thickness)")
                       .optional()
                       .greater_than(0)
                       .typical(1e6, 3e11);
  return t.done([d](ComponentContext& ctx) { return make_pipe(d, ctx); });
}

}  // namespace hydronet

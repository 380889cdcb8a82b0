// Pipe — a hydraulic line (pipe or hose) between ports a and b.
//
//    a o==================o b     length l, inner diameter d = 2r
//
// model "distributed": the exact transmission-line two-port (line_model.hpp)
//   [q_a; q_b] = (1/Z_c) [[coth G, -csch G], [-csch G, coth G]] [p_a; p_b]
//   with friction "lossless", "linear" (laminar quasi-steady) or "dissipative"
//   (laminar frequency-dependent, Bessel functions).
// model "lumped": `segments` Pi sections, each C/2N | R/N + sL/N | C/2N with
//   R = 128 mu l/(pi d^4), L = rho l/A, C = A l/beta_e ("lossless": R = 0).
//   Lumped error against the exact line falls as 1/N^2.
// Effective bulk modulus: the pipe's bulk_modulus if given, else the fluid's;
// a compliant hose wall (thickness e, modulus E) adds 1/beta_e += d/(E e).
// When a network is built for modal analysis (BuildOptions) a distributed line
// is realised as N lumped segments; "dissipative" then uses its low-frequency
// limit R = 128 mu l/(pi d^4), L = (4/3) rho l/A.
#include <cmath>
#include <vector>

#include <hydronet/components/hydraulic/hydraulic.hpp>
#include <hydronet/components/hydraulic/line_model.hpp>
#include <hydronet/components/hydraulic/series_branch.hpp>

namespace hydronet {

namespace {

class DistributedPipe final : public Component {
 public:
  DistributedPipe(std::string name, line::Geometry g, line::Friction f)
      : Component("Pipe", std::move(name)), g_(g), f_(f) {}
  // Stamped as the exact Pi equivalent of the two-port: shunt
  // y_sh = tanh(G/2)/Z_c at each end and a series branch of admittance
  // y_se = csch(G)/Z_c carrying the flow q (a -> b):
  //   row a: y_sh p_a + q    row b: y_sh p_b - q    row q: y_se (p_a - p_b) - q = 0.
  // Same admittance as (1/Z_c)[[coth, -csch], [-csch, coth]], but the shunt is
  // computed directly: the nodal form loses ~1/|G|^2 digits to cancellation
  // (coth - csch) at low frequency, this does not; and no term overflows for
  // long lossy lines.
  void setup(SetupContext& ctx) override {
    const int a = ctx.port(0), b = ctx.port(1);
    const int q = ctx.add_unknown("q", UnknownKind::Flow);
    e_aa_ = ctx.entry(a, a);
    e_bb_ = ctx.entry(b, b);
    e_aq_ = ctx.entry(a, q);
    e_bq_ = ctx.entry(b, q);
    e_qa_ = ctx.entry(q, a);
    e_qb_ = ctx.entry(q, b);
    e_qq_ = ctx.entry(q, q);
  }
  void stamp(cplx s, Stamp& out) const override {
    cplx y_shunt, y_series;
    line::pi_admittances(line::propagate(g_, f_, s), y_shunt, y_series);
    out.add(e_aa_, y_shunt);
    out.add(e_bb_, y_shunt);
    out.add(e_aq_, 1.0);
    out.add(e_bq_, -1.0);
    out.add(e_qa_, y_series);
    out.add(e_qb_, -y_series);
    out.add(e_qq_, -1.0);
  }
  Topology topology() const override { return {true, true}; }

 private:
  line::Geometry g_;
  line::Friction f_;
  int e_aa_ = -1, e_bb_ = -1, e_aq_ = -1, e_bq_ = -1, e_qa_ = -1, e_qb_ = -1, e_qq_ = -1;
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
      Seg& s = seg_[k];
      const int i = nodes[k], j = nodes[k + 1];
      const int q = ctx.add_unknown("q" + std::to_string(k + 1), UnknownKind::Flow);
      s.ii = ctx.entry(i, i);
      s.jj = ctx.entry(j, j);
      s.iq = ctx.entry(i, q);
      s.jq = ctx.entry(j, q);
      s.qi = ctx.entry(q, i);
      s.qj = ctx.entry(q, j);
      s.qq = ctx.entry(q, q);
    }
  }
  bool stamp_gc(GCStamp& out) const override {
    const double rs = r_ / n_, ls = l_ / n_, cs = c_ / (2.0 * n_);
    for (const Seg& s : seg_) {
      out.c(s.ii, cs);
      out.c(s.jj, cs);
      out.g(s.iq, 1.0);
      out.g(s.jq, -1.0);
      out.g(s.qi, 1.0);
      out.g(s.qj, -1.0);
      out.g(s.qq, -rs);
      out.c(s.qq, -ls);
    }
    return true;
  }
  Topology topology() const override { return {true, true}; }

 private:
  struct Seg {
    int ii, jj, iq, jq, qi, qj, qq;
  };
  double r_, l_, c_;
  int n_;
  std::vector<Seg> seg_;
};

}  // namespace

ComponentType pipe_type() {
  ComponentType t;
  t.name = "Pipe";
  t.summary = "Hydraulic line: exact distributed two-port or lumped Pi sections";
  t.equations =
      "distributed: Y = (1/Z_c)[[coth G, -csch G], [-csch G, coth G]], G = l sqrt(Z'Y'), "
      "Z_c = sqrt(Z'/Y'), Y' = sA/beta_e; Z' = s rho/A (lossless), + 8 mu/(pi r^4) (linear), "
      "(s rho/A)/(1 - 2 I1(k)/(k I0(k))), k = r sqrt(s/nu) (dissipative). lumped: N Pi sections "
      "of R = 128 mu l/(pi d^4), L = rho l/A, C = A l/beta_e. Hose wall: 1/beta_e += d/(E e).";
  t.ports = {{"a", Domain::Hydraulic, "end 1"}, {"b", Domain::Hydraulic, "end 2"}};
  t.params = {
      ParamSpec::real("length", "m", "Line length l").greater_than(0),
      ParamSpec::real("diameter", "m", "Inner diameter d").greater_than(0),
      ParamSpec::choice("model", {"distributed", "lumped"}, "Line model").with_default("distributed"),
      ParamSpec::choice("friction", {"linear", "lossless", "dissipative"},
                        "Wall friction: laminar quasi-steady, none, or laminar frequency-dependent")
          .with_default("linear"),
      ParamSpec::integer("segments", "Number of lumped Pi sections (model \"lumped\")")
          .with_default(1)
          .at_least(1)
          .at_most(10000),
      ParamSpec::real("bulk_modulus", "Pa", "Effective bulk modulus (default: the fluid's)")
          .optional()
          .greater_than(0),
      ParamSpec::real("wall_thickness", "m", "Hose wall thickness e (with wall_modulus)")
          .optional()
          .greater_than(0),
      ParamSpec::real("wall_modulus", "Pa", "Hose wall elastic modulus E (with wall_thickness)")
          .optional()
          .greater_than(0),
  };
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    const Fluid& fluid = ctx.fluid();
    const std::string model = p.choice("model");
    const std::string friction = p.choice("friction");
    bool ok = true;
    if (model == "distributed" && p.given("segments")) {
      ctx.error("segments", p.show("segments") + " applies only to model \"lumped\"");
      ok = false;
    }
    if (model == "lumped" && friction == "dissipative") {
      ctx.error("friction",
                "friction \"dissipative\" is frequency dependent and needs model "
                "\"distributed\"");
      ok = false;
    }
    if (p.given("wall_thickness") != p.given("wall_modulus")) {
      ctx.error(p.given("wall_thickness") ? "wall_thickness" : "wall_modulus",
                "give both wall_thickness and wall_modulus for a compliant hose wall");
      ok = false;
    }
    if (!ok) return nullptr;
    if (ctx.options().incompressible_limit)
      return std::make_unique<SeriesBranch>("Pipe", ctx.name(), 0.0, 0.0);
    const double d = p.real("diameter"), l = p.real("length");
    double inv_beta =
        1.0 / (p.given("bulk_modulus") ? p.real("bulk_modulus") : fluid.effective_bulk_modulus());
    if (p.given("wall_thickness")) inv_beta += d / (p.real("wall_modulus") * p.real("wall_thickness"));
    const double beta = 1.0 / inv_beta;
    const line::Friction f = friction == "lossless" || ctx.options().lossless ? line::Friction::Lossless
                             : friction == "linear"                           ? line::Friction::Linear
                                                                              : line::Friction::Dissipative;
    const int lumped_n = model == "lumped" ? static_cast<int>(p.integer("segments"))
                                           : ctx.options().distributed_as_lumped_segments;
    if (lumped_n == 0)
      return std::make_unique<DistributedPipe>(
          ctx.name(), line::Geometry{l, d / 2, fluid.density, fluid.kinematic_viscosity, beta}, f);
    const double area = M_PI * d * d / 4.0;
    const double r =
        f == line::Friction::Lossless ? 0.0 : 128.0 * fluid.dynamic_viscosity() * l / (M_PI * std::pow(d, 4));
    const double inert = (f == line::Friction::Dissipative ? 4.0 / 3.0 : 1.0) * fluid.density * l / area;
    return std::make_unique<LumpedPipe>(ctx.name(), r, inert, area * l / beta, lumped_n);
  };
  return t;
}

}  // namespace hydronet

// Cylinder — double-acting hydraulic cylinder between a body and an axle.
// Model and signs: kEquations below (also docs/components.md).
#include <cmath>
#include <string>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
       body
  ======[ head ]======        strut compression delta [m]: positive when
  |   top chamber    |        the strut shortens (body toward axle)
  |==== piston ======|        force f [N]: positive when it pushes body and
  |  bottom chamber  |        axle apart (resists compression)
  ======[  rod   ]====        top = the chamber that SHRINKS on compression:
         axle                 dV_top = -S_top delta, dV_bottom = +S_bottom delta

  q_top    = s (V_top/beta) p_top       - s S_top delta    + G_L (p_top - p_bottom)
  q_bottom = s (V_bottom/beta) p_bottom + s S_bottom delta + G_L (p_bottom - p_top)
  f        = S_top p_top - S_bottom p_bottom + s c_f delta
q = flow INTO the cylinder at each hydraulic port [m^3 s^-1]; p gauge [Pa];
G_L cross-piston leakage [m^3 s^-1 Pa^-1]; c_f friction damping [N s m^-1].
Areas: area_top and area_bottom, or bore_diameter, rod_diameter and
installation: "rod_down": the rod leaves through the bottom, so the top
chamber is the full bore; "rod_up": the top chamber is the annulus.
(Ding et al. 2016 eq. 7; modelling-notes 1.8.) The mechanical port is a node
of the Mechanical domain: its row is the force balance. rigid_fluid: no
chamber compliance. In a netlist alone (impedance, transfer) the strut node
is free (zero total force); in a system it is attached to a vehicle strut.
Time domain (transient, model "nonlinear"), both optional:
  chamber_volumes "stroke": V_top = V_top0 - S_top delta and
  V_bottom = V_bottom0 + S_bottom delta (V_0 the dead volumes, delta the
  compression from the operating point), compliance V/beta; a chamber volume
  <= 0 ends the run naming the cylinder, the time and the chamber. "fixed"
  (default): V_0/beta throughout, the linear model.
  End stops at delta = stroke_compression_limit and -stroke_extension_limit
  (from the operating point): a stiff smooth force, for the penetration e,
  f_stop = k e^2 / (2 e_0) below e_0 = 1 mm and k (e - e_0/2) beyond (C1), k
  = stop_stiffness (default 1e8 N/m), pushing the strut back out of the stop.
The frequency domain is the linearisation at delta = 0 (inside the stops).
)";

// The end stops' force [N] (positive: resists compression) at compression
// delta [m], and its slope in *slope.
struct EndStops {
  double compression = INFINITY, extension = INFINITY;  // limits [m] from the operating point
  double stiffness = 1e8;                               // k [N m^-1]
  static constexpr double kOnset = 1e-3;                // e_0 [m]
  static double push(double e, double k, double* slope) {
    if (e <= 0) {
      *slope = 0;
      return 0;
    }
    if (e < kOnset) {
      *slope = k * e / kOnset;
      return 0.5 * k * e * e / kOnset;
    }
    *slope = k;
    return k * (e - 0.5 * kOnset);
  }
  double force(double delta, double* slope) const {
    double s1 = 0, s2 = 0;
    const double f = push(delta - compression, stiffness, &s1) - push(-delta - extension, stiffness, &s2);
    *slope = s1 + s2;
    return f;
  }
  bool any() const { return std::isfinite(compression) || std::isfinite(extension); }
};

class Cylinder final : public LumpedComponent {
 public:
  Cylinder(std::string name, double s_top, double s_bottom, double c_top, double c_bottom, double leak,
           double friction, bool stroke_volumes, double v_top, double v_bottom, EndStops stops)
      : LumpedComponent("Cylinder", std::move(name)),
        st_(s_top),
        sb_(s_bottom),
        ct_(c_top),
        cb_(c_bottom),
        gl_(leak),
        cf_(friction),
        stroke_volumes_(stroke_volumes && (c_top > 0.0 || c_bottom > 0.0)),
        stops_(stops),
        v_top_(v_top),
        v_bottom_(v_bottom) {}
  void setup(SetupContext& ctx) override { e_.reserve_all(ctx, {ctx.port(kT), ctx.port(kB), ctx.port(kD)}); }
  bool stamp_gc(GCStamp& out) const override {
    stamp_rows(out, ct_, cb_, 0.0, 0.0, 0.0);
    return true;
  }
  Topology topology() const override { return {true, ct_ > 0.0 || cb_ > 0.0}; }
  std::vector<PistonArea> piston_areas(std::size_t port) const override {
    if (port != kD) return {};
    return {{kT, st_}, {kB, -sb_}};
  }
  bool has_law() const override { return stroke_volumes_ || stops_.any(); }
  // The rows of kEquations with C_top(delta) = ct (1 - S_top delta / V_top0)
  // (= V_top/beta) and the stops' force on the strut row.
  bool law_residual(const LawState& s, LawResidual& out, std::string* failure) const override {
    const int t = e_.unknown(kT), b = e_.unknown(kB), d = e_.unknown(kD);
    const double delta = s.u(d), pt = s.u(t), pb = s.u(b);
    double ct = ct_, cb = cb_, dct = 0, dcb = 0;
    if (stroke_volumes_ && !chambers(delta, &ct, &cb, &dct, &dcb)) {
      if (failure)
        *failure = label() + " at t = " + format_number(s.time()) + " s: at compression " +
                   format_number(delta) + " m the " + (ct <= 0 ? "top" : "bottom") +
                   " chamber's volume is <= 0 (the piston has reached its end: give end stops, "
                   "stroke_compression_limit and stroke_extension_limit)";
      return false;
    }
    double slope = 0;
    out.add(t, ct * s.du(t) - st_ * s.du(d) + gl_ * (pt - pb));
    out.add(b, cb * s.du(b) + sb_ * s.du(d) + gl_ * (pb - pt));
    out.add(d, st_ * pt - sb_ * pb + cf_ * s.du(d) + stops_.force(delta, &slope));
    return true;
  }
  void law_jacobian(const LawState& s, GCStamp& out) const override {
    const double delta = s.u(e_.unknown(kD));
    double ct = ct_, cb = cb_, dct = 0, dcb = 0, slope = 0;
    if (stroke_volumes_) chambers(delta, &ct, &cb, &dct, &dcb);
    stops_.force(delta, &slope);
    stamp_rows(out, ct, cb, dct * s.du(e_.unknown(kT)), dcb * s.du(e_.unknown(kB)), slope);
  }

 private:
  enum : std::size_t { kT, kB, kD };  // ports in declaration order: top, bottom, strut
  // kEquations' stamp with chamber compliances ct, cb [m^3 Pa^-1], the
  // compliances' change with the stroke times the pressure rate, g_td and
  // g_bd [m^2 s^-1], and the stops' stiffness k_stop [N m^-1] (the
  // law's Jacobian; the linear stamp has ct_, cb_, 0, 0, 0).
  void stamp_rows(GCStamp& out, double ct, double cb, double g_td, double g_bd, double k_stop) const {
    out.c(e_(kT, kT), ct);
    out.c(e_(kB, kB), cb);
    out.g(e_(kT, kD), g_td);
    out.g(e_(kB, kD), g_bd);
    out.g(e_(kT, kT), gl_);
    out.g(e_(kB, kB), gl_);
    out.g(e_(kT, kB), -gl_);
    out.g(e_(kB, kT), -gl_);
    out.c(e_(kT, kD), -st_);
    out.c(e_(kB, kD), sb_);
    out.g(e_(kD, kT), st_);
    out.g(e_(kD, kB), -sb_);
    out.c(e_(kD, kD), cf_);
    out.g(e_(kD, kD), k_stop);
  }
  // The chambers' compliances V/beta at compression delta and their slopes;
  // false when a chamber with fluid has no volume left.
  bool chambers(double delta, double* ct, double* cb, double* dct, double* dcb) const {
    // C = V/beta, dV = -S_top delta (top), +S_bottom delta (bottom): dC/ddelta = -/+ S / beta.
    *dct = ct_ > 0.0 ? -st_ * ct_ / v_top_ : 0.0;
    *dcb = cb_ > 0.0 ? sb_ * cb_ / v_bottom_ : 0.0;
    *ct = ct_ + *dct * delta;
    *cb = cb_ + *dcb * delta;
    return !(ct_ > 0.0 && *ct <= 0.0) && !(cb_ > 0.0 && *cb <= 0.0);
  }

  double st_, sb_, ct_, cb_, gl_, cf_;
  bool stroke_volumes_;
  EndStops stops_;
  double v_top_, v_bottom_;  // the chambers' volumes at the operating point V_0 [m^3]
  LocalEntries<3> e_;
};

struct CylinderParams {
  Param<double> area_top, area_bottom, bore, rod;
  Param<std::string> installation;
  Param<double> dead_top, dead_bottom, bulk_modulus, leakage, friction;
  Param<std::string> chamber_volumes;
  Param<double> limit_compression, limit_extension, stop_stiffness;
};

// Chamber areas S_top, S_bottom [m^2] from either form of the parameters;
// false after reporting the problem.
bool cylinder_areas(const CylinderParams& d, ComponentContext& ctx, double& s_top, double& s_bottom) {
  const ParamValues& p = ctx.params();
  const std::string areas = d.area_top.name() + " and " + d.area_bottom.name();
  const std::string bore = d.bore.name() + ", " + d.rod.name() + " and " + d.installation.name();
  const bool by_area = p.given(d.area_top) || p.given(d.area_bottom);
  const bool by_bore = p.given(d.bore) || p.given(d.rod) || p.given(d.installation);
  if (by_area == by_bore) {
    ctx.error("", by_area ? "give either " + areas + ", or " + bore + ", not both"
                          : "give " + areas + ", or " + bore);
    return false;
  }
  if (by_area) {
    if (!p.given(d.area_top) || !p.given(d.area_bottom)) {
      ctx.error("", "give both " + areas);
      return false;
    }
    s_top = p[d.area_top];
    s_bottom = p[d.area_bottom];
    return true;
  }
  if (!p.given(d.bore) || !p.given(d.rod) || !p.given(d.installation)) {
    ctx.error("", "give all of " + bore);
    return false;
  }
  const double dia = p[d.bore], r = p[d.rod];
  if (!(r < dia)) {
    ctx.error(d.rod, p.show(d.rod) + " violates " + d.rod.name() + " < " + d.bore.name() + " (" +
                         p.show(d.bore) + ")");
    return false;
  }
  const double full = M_PI * dia * dia / 4.0, annulus = M_PI * (dia * dia - r * r) / 4.0;
  const bool rod_down = p[d.installation] == "rod_down";
  s_top = rod_down ? full : annulus;
  s_bottom = rod_down ? annulus : full;
  return true;
}

std::unique_ptr<Component> make_cylinder(const CylinderParams& d, ComponentContext& ctx) {
  double st = 0, sb = 0;
  if (!cylinder_areas(d, ctx, st, sb)) return nullptr;
  const ParamValues& p = ctx.params();
  const double beta = p.given(d.bulk_modulus) ? p[d.bulk_modulus] : ctx.fluid().effective_bulk_modulus();
  const bool by_bore = p.given(d.bore);
  bool ok = ctx.check_derived("area S_top", st, {by_bore ? d.bore.name() : d.area_top.name()});
  ok = ctx.check_derived("area S_bottom", sb, {by_bore ? d.rod.name() : d.area_bottom.name()}) && ok;
  ok = ctx.check_derived("compliance dead_volume_top/beta", p[d.dead_top] / beta, {d.dead_top.name()},
                         false) &&
       ok;
  ok = ctx.check_derived("compliance dead_volume_bottom/beta", p[d.dead_bottom] / beta,
                         {d.dead_bottom.name()}, false) &&
       ok;
  if (!ok) return nullptr;
  const double keep = ctx.options().rigid_fluid ? 0.0 : 1.0;
  const bool lossless = ctx.options().lossless;
  EndStops stops;
  if (p.given(d.limit_compression)) stops.compression = p[d.limit_compression];
  if (p.given(d.limit_extension)) stops.extension = p[d.limit_extension];
  stops.stiffness = p[d.stop_stiffness];
  return std::make_unique<Cylinder>(ctx.name(), st, sb, keep * p[d.dead_top] / beta,
                                    keep * p[d.dead_bottom] / beta, lossless ? 0.0 : p[d.leakage],
                                    lossless ? 0.0 : p[d.friction], p[d.chamber_volumes] == "stroke",
                                    p[d.dead_top], p[d.dead_bottom], stops);
}

}  // namespace

ComponentType cylinder_type() {
  TypeDecl t("Cylinder", "Double-acting cylinder: hydraulic ports top, bottom; mechanical port strut",
             kEquations);
  t.port("top", Domain::Hydraulic, "chamber that shrinks on compression")
      .port("bottom", Domain::Hydraulic, "chamber that grows on compression")
      .port("strut", Domain::Mechanical, "strut: compression delta [m], force f [N]");
  CylinderParams d;
  d.area_top = t.real("area_top", "m^2", "Piston area of the top chamber S_top")
                   .optional()
                   .greater_than(0)
                   .typical(1e-5, 0.1);
  d.area_bottom = t.real("area_bottom", "m^2", "Piston area of the bottom chamber S_bottom")
                      .optional()
                      .greater_than(0)
                      .typical(1e-5, 0.1);
  d.bore = t.real("bore_diameter", "m", "Bore (with rod_diameter and installation)")
               .optional()
               .greater_than(0)
               .typical(5e-3, 0.5);
  d.rod = t.real("rod_diameter", "m", "Rod diameter").optional().greater_than(0).typical(3e-3, 0.3);
  d.installation =
      t.choice("installation", {"rod_up", "rod_down"}, "rod_down: top = full bore; rod_up: top = annulus")
          .optional();
  d.dead_top = t.real("dead_volume_top", "m^3", "Fluid volume of the top chamber at the operating point")
                   .with_default(0.0)
                   .at_least(0)
                   .typical(1e-7, 0.1);
  d.dead_bottom = t.real("dead_volume_bottom", "m^3", "Fluid volume of the bottom chamber")
                      .with_default(0.0)
                      .at_least(0)
                      .typical(1e-7, 0.1);
  d.bulk_modulus = t.real("bulk_modulus", "Pa", "Bulk modulus of the chamber fluid (default: the fluid's)")
                       .optional()
                       .greater_than(0)
                       .typical(1e8, 1e10);
  d.leakage = t.real("leakage_coefficient", "m^3 s^-1 Pa^-1", "Cross-piston leakage conductance G_L")
                  .with_default(0.0)
                  .at_least(0);
  d.friction =
      t.real("friction_damping", "N s m^-1", "Viscous seal friction c_f").with_default(0.0).at_least(0);
  d.chamber_volumes = t.choice("chamber_volumes", {"fixed", "stroke"},
                               "Transient: fixed V_0/beta, or volumes that follow the stroke")
                          .with_default("fixed");
  d.limit_compression =
      t.real("stroke_compression_limit", "m", "Transient end stop: compression from the operating point")
          .optional()
          .greater_than(0);
  d.limit_extension =
      t.real("stroke_extension_limit", "m", "Transient end stop: extension from the operating point")
          .optional()
          .greater_than(0);
  d.stop_stiffness =
      t.real("stop_stiffness", "N m^-1", "Stiffness k of the end stops").with_default(1e8).greater_than(0);
  return t.done([d](ComponentContext& ctx) { return make_cylinder(d, ctx); });
}

}  // namespace hydronet

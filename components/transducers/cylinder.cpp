// Cylinder — double-acting hydraulic cylinder between a body and an axle.
// Model and signs: kEquations below (also docs/components.md).
#include <cmath>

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
)";

class Cylinder final : public LumpedComponent {
 public:
  Cylinder(std::string name, double s_top, double s_bottom, double c_top, double c_bottom, double leak,
           double friction)
      : LumpedComponent("Cylinder", std::move(name)),
        st_(s_top),
        sb_(s_bottom),
        ct_(c_top),
        cb_(c_bottom),
        gl_(leak),
        cf_(friction) {}
  void setup(SetupContext& ctx) override { e_.reserve_all(ctx, {ctx.port(kT), ctx.port(kB), ctx.port(kD)}); }
  bool stamp_gc(GCStamp& out) const override {
    out.c(e_(kT, kT), ct_);
    out.c(e_(kB, kB), cb_);
    out.g(e_(kT, kT), gl_);
    out.g(e_(kB, kB), gl_);
    out.g(e_(kT, kB), -gl_);
    out.g(e_(kB, kT), -gl_);
    out.c(e_(kT, kD), -st_);
    out.c(e_(kB, kD), sb_);
    out.g(e_(kD, kT), st_);
    out.g(e_(kD, kB), -sb_);
    out.c(e_(kD, kD), cf_);
    return true;
  }
  Topology topology() const override { return {true, ct_ > 0.0 || cb_ > 0.0}; }
  std::vector<PistonArea> piston_areas(std::size_t port) const override {
    if (port != kD) return {};
    return {{kT, st_}, {kB, -sb_}};
  }

 private:
  enum : std::size_t { kT, kB, kD };  // ports in declaration order: top, bottom, strut
  double st_, sb_, ct_, cb_, gl_, cf_;
  LocalEntries<3> e_;
};

struct CylinderParams {
  Param<double> area_top, area_bottom, bore, rod;
  Param<std::string> installation;
  Param<double> dead_top, dead_bottom, bulk_modulus, leakage, friction;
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
  return std::make_unique<Cylinder>(ctx.name(), st, sb, keep * p[d.dead_top] / beta,
                                    keep * p[d.dead_bottom] / beta, lossless ? 0.0 : p[d.leakage],
                                    lossless ? 0.0 : p[d.friction]);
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
  return t.done([d](ComponentContext& ctx) { return make_cylinder(d, ctx); });
}

}  // namespace hydronet

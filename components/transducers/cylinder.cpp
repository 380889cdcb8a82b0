// Cylinder — double-acting hydraulic cylinder between a body and an axle.
//
//        body
//   ======[ head ]======        strut compression delta [m]: positive when
//   |   top chamber    |        the strut shortens (body toward axle)
//   |==== piston ======|        force f [N]: positive when it pushes body and
//   |  bottom chamber  |        axle apart (resists compression)
//   ======[  rod   ]====        top = the chamber that SHRINKS on compression:
//          axle                 dV_top = -S_top delta, dV_bottom = +S_bottom delta
//
//   q_top    = s (V_top/beta) p_top       - s S_top delta    + G_L (p_top - p_bottom)
//   q_bottom = s (V_bottom/beta) p_bottom + s S_bottom delta + G_L (p_bottom - p_top)
//   f        = S_top p_top - S_bottom p_bottom + s c_f delta
// q = flow INTO the cylinder at each hydraulic port [m^3 s^-1]; p gauge [Pa];
// G_L cross-piston leakage [m^3 s^-1 Pa^-1]; c_f friction damping [N s m^-1].
// installation "rod_down": the rod leaves through the bottom, so the top
// chamber is the full bore; "rod_up": the top chamber is the annulus.
// (Ding et al. 2016 eq. 7; modelling-notes 1.8.) The mechanical port is a
// node of the Mechanical domain: its row is the force balance.
#include <cmath>

#include <hydronet/components/transducers/transducers.hpp>

namespace hydronet {

namespace {
class Cylinder final : public LumpedComponent, public StrutActuator {
 public:
  double area_top() const override { return st_; }
  double area_bottom() const override { return sb_; }
  Cylinder(std::string name, double s_top, double s_bottom, double c_top, double c_bottom, double leak,
           double friction)
      : LumpedComponent("Cylinder", std::move(name)),
        st_(s_top),
        sb_(s_bottom),
        ct_(c_top),
        cb_(c_bottom),
        gl_(leak),
        cf_(friction) {}
  void setup(SetupContext& ctx) override {
    const int t = ctx.port(0), b = ctx.port(1), d = ctx.port(2);
    tt_ = ctx.entry(t, t);
    bb_ = ctx.entry(b, b);
    tb_ = ctx.entry(t, b);
    bt_ = ctx.entry(b, t);
    td_ = ctx.entry(t, d);
    bd_ = ctx.entry(b, d);
    dt_ = ctx.entry(d, t);
    db_ = ctx.entry(d, b);
    dd_ = ctx.entry(d, d);
  }
  bool stamp_gc(GCStamp& out) const override {
    out.c(tt_, ct_);
    out.c(bb_, cb_);
    out.g(tt_, gl_);
    out.g(bb_, gl_);
    out.g(tb_, -gl_);
    out.g(bt_, -gl_);
    out.c(td_, -st_);
    out.c(bd_, sb_);
    out.g(dt_, st_);
    out.g(db_, -sb_);
    out.c(dd_, cf_);
    return true;
  }
  Topology topology() const override { return {true, ct_ > 0.0 || cb_ > 0.0}; }

 private:
  double st_, sb_, ct_, cb_, gl_, cf_;
  int tt_ = -1, bb_ = -1, tb_ = -1, bt_ = -1, td_ = -1, bd_ = -1, dt_ = -1, db_ = -1, dd_ = -1;
};
}  // namespace

bool cylinder_areas(const ParamValues& p, double& s_top, double& s_bottom, std::string& problem,
                    std::string& param) {
  const bool by_area = p.given("area_top") || p.given("area_bottom");
  const bool by_bore = p.given("bore_diameter") || p.given("rod_diameter") || p.given("installation");
  if (by_area == by_bore) {
    param = "";
    problem = by_area ? "give either area_top and area_bottom, or bore_diameter, rod_diameter and "
                        "installation, not both"
                      : "give area_top and area_bottom, or bore_diameter, rod_diameter and installation";
    return false;
  }
  if (by_area) {
    if (!p.given("area_top") || !p.given("area_bottom")) {
      param = "";
      problem = "give both area_top and area_bottom";
      return false;
    }
    s_top = p.real("area_top");
    s_bottom = p.real("area_bottom");
    return true;
  }
  if (!p.given("bore_diameter") || !p.given("rod_diameter") || !p.given("installation")) {
    param = "";
    problem = "give all of bore_diameter, rod_diameter and installation";
    return false;
  }
  const double d = p.real("bore_diameter"), r = p.real("rod_diameter");
  if (!(r < d)) {
    param = "rod_diameter";
    problem =
        p.show("rod_diameter") + " violates rod_diameter < bore_diameter (" + p.show("bore_diameter") + ")";
    return false;
  }
  const double full = M_PI * d * d / 4.0, annulus = M_PI * (d * d - r * r) / 4.0;
  const bool rod_down = p.choice("installation") == "rod_down";
  s_top = rod_down ? full : annulus;
  s_bottom = rod_down ? annulus : full;
  return true;
}

ComponentType cylinder_type() {
  ComponentType t;
  t.name = "Cylinder";
  t.summary = "Double-acting cylinder: hydraulic ports top, bottom; mechanical port strut";
  t.equations =
      "q_top = s(V_top/beta) p_top - s S_top delta + G_L(p_top - p_bottom); "
      "q_bottom = s(V_bottom/beta) p_bottom + s S_bottom delta + G_L(p_bottom - p_top); "
      "f = S_top p_top - S_bottom p_bottom + s c_f delta. delta: strut compression (positive when it "
      "shortens); f pushes body and axle apart; top is the chamber that shrinks on compression. "
      "rod_down: top = full bore, bottom = annulus; rod_up: the reverse.";
  t.ports = {{"top", Domain::Hydraulic, "chamber that shrinks on compression"},
             {"bottom", Domain::Hydraulic, "chamber that grows on compression"},
             {"strut", Domain::Mechanical, "strut: compression delta [m], force f [N]"}};
  t.params = {
      ParamSpec::real("area_top", "m^2", "Piston area of the top chamber S_top").optional().greater_than(0),
      ParamSpec::real("area_bottom", "m^2", "Piston area of the bottom chamber S_bottom")
          .optional()
          .greater_than(0),
      ParamSpec::real("bore_diameter", "m", "Bore (with rod_diameter and installation)")
          .optional()
          .greater_than(0),
      ParamSpec::real("rod_diameter", "m", "Rod diameter").optional().greater_than(0),
      ParamSpec::choice("installation", {"rod_up", "rod_down"},
                        "rod_down: top = full bore; rod_up: top = annulus")
          .optional(),
      ParamSpec::real("dead_volume_top", "m^3", "Fluid volume of the top chamber at the operating point")
          .with_default(0.0)
          .at_least(0),
      ParamSpec::real("dead_volume_bottom", "m^3", "Fluid volume of the bottom chamber")
          .with_default(0.0)
          .at_least(0),
      ParamSpec::real("bulk_modulus", "Pa", "Bulk modulus of the chamber fluid (default: the fluid's)")
          .optional()
          .greater_than(0),
      ParamSpec::real("leakage_coefficient", "m^3 s^-1 Pa^-1", "Cross-piston leakage conductance G_L")
          .with_default(0.0)
          .at_least(0),
      ParamSpec::real("friction_damping", "N s m^-1", "Viscous seal friction c_f")
          .with_default(0.0)
          .at_least(0),
  };
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    double st = 0, sb = 0;
    std::string problem, param;
    if (!cylinder_areas(p, st, sb, problem, param)) {
      ctx.error(param, problem);
      return nullptr;
    }
    const double beta =
        p.given("bulk_modulus") ? p.real("bulk_modulus") : ctx.fluid().effective_bulk_modulus();
    const double keep = ctx.options().incompressible_limit ? 0.0 : 1.0;
    return std::make_unique<Cylinder>(ctx.name(), st, sb, keep * p.real("dead_volume_top") / beta,
                                      keep * p.real("dead_volume_bottom") / beta,
                                      ctx.options().lossless ? 0.0 : p.real("leakage_coefficient"),
                                      ctx.options().lossless ? 0.0 : p.real("friction_damping"));
  };
  return t;
}

}  // namespace hydronet

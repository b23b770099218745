// hertz_mindlin: a nonlinear contact law built out of the tree against the
// installed headers gouge/contact/ (docs/plugin-guide.md, "Writing a new
// contact law"). Per contact, with δ the overlap:
//   normal   Fn = kn_h δ^1.5 (Hertz; kn_h in N/m^1.5) - cn vn, the dashpot
//            cn = 2 β sqrt(m* kn_t) from a restitution coefficient, on the
//            tangent stiffness kn_t = dFn/dδ = 1.5 kn_h δ^0.5
//   shear    a tangential spring ks with history, rotated with the contact
//            frame, capped at µ Fn (Coulomb); ks is constant (Mindlin's
//            no-slip stiffness frozen at a reference overlap), so the shear
//            spring stores exactly ½ |Fs|²/ks
// The columns kn and ks hold the tangent stiffnesses (the servo and the
// critical timestep read them); the law publishes its own elastic energy,
// (2/5) kn_h δ^2.5 + ½ |Fs|²/ks, which energy_balance sums.
#include <cmath>

#include "gouge/contact.hpp"
#include "gouge/engine.hpp"
#include "gouge/plugin.hpp"

namespace {
using namespace gouge;

class HertzMindlin final : public Engine {
 public:
  static const ParamList& params() {
    static const ParamList p = {
        Param::real("kn_h", "N/m^1.5", "Hertzian normal stiffness: Fn = kn_h δ^1.5").above(0),
        Param::real("ks", "N/m", "tangential spring stiffness (constant)").above(0),
        Param::real("friction", "", "interparticle friction coefficient µp").at_least(0),
        Param::real("restitution", "", "normal restitution of the dashpot; absent: none").opt().above(0).at_most(1),
        Param::real("reference_overlap", "", "δ/r where the timestep floor and κ take the tangent stiffness")
            .def("1e-3")
            .above(0),
    };
    return p;
  }

  HertzMindlin(const Params& p, Scene& s)
      : kh_(p.real("kn_h")), ks_(p.real("ks")), mu_(p.real("friction")), dref_(p.real("reference_overlap")) {
    if (p.has("restitution") && p.real("restitution") < 1.0) {
      const double le = std::log(p.real("restitution"));
      beta_ = -le / std::sqrt(M_PI * M_PI + le * le);
    }
    c_.add(s.contacts);
    kn_ref_ = tangent(dref_ * contact::EnergyQuantities::mean_radius(s));
    energy_.publish(s, p, kn_ref_, [this](const Scene& sc) { return elastic(sc); });
  }

  Contract contract() const override {
    return {{res::contacts, Access::ReadFinal}, {res::position, Access::Read},     {res::velocity, Access::Read},
            {res::mass, Access::Read},          {res::force, Access::Accumulate},  {"contact.force", Access::Write},
            {"contact.sliding", Access::Write}, {"contact.state", Access::Write},  {"contact.stiffness", Access::Write},
            {"contact.slip", Access::Write},    {"flat_wall.force", Access::Write}};
  }

  void setup(Scene& s) override { history_ = contact::history_columns(s.contacts); }

  void step(Scene& s) override {
    reduction_.refresh(s);
    const contact::ParticleView P(s);
    const contact::ColumnPointers c(s, c_);
    const double dt = s.dt;
    const auto e = contact::for_each_contact(s.contacts.size(), blocks_, [&](std::size_t k, contact::EnergySums& es) {
      contact::Geometry g;
      double o = 0.0;
      bool formed = false;
      if (!contact::touch(c, k, P, g, o, formed)) return;
      const double sd = std::sqrt(g.delta);
      c.kn[k] = 1.5 * kh_ * sd;  // the tangent stiffness, this step's
      if (formed) {
        c.ks[k] = ks_;
        es.onset += 0.4 * kh_ * g.delta * g.delta * sd;  // the energy it formed with
      }
      double sx = c.fsx[k], sy = c.fsy[k];
      contact::rotate_shear(sx, sy, o);
      const double vn = g.vrx * g.nx + g.vry * g.ny;
      sx -= ks_ * (g.vrx - vn * g.nx) * dt;
      sy -= ks_ * (g.vry - vn * g.ny) * dt;
      double fn = kh_ * g.delta * sd;
      if (beta_ > 0.0) {
        const double cn = 2.0 * beta_ * std::sqrt(contact::reduced_mass(P, c.id1[k], c.id2[k]) * c.kn[k]);
        es.viscous += cn * g.vn_plain * g.vn_plain * dt;
        fn -= cn * g.vn_plain;
      }
      const double cap = mu_ * std::max(fn, 0.0), trial2 = sx * sx + sy * sy;
      double slip = 0.0;
      if (trial2 > cap * cap) {
        const double trial = std::sqrt(trial2);
        sx *= cap / trial;
        sy *= cap / trial;
        slip = (trial - cap) / ks_;
        es.friction += slip * cap;
      }
      c.sliding[k] = slip > 0.0;
      contact::store(c, k, g, fn, sx, sy, slip);
    });
    contact::erase_opened(s.contacts, c.real, history_);
    reduction_.apply(s, c.fx, c.fy, c.t1, c.t2);
    energy_.add(s, e);
  }

  double critical_timestep(const Scene& s) const override {
    return contact::critical_timestep(s, c_, ks_ / kn_ref_, [&](double r) { return tangent(dref_ * r); });
  }
  double stored_energy(const Scene& s) const override { return s.quantity_value(energy_.elastic); }
  void report(const Scene&, Report& r) const override {
    r.add("kn_h", kh_, "N/m^1.5", "Hertzian normal stiffness");
    r.add("ks", ks_, "N/m", "tangential spring stiffness");
    r.add("friction", mu_, "", "interparticle friction µp");
  }

 private:
  double tangent(double delta) const { return 1.5 * kh_ * std::sqrt(delta); }
  // (2/5) kn_h δ^2.5 + ½ |Fs|²/ks over the contacts, in row order, with
  // δ^0.5 = kn/(1.5 kn_h) from the tangent stiffness the step left.
  double elastic(const Scene& s) const {
    const auto& C = s.contacts;
    const std::int8_t* real = C.col(c_.real).data();
    const double *kn = C.col(c_.kn).data(), *fsx = C.col(c_.fsx).data(), *fsy = C.col(c_.fsy).data();
    return fixed_order_sum(C.size(), [&](std::size_t k) {
      if (real[k] <= 0) return 0.0;
      const double sd = kn[k] / (1.5 * kh_), d = sd * sd;
      return 0.4 * kh_ * d * d * sd + 0.5 * (fsx[k] * fsx[k] + fsy[k] * fsy[k]) / ks_;
    });
  }

  double kh_, ks_, mu_, dref_, beta_ = 0.0, kn_ref_ = 0.0;
  contact::Columns c_;
  std::vector<std::size_t> history_;
  contact::ForceReduction reduction_;
  std::vector<contact::EnergySums> blocks_;
  contact::EnergyQuantities energy_;
};

void register_components(ComponentRegistry& r) {
  r.add_engine<HertzMindlin>("hertz_mindlin", "Hertzian normal force, tangential spring with a Coulomb cap");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "hertz_mindlin", "1.0.0", "example out-of-tree contact law: Hertz-Mindlin", &register_components);
  return &info;
}

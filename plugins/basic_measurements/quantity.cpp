#include "gouge/error.hpp"
#include "measurements.hpp"

namespace gouge::basic {

const ParamList& QuantitySampler::params() {
  static const ParamList p = {
      Param::raw("names", "published quantities to sample, e.g. [body_force.work]"),
  };
  return p;
}

QuantitySampler::QuantitySampler(const Params& p, const Scene&) : params_(p) {
  const ConfigNode& n = p.raw("names");
  if (!n.is_sequence() || n.items().empty()) throw p.error("names", "expected a list of quantity names");
  for (const auto& item : n.items()) {
    if (!item.is_scalar()) throw InputError(item.loc(), "names", "expected a quantity name");
    names_.push_back(item.text());
  }
}

void QuantitySampler::setup(const Scene& s) {
  // Engines publish in their constructors (or setup), all before measurements' setup.
  std::vector<std::string> known;
  for (const auto& q : s.quantities) known.push_back(q.name);
  const ConfigNode& n = params_.raw("names");
  for (std::size_t k = 0; k < names_.size(); ++k) {
    std::size_t id = s.find_quantity(names_[k]);
    if (id == Scene::npos) {
      std::string near = nearest(names_[k], known);
      std::string list;
      for (const auto& q : known) list += " " + q;
      throw InputError(n.items()[k].loc(), "names",
                       "no engine publishes '" + names_[k] + "'" +
                           (near.empty() ? "; published:" + (list.empty() ? std::string(" (none)") : list)
                                         : "; did you mean '" + near + "'?"));
    }
    ids_.push_back(id);
    specs_.push_back({s.quantities[id].name, s.quantities[id].unit, s.quantities[id].doc});
  }
}

std::vector<SeriesSpec> QuantitySampler::series() const { return specs_; }

void QuantitySampler::sample(const Scene& s, double* out) const {
  for (std::size_t k = 0; k < ids_.size(); ++k) out[k] = s.quantity_value(ids_[k]);
}

}  // namespace gouge::basic

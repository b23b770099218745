#include "gouge/error.hpp"
#include "layer_measurements.hpp"

namespace gouge::layer {

const ParamList& ContactStats::params() {
  static const ParamList p = {
      Param::string("wall", "group of the moving wall's disks; empty: none").def("top_wall"),
      Param::string("base", "group of the fixed base wall's disks; empty: none").def("bottom_wall"),
      Param::string("prefix", "prefix of the series names").def(""),
  };
  return p;
}

ContactStats::ContactStats(const Params& p, const Scene& s)
    : prefix_(p.str("prefix")), wall_(resolve_group(p, s, "wall", true)), base_(resolve_group(p, s, "base", true)) {}

void ContactStats::setup(const Scene& s) {
  real_ = s.contacts.find<std::int8_t>("real");
  sliding_ = s.contacts.find<std::int8_t>("sliding");
  if (!real_.valid() || !sliding_.valid())
    throw Error(std::string("contact_stats needs the contact column") +
                (real_.valid() || sliding_.valid() ? std::string(" `") + (real_.valid() ? "sliding" : "real") + "`"
                                                   : std::string("s `real` and `sliding`")) +
                ", which a contact law such as cundall_strack (plugin cundall_strack) provides");
}

std::vector<SeriesSpec> ContactStats::series() const {
  return {
      {prefix_ + "coordination", "",
       "mean number of real contacts per layer particle: (2 layer-layer + layer-wall contacts)/layer particles"},
      {prefix_ + "sliding_fraction", "", "fraction of the real contacts touching the layer that slide (|Fs| at µ Fn)"},
      {prefix_ + "contacts", "", "number of real contacts touching at least one layer particle"},
  };
}

void ContactStats::sample(const Scene& s, double* out) const {
  const auto& P = s.particles;
  const auto& C = s.contacts;
  const std::int32_t* g = P.col(s.p.group).data();
  const std::int32_t* id1 = C.col(s.c.id1).data();
  const std::int32_t* id2 = C.col(s.c.id2).data();
  const std::int8_t* real = C.col(real_).data();
  const std::int8_t* sliding = C.col(sliding_).data();
  const std::int32_t wall = wall_, base = base_;
  auto layer = [&](std::int32_t i) { return i >= 0 && g[i] != wall && g[i] != base; };
  std::size_t n_layer = 0;
  for (std::size_t i = 0; i < P.size(); ++i) n_layer += g[i] != wall && g[i] != base;
  // Integer counts: exact, independent of order.
  std::int64_t contacts = 0, ends = 0, slide = 0;
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (real[k] <= 0) continue;
    const bool a = layer(id1[k]), b = layer(id2[k]);
    if (!a && !b) continue;
    ++contacts;
    ends += static_cast<std::int64_t>(a) + static_cast<std::int64_t>(b);
    slide += sliding[k] != 0;
  }
  out[0] = n_layer > 0 ? static_cast<double>(ends) / static_cast<double>(n_layer) : kNaN;
  out[1] = contacts > 0 ? static_cast<double>(slide) / static_cast<double>(contacts) : kNaN;
  out[2] = static_cast<double>(contacts);
}

}  // namespace gouge::layer

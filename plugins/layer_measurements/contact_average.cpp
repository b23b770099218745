#include <cmath>
#include <limits>

#include "gouge/error.hpp"
#include "layer_measurements.hpp"

namespace gouge::layer {

const ParamList& ContactAverage::params() {
  static const ParamList p = {
      Param::raw("columns", "contact columns to average over the real contacts, e.g. [age, mu]"),
      Param::string("prefix", "prefix of the series names").def(""),
  };
  return p;
}

ContactAverage::ContactAverage(const Params& p, const Scene&) : prefix_(p.str("prefix")), where_(p.loc("columns")) {
  const ConfigNode& n = p.raw("columns");
  if (!n.is_sequence() || n.items().empty()) throw p.error("columns", "expected a list of contact column names");
  for (const auto& item : n.items()) {
    if (!item.is_scalar() || item.text().empty()) throw InputError(item.loc(), "columns", "expected a column name");
    names_.push_back(item.text());
  }
}

void ContactAverage::setup(const Scene& s) {
  real_ = s.contacts.find<std::int8_t>("real");
  if (!real_.valid()) throw InputError(where_, "columns", "contact_average needs a contact law (contact column `real`)");
  for (const auto& n : names_) {
    ColumnId<double> id = s.contacts.find<double>(n);
    if (!id.valid()) {
      std::string have;
      for (std::size_t i = 0; i < s.contacts.column_count(); ++i)
        if (s.contacts.spec(i).type == ColumnType::Real) have += " " + s.contacts.spec(i).name;
      throw InputError(where_, "columns", "no real-valued contact column '" + n + "' in this scene; columns:" + have);
    }
    cols_.push_back(id);
    const ColumnSpec& cs = s.contacts.spec(id.index);
    specs_.push_back({prefix_ + "mean_" + n, cs.unit, "mean over real contacts of: " + cs.doc});
  }
}

std::vector<SeriesSpec> ContactAverage::series() const { return specs_; }

void ContactAverage::sample(const Scene& s, double* out) const {
  const auto& real = s.contacts.col(real_);
  for (std::size_t c = 0; c < cols_.size(); ++c) {
    const auto& v = s.contacts.col(cols_[c]);
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < v.size(); ++k)
      if (real[k] == 1) {
        sum += v[k];
        ++n;
      }
    out[c] = n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace gouge::layer

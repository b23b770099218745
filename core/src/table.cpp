#include "gouge/table.hpp"

#include "gouge/error.hpp"

#include <type_traits>

namespace gouge {

const char* to_string(ColumnType t) {
  switch (t) {
    case ColumnType::Real: return "real";
    case ColumnType::Int32: return "int32";
    case ColumnType::Int64: return "int64";
    case ColumnType::Int8: return "int8";
  }
  return "?";
}

std::size_t Table::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return i;
  return npos;
}

std::size_t Table::add_any(const ColumnSpec& spec) {
  if (std::size_t i = index_of(spec.name); i != npos) {
    const ColumnSpec& old = specs_[i];
    if (old.type != spec.type || old.unit != spec.unit || old.initial != spec.initial)
      throw Error(name_ + " column '" + spec.name + "' is declared twice with different types, units or initial values (" +
                  to_string(old.type) + " [" + old.unit + "] and " + to_string(spec.type) + " [" + spec.unit + "])");
    return i;
  }
  specs_.push_back(spec);
  switch (spec.type) {
    case ColumnType::Real: data_.emplace_back(Column<double>(size_, spec.initial)); break;
    case ColumnType::Int32: data_.emplace_back(Column<std::int32_t>(size_, static_cast<std::int32_t>(spec.initial))); break;
    case ColumnType::Int64: data_.emplace_back(Column<std::int64_t>(size_, static_cast<std::int64_t>(spec.initial))); break;
    case ColumnType::Int8: data_.emplace_back(Column<std::int8_t>(size_, static_cast<std::int8_t>(spec.initial))); break;
  }
  return specs_.size() - 1;
}

template <class T>
ColumnId<T> Table::require(const std::string& name, const std::string& who) const {
  ColumnId<T> id = find<T>(name);
  if (!id.valid())
    throw Error(who + " needs " + name_ + " column '" + name + "' (" + to_string(ColumnTypeOf<T>::value) +
                "), which no engine or plugin of this scene provides");
  return id;
}
template ColumnId<double> Table::require<double>(const std::string&, const std::string&) const;
template ColumnId<std::int32_t> Table::require<std::int32_t>(const std::string&, const std::string&) const;
template ColumnId<std::int64_t> Table::require<std::int64_t>(const std::string&, const std::string&) const;
template ColumnId<std::int8_t> Table::require<std::int8_t>(const std::string&, const std::string&) const;

void Table::resize(std::size_t n) {
  for (std::size_t i = 0; i < data_.size(); ++i) {
    const double init = specs_[i].initial;
    std::visit([n, init](auto& v) { v.resize(n, static_cast<typename std::decay_t<decltype(v)>::value_type>(init)); },
               data_[i]);
  }
  size_ = n;
}

void Table::reset_cell(std::size_t i, std::size_t row) {
  const double init = specs_[i].initial;
  std::visit([row, init](auto& v) { v[row] = static_cast<typename std::decay_t<decltype(v)>::value_type>(init); },
             data_[i]);
}

std::size_t Table::append_rows(std::size_t count) {
  std::size_t first = size_;
  resize(size_ + count);
  return first;
}

void Table::compact(const std::vector<std::uint8_t>& keep) {
  if (keep.size() != size_) throw Error("internal: compact mask size mismatch on " + name_);
  std::size_t out = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    if (!keep[i]) continue;
    if (out != i)
      for (auto& d : data_) std::visit([&](auto& v) { v[out] = v[i]; }, d);
    ++out;
  }
  resize(out);
}


void Table::permute(const std::vector<std::int32_t>& order) {
  if (order.size() != size_) throw Error("internal: permutation size mismatch on " + name_);
  for (auto& d : data_)
    std::visit(
        [&](auto& v) {
          using V = std::remove_reference_t<decltype(v)>;
          V& out = spare_.of<V>();
          out.resize(v.size());
          for (std::size_t i = 0; i < size_; ++i) out[i] = v[static_cast<std::size_t>(order[i])];
          v.swap(out);
        },
        d);
  spare_.release();
}

namespace {

// Whether remap(from) can rewrite each column in place: the rows it keeps
// are old rows in increasing order, all below the old size.
bool kept_rows_in_order(const std::vector<std::int32_t>& from, std::size_t old_size) {
  std::int64_t last = -1;
  for (std::int32_t f : from) {
    if (f < 0) continue;
    if (f <= last || static_cast<std::size_t>(f) >= old_size) return false;
    last = f;
  }
  return true;
}

// New row j = old row from[j] in place, for `from` increasing over its kept
// rows. A row that moves down (from[j] > j) is copied in a forward pass: the
// rows it overwrites are old rows below from[j], which no later kept row
// reads. A row that moves up (from[j] < j) is copied in a backward pass: it
// reads a row no earlier copy wrote (an increasing map that moves row a down
// onto row b < a cannot also move b up). New rows get `init` last.
template <class T>
void remap_in_place(Column<T>& v, const std::vector<std::int32_t>& from, T init) {
  const std::size_t m = from.size();
  if (m > v.capacity()) v.reserve(m + m / 256 + 64);  // a little room: the list grows and shrinks by a few rows per rebuild
  if (m > v.size()) v.resize(m);
  for (std::size_t j = 0; j < m; ++j)
    if (from[j] > static_cast<std::int64_t>(j)) v[j] = v[static_cast<std::size_t>(from[j])];
  for (std::size_t j = m; j-- > 0;)
    if (from[j] >= 0 && from[j] < static_cast<std::int64_t>(j)) v[j] = v[static_cast<std::size_t>(from[j])];
  for (std::size_t j = 0; j < m; ++j)
    if (from[j] < 0) v[j] = init;
  v.resize(m);
}

}  // namespace

void Table::remap(const std::vector<std::int32_t>& from) {
  const bool in_place = kept_rows_in_order(from, size_);
  for (std::size_t c = 0; c < data_.size(); ++c)
    std::visit(
        [&](auto& v) {
          using V = std::remove_reference_t<decltype(v)>;
          const auto init = static_cast<typename V::value_type>(specs_[c].initial);
          if (in_place) return remap_in_place(v, from, init);
          V& out = spare_.of<V>();
          out.resize(from.size());
          for (std::size_t j = 0; j < from.size(); ++j) out[j] = from[j] >= 0 ? v[static_cast<std::size_t>(from[j])] : init;
          v.swap(out);
        },
        data_[c]);
  spare_.release();
  size_ = from.size();
}

std::size_t Table::bytes_per_row() const {
  std::size_t b = 0;
  for (const auto& s : specs_) b += s.type == ColumnType::Int8 ? 1 : s.type == ColumnType::Int32 ? 4 : 8;
  return b;
}

}  // namespace gouge

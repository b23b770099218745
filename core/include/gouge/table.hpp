// Named, typed columns of equal length: the storage of particles and contacts.
// The core registers its own columns (x, y, vx, ...); plugins add theirs (for
// example `age` on contacts) when a scene uses them, so a scene without such a
// plugin carries no such column. Rows are added and removed for all columns
// at once. Hot loops fetch a column's data pointer once per step through a
// ColumnId (an index, stable for the table's life), never by name per element.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "gouge/column.hpp"

namespace gouge {

// Int8: a flag or small state (a contact's `real`, `sliding`: 0, 1 or -1),
// one byte per row where four were 2.4 x 6 B per disk at 1e6 disks.
enum class ColumnType : std::uint8_t { Real, Int32, Int64, Int8 };
const char* to_string(ColumnType t);

template <class T>
struct ColumnTypeOf;
template <>
struct ColumnTypeOf<double> {
  static constexpr ColumnType value = ColumnType::Real;
};
template <>
struct ColumnTypeOf<std::int32_t> {
  static constexpr ColumnType value = ColumnType::Int32;
};
template <>
struct ColumnTypeOf<std::int64_t> {
  static constexpr ColumnType value = ColumnType::Int64;
};
template <>
struct ColumnTypeOf<std::int8_t> {
  static constexpr ColumnType value = ColumnType::Int8;
};

struct ColumnSpec {
  std::string name;
  ColumnType type = ColumnType::Real;
  std::string unit;  // SI unit text, "" dimensionless; stored as HDF5 attribute
  std::string doc;
  bool checkpointed = true;  // false for scratch recomputed every step (e.g. force)
  // Value of new rows, and of a contact's history when the contact opens
  // (e.g. a friction coefficient starts at µ0, not at 0).
  double initial = 0.0;
};

template <class T>
struct ColumnId {
  std::size_t index = static_cast<std::size_t>(-1);
  bool valid() const { return index != static_cast<std::size_t>(-1); }
};

class Table {
 public:
  explicit Table(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }

  // Adds a column (filled with zeros to the current size). Adding an existing
  // name with the same type and unit returns it (two plugins may share a column);
  // a clash of type or unit throws.
  template <class T>
  ColumnId<T> add(const ColumnSpec& spec);
  template <class T>
  ColumnId<T> find(const std::string& name) const;  // invalid id if absent
  template <class T>
  ColumnId<T> require(const std::string& name, const std::string& who) const;  // throws if absent
  bool has(const std::string& name) const { return index_of(name) != npos; }

  template <class T>
  Column<T>& col(ColumnId<T> id) {
    return std::get<Column<T>>(data_[id.index]);
  }
  template <class T>
  const Column<T>& col(ColumnId<T> id) const {
    return std::get<Column<T>>(data_[id.index]);
  }

  std::size_t size() const { return size_; }
  void resize(std::size_t n);
  void clear() { resize(0); }
  std::size_t append_rows(std::size_t count);  // returns the first new row
  // Keeps rows with keep[i] != 0, preserving order.
  void compact(const std::vector<std::uint8_t>& keep);
  // Reorders every column: new row i is old row order[i] (a permutation).
  void permute(const std::vector<std::int32_t>& order);
  // Replaces the rows: new row j is old row from[j], or a row of initial
  // values where from[j] < 0. Where the rows kept stay in order (from[j]
  // strictly increasing over its rows >= 0: the collider's merge of two
  // sorted lists), every column is rewritten in place; otherwise one column
  // at a time through a spare, so the extra memory is one column at most,
  // never a copy of the table.
  void remap(const std::vector<std::int32_t>& from);


  std::size_t column_count() const { return specs_.size(); }
  const ColumnSpec& spec(std::size_t i) const { return specs_[i]; }
  std::size_t index_of(const std::string& name) const;
  using Storage =
      std::variant<Column<double>, Column<std::int32_t>, Column<std::int64_t>, Column<std::int8_t>>;
  const Storage& storage(std::size_t i) const { return data_[i]; }
  Storage& storage(std::size_t i) { return data_[i]; }
  std::size_t bytes_per_row() const;
  // Sets row `row` of column `i` to the column's initial value.
  void reset_cell(std::size_t i, std::size_t row);

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  std::size_t add_any(const ColumnSpec& spec);
  std::string name_;
  std::vector<ColumnSpec> specs_;
  std::vector<Storage> data_;
  std::size_t size_ = 0;
  // One spare column per type for permute() and a remap() out of order,
  // released after the call (kept, it was 29 B per disk of the run's peak at
  // 1e6). Not part of the table's value: copies start without one.
  struct Spares {
    Column<double> d;
    Column<std::int32_t> i32;
    Column<std::int64_t> i64;
    Column<std::int8_t> i8;
    Spares() = default;
    Spares(const Spares&) {}
    Spares& operator=(const Spares&) { return *this; }
    Spares(Spares&&) noexcept = default;
    Spares& operator=(Spares&&) noexcept = default;
    template <class V>
    V& of() {
      if constexpr (std::is_same_v<V, Column<double>>) return d;
      else if constexpr (std::is_same_v<V, Column<std::int32_t>>) return i32;
      else if constexpr (std::is_same_v<V, Column<std::int8_t>>) return i8;
      else return i64;
    }
    void release() { *this = Spares(); }
  } spare_;
};

template <class T>
ColumnId<T> Table::add(const ColumnSpec& spec_in) {
  ColumnSpec spec = spec_in;
  spec.type = ColumnTypeOf<T>::value;
  return ColumnId<T>{add_any(spec)};
}
template <class T>
ColumnId<T> Table::find(const std::string& name) const {
  std::size_t i = index_of(name);
  if (i == npos || specs_[i].type != ColumnTypeOf<T>::value) return {};
  return ColumnId<T>{i};
}

}  // namespace gouge

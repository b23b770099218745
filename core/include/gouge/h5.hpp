// Small RAII layer over the HDF5 C API: just what gouge's output, checkpoints
// and importers need, with errors that name the file and object.
#pragma once

#include <cstddef>
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gouge::h5 {

// Owns an hid_t and closes it with the right H5*close.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*closer)(hid_t)) : id_(id), close_(closer) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Id& operator=(Id&& o) noexcept;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  void reset();
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// Silences HDF5's own error stack printing; gouge reports errors itself.
void quiet();

// HDF5 closes every file still open when the process exits (H5_term_library).
// A file whose close already failed (a full disk) stays in its table, and the
// exit-time close then crashes inside HDF5 1.10. Call this first in main():
// gouge closes its files itself (h5::Id), so nothing is lost.
void no_close_at_exit();

// The operating system's reason for the HDF5 failure just reported ("No
// space left on device", from the file driver's entry on HDF5's error
// stack, else errno), as ": reason", or "" when there is none. Call it
// before any other HDF5 call, which clears the stack.
std::string system_reason();

// H5Fflush, throwing Error("HDF5: cannot flush 'what': reason") on failure.
void flush_file(hid_t file, const std::string& what);

// Makes sure the disk has `bytes` beyond the file's current end of
// allocation before HDF5 writes into it, and throws Error naming `path` and
// the reason if it has not. HDF5 1.10 raises the end of allocation it
// records before its data writes succeed, so a write that fails on a full
// disk leaves a file that no longer opens ("truncated file"); a write that
// cannot fail keeps the file as it was at its last flush. The blocks are
// reserved beyond the end without changing the file's size
// (FALLOC_FL_KEEP_SIZE), and a file-size limit (ulimit -f) is compared
// directly. Returns the end of the reservation (0: none was needed, or the
// filesystem cannot reserve, in which case nothing is checked); give the
// largest to release_reserve() once the file is closed.
std::uint64_t reserve_space(hid_t file, const std::string& path, std::uint64_t bytes);
// Frees reserved blocks beyond the end of a closed file.
void release_reserve(const std::string& path, std::uint64_t end);

Id create_file(const std::string& path);           // truncates (after refuse_if_in_use)
// Throws Error if another process holds HDF5's lock on an existing file.
void refuse_if_in_use(const std::string& path);
Id open_file(const std::string& path, bool write);  // throws Error naming the file
Id open_group(hid_t loc, const std::string& name);
Id create_group(hid_t loc, const std::string& name);
Id ensure_group(hid_t loc, const std::string& name);  // open or create (one level)
bool exists(hid_t loc, const std::string& name);      // link exists (one level)
void remove(hid_t loc, const std::string& name);

// Attributes (replaced if present).
void attr(hid_t obj, const std::string& name, const std::string& value);
void attr(hid_t obj, const std::string& name, double value);
void attr(hid_t obj, const std::string& name, std::int64_t value);
void attr(hid_t obj, const std::string& name, const std::vector<double>& value);
bool has_attr(hid_t obj, const std::string& name);
std::string read_attr_string(hid_t obj, const std::string& name);
double read_attr_double(hid_t obj, const std::string& name);
std::int64_t read_attr_int(hid_t obj, const std::string& name);

// Fixed-size 1-D datasets.
template <class T>
void write_array(hid_t loc, const std::string& name, const T* data, std::size_t count);
template <class T, class A>
void write_array(hid_t loc, const std::string& name, const std::vector<T, A>& data) {
  write_array(loc, name, data.data(), data.size());
}
template <class T>
std::vector<T> read_array(hid_t loc, const std::string& name);
void write_strings(hid_t loc, const std::string& name, const std::vector<std::string>& data);
std::vector<std::string> read_strings(hid_t loc, const std::string& name);
std::vector<std::string> list(hid_t group);  // names of links, in name order
std::int64_t length(hid_t loc, const std::string& dataset);

// An extendable, chunked 1-D double dataset (a series).
Id create_series(hid_t loc, const std::string& name, hsize_t chunk);
void append(hid_t dataset, const double* data, hsize_t count);
void truncate(hid_t dataset, hsize_t length);

}  // namespace gouge::h5

#include "gouge/h5.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "gouge/error.hpp"

namespace gouge::h5 {

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}
void Id::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = H5I_INVALID_HID;
}

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void no_close_at_exit() { H5dont_atexit(); }

namespace {
// The sec2 driver's entry reads "... errno = 28, error message = 'No space
// left on device', ...": keep the message.
herr_t find_system_message(unsigned, const H5E_error2_t* e, void* out) {
  auto* reason = static_cast<std::string*>(out);
  if (!e->desc || !reason->empty()) return 0;
  const std::string d = e->desc;
  const std::string key = "error message = '";
  auto b = d.find(key);
  if (b == std::string::npos) return 0;
  b += key.size();
  auto end = d.find('\'', b);
  if (end != std::string::npos) *reason = d.substr(b, end - b);
  return 0;
}
}  // namespace

std::string system_reason() {
  const int saved = errno;
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, find_system_message, &reason);
  if (reason.empty() && saved != 0) reason = std::strerror(saved);
  return reason.empty() ? std::string() : ": " + reason;
}

std::uint64_t reserve_space(hid_t file, const std::string& path, std::uint64_t bytes) {
  haddr_t eoa = 0;
  void* handle = nullptr;
  // The sec2 driver (HDF5's default) gives its file descriptor.
  if (H5Fget_eoa(file, &eoa) < 0 || H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) < 0 || !handle) return 0;
  const int fd = *static_cast<int*>(handle);
  const std::uint64_t want = eoa + bytes;
  const std::string keeps = " bytes for the next flush; the file keeps what was flushed before)";
  // A file-size limit (ulimit -f) is not seen by a reservation that keeps
  // the size: compare with it directly.
  struct rlimit rl {};
  if (::getrlimit(RLIMIT_FSIZE, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY && want > rl.rlim_cur)
    throw Error("HDF5: cannot write '" + path + "': " + std::strerror(EFBIG) + " (the file-size limit, ulimit -f, is " +
                std::to_string(rl.rlim_cur) + " bytes; reserving " + std::to_string(bytes) + keeps);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || static_cast<std::uint64_t>(st.st_size) >= want) return 0;
  // Blocks beyond the end, the file's size unchanged: HDF5 sees the same
  // file, and its writes there cannot run out of space.
  if (::fallocate(fd, FALLOC_FL_KEEP_SIZE, st.st_size, static_cast<off_t>(want) - st.st_size) == 0) return want;
  if (errno == EOPNOTSUPP || errno == ENOSYS || errno == EINVAL) return 0;  // this filesystem cannot reserve
  throw Error("HDF5: cannot write '" + path + "': " + std::strerror(errno) + " (reserving " + std::to_string(bytes) + keeps);
}

void release_reserve(const std::string& path, std::uint64_t end) {
  if (end == 0) return;
  int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && static_cast<std::uint64_t>(st.st_size) < end) {
    // A truncate to the same size frees the blocks past the end (ext4);
    // punching them out does on filesystems that do not (tmpfs).
    (void)::ftruncate(fd, st.st_size);
    (void)::fallocate(fd, FALLOC_FL_PUNCH_HOLE | FALLOC_FL_KEEP_SIZE, st.st_size, static_cast<off_t>(end) - st.st_size);
  }
  ::close(fd);
}

void flush_file(hid_t file, const std::string& what) {
  errno = 0;
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw Error("HDF5: cannot flush '" + what + "'" + system_reason());
}

namespace {
std::string name_of(hid_t obj) {
  char buf[512];
  ssize_t n = H5Iget_name(obj, buf, sizeof buf);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("?");
  char fb[1024];
  ssize_t fnl = H5Fget_name(obj, fb, sizeof fb);
  if (fnl > 0) s = std::string(fb, static_cast<std::size_t>(fnl)) + ":" + s;
  return s;
}
[[noreturn]] void fail(hid_t obj, const std::string& what) {
  const std::string reason = system_reason();  // before name_of's calls clear the stack
  throw Error("HDF5: " + what + " in " + name_of(obj) + reason);
}
template <class T>
hid_t mem_type();
template <>
hid_t mem_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t mem_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <>
hid_t mem_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <>
hid_t mem_type<std::int8_t>() { return H5T_NATIVE_INT8; }
Id string_type() {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return Id(t, H5Tclose);
}
void drop_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
}
}  // namespace

// H5Fcreate(H5F_ACC_TRUNC) truncates an existing file before it tries to
// lock it, so a second run given the first one's output would destroy that
// file and only then fail. HDF5 holds an flock() on every file it has open
// (unless HDF5_USE_FILE_LOCKING=FALSE): probe for it first, without
// truncating, and refuse a file another process (or this one) is writing.
void refuse_if_in_use(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // no such file (or unreadable: H5Fcreate will say)
  const bool busy = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases the probe's lock
  if (busy)
    throw Error("'" + path + "' is open in another process (a run writing it, or a reader: HDF5 holds its "
                "lock): refusing to overwrite it; give this run another output (-o) or close the other first");
}

Id create_file(const std::string& path) {
  refuse_if_in_use(path);
  Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // Keep files readable by older HDF5 (h5py in Debian, h5dump).
  H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18);
  errno = 0;
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  if (f < 0) throw Error("cannot create HDF5 file '" + path + "'" + system_reason());
  return Id(f, H5Fclose);
}

Id open_file(const std::string& path, bool write) {
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw Error("'" + path + "' is missing or is not an HDF5 file");
  hid_t f = H5Fopen(path.c_str(), write ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw Error("cannot open HDF5 file '" + path + "'" + (write ? " for writing" : ""));
  return Id(f, H5Fclose);
}

Id open_group(hid_t loc, const std::string& name) {
  hid_t g = H5Gopen2(loc, name.c_str(), H5P_DEFAULT);
  if (g < 0) fail(loc, "no group '" + name + "'");
  return Id(g, H5Gclose);
}
Id create_group(hid_t loc, const std::string& name) {
  hid_t g = H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail(loc, "cannot create group '" + name + "'");
  return Id(g, H5Gclose);
}
Id ensure_group(hid_t loc, const std::string& name) {
  return exists(loc, name) ? open_group(loc, name) : create_group(loc, name);
}
bool exists(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }
void remove(hid_t loc, const std::string& name) {
  if (exists(loc, name) && H5Ldelete(loc, name.c_str(), H5P_DEFAULT) < 0) fail(loc, "cannot delete '" + name + "'");
}

void attr(hid_t obj, const std::string& name, const std::string& value) {
  drop_attr(obj, name);
  Id t = string_type();
  Id sp(H5Screate(H5S_SCALAR), H5Sclose);
  Id a(H5Acreate2(obj, name.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(obj, "cannot create attribute '" + name + "'");
  const char* p = value.c_str();
  if (H5Awrite(a, t, &p) < 0) fail(obj, "cannot write attribute '" + name + "'");
}
template <class T>
static void attr_num(hid_t obj, const std::string& name, const T* v, hsize_t n, bool scalar) {
  drop_attr(obj, name);
  Id sp(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id a(H5Acreate2(obj, name.c_str(), mem_type<T>(), sp, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(obj, "cannot create attribute '" + name + "'");
  if (H5Awrite(a, mem_type<T>(), v) < 0) fail(obj, "cannot write attribute '" + name + "'");
}
void attr(hid_t obj, const std::string& name, double value) { attr_num(obj, name, &value, 1, true); }
void attr(hid_t obj, const std::string& name, std::int64_t value) { attr_num(obj, name, &value, 1, true); }
void attr(hid_t obj, const std::string& name, const std::vector<double>& value) {
  attr_num(obj, name, value.data(), value.size(), false);
}
bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

std::string read_attr_string(hid_t obj, const std::string& name) {
  Id a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(obj, "no attribute '" + name + "'");
  Id ft(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(ft) != H5T_STRING) fail(obj, "attribute '" + name + "' is not text");
  if (H5Tis_variable_str(ft) > 0) {
    Id t = string_type();
    char* p = nullptr;
    if (H5Aread(a, t, &p) < 0) fail(obj, "cannot read attribute '" + name + "'");
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  std::size_t n = H5Tget_size(ft);
  std::string s(n, '\0');
  if (H5Aread(a, ft, s.data()) < 0) fail(obj, "cannot read attribute '" + name + "'");
  return std::string(s.c_str());
}
double read_attr_double(hid_t obj, const std::string& name) {
  Id a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(obj, "no attribute '" + name + "'");
  double v = 0;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) fail(obj, "cannot read attribute '" + name + "' as a number");
  return v;
}
std::int64_t read_attr_int(hid_t obj, const std::string& name) {
  Id a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(obj, "no attribute '" + name + "'");
  std::int64_t v = 0;
  if (H5Aread(a, H5T_NATIVE_INT64, &v) < 0) fail(obj, "cannot read attribute '" + name + "' as an integer");
  return v;
}

template <class T>
void write_array(hid_t loc, const std::string& name, const T* data, std::size_t count) {
  remove(loc, name);
  hsize_t n = count;
  Id sp(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id d(H5Dcreate2(loc, name.c_str(), mem_type<T>(), sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(loc, "cannot create dataset '" + name + "'");
  if (n && H5Dwrite(d, mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(loc, "cannot write dataset '" + name + "'");
}
template <class T>
std::vector<T> read_array(hid_t loc, const std::string& name) {
  Id d(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(loc, "no dataset '" + name + "'");
  Id sp(H5Dget_space(d), H5Sclose);
  if (H5Sget_simple_extent_ndims(sp) != 1) fail(loc, "dataset '" + name + "' is not one-dimensional");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  std::vector<T> out(n);
  if (n && H5Dread(d, mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(loc, "cannot read dataset '" + name + "' as the expected type");
  return out;
}
template void write_array<double>(hid_t, const std::string&, const double*, std::size_t);
template void write_array<std::int32_t>(hid_t, const std::string&, const std::int32_t*, std::size_t);
template void write_array<std::int64_t>(hid_t, const std::string&, const std::int64_t*, std::size_t);
template void write_array<std::int8_t>(hid_t, const std::string&, const std::int8_t*, std::size_t);
template std::vector<double> read_array<double>(hid_t, const std::string&);
template std::vector<std::int32_t> read_array<std::int32_t>(hid_t, const std::string&);
template std::vector<std::int64_t> read_array<std::int64_t>(hid_t, const std::string&);
template std::vector<std::int8_t> read_array<std::int8_t>(hid_t, const std::string&);

void write_strings(hid_t loc, const std::string& name, const std::vector<std::string>& data) {
  remove(loc, name);
  hsize_t n = data.size();
  Id t = string_type();
  Id sp(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id d(H5Dcreate2(loc, name.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(loc, "cannot create dataset '" + name + "'");
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  if (n && H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0) fail(loc, "cannot write '" + name + "'");
}
std::vector<std::string> read_strings(hid_t loc, const std::string& name) {
  Id d(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(loc, "no dataset '" + name + "'");
  Id sp(H5Dget_space(d), H5Sclose);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  Id t = string_type();
  std::vector<char*> ptrs(n, nullptr);
  if (n && H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0) fail(loc, "cannot read '" + name + "' as text");
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return out;
}

std::vector<std::string> list(hid_t group) {
  std::vector<std::string> names;
  H5Literate(
      group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* op) -> herr_t {
        static_cast<std::vector<std::string>*>(op)->emplace_back(name);
        return 0;
      },
      &names);
  return names;
}

std::int64_t length(hid_t loc, const std::string& dataset) {
  Id d(H5Dopen2(loc, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(loc, "no dataset '" + dataset + "'");
  Id sp(H5Dget_space(d), H5Sclose);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  return static_cast<std::int64_t>(n);
}

Id create_series(hid_t loc, const std::string& name, hsize_t chunk) {
  hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  Id sp(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(dcpl, 1, &chunk);
  hid_t d = H5Dcreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (d < 0) fail(loc, "cannot create series '" + name + "'");
  return Id(d, H5Dclose);
}

void append(hid_t dataset, const double* data, hsize_t count) {
  if (count == 0) return;
  Id sp(H5Dget_space(dataset), H5Sclose);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  hsize_t total = n + count;
  if (H5Dset_extent(dataset, &total) < 0) fail(dataset, "cannot extend series");
  Id fsp(H5Dget_space(dataset), H5Sclose);
  H5Sselect_hyperslab(fsp, H5S_SELECT_SET, &n, nullptr, &count, nullptr);
  Id msp(H5Screate_simple(1, &count, nullptr), H5Sclose);
  if (H5Dwrite(dataset, H5T_NATIVE_DOUBLE, msp, fsp, H5P_DEFAULT, data) < 0) fail(dataset, "cannot append to series");
}

void truncate(hid_t dataset, hsize_t len) {
  if (H5Dset_extent(dataset, &len) < 0) fail(dataset, "cannot truncate series");
}

}  // namespace gouge::h5

// libFuzzer target: the checkpoint reader's validation. The input does not
// replace the file's bytes (that would fuzz libhdf5's own parser, which is
// not ours; a truncated or non-HDF5 file is in the hostile corpus): it is a
// list of edits to a real checkpoint of kBaseScene, each one of
//   overwrite one element of a dataset with a fuzzed value,
//   delete a dataset,
//   replace a dataset by one of another length (fuzzed values),
//   replace a dataset by one of the other numeric type,
//   overwrite a numeric attribute of the root with a fuzzed value,
// then the file is resumed (or branched) into a fresh simulation, which, if
// it accepts the state, must step without a crash or a sanitizer report.
#include <hdf5.h>

#include <cstring>
#include <vector>

#include "fuzz_common.hpp"
#include "gouge/checkpoint.hpp"

namespace {
using namespace gouge;

// The fuzzed bytes, consumed from the front; zeros once they run out.
struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  std::uint8_t u8() { return n ? (--n, *p++) : 0; }
  double real() {
    // Mostly special and boundary values, sometimes any 64 bits.
    static const double special[] = {0.0, -0.0, 1.0, -1.0, 1e300, -1e300, 1e-300, 3.0, 1e6, -5.0,
                                     __builtin_nan(""), __builtin_inf(), -__builtin_inf(), 2147483648.0, 4294967296.0};
    const std::uint8_t k = u8();
    if (k < 200) return special[k % (sizeof special / sizeof *special)];
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = bits << 8 | u8();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
};

const std::string& base_checkpoint() {
  static const std::string bytes = [] {
    auto sim = fuzz::load(fuzz::kBaseScene);
    if (!sim) std::abort();
    for (int i = 0; i < 20; ++i) sim->step();
    const std::string path = fuzz::scratch() + "/base.ckpt.h5";
    write_checkpoint(path, *sim, CheckpointInfo{});
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  return bytes;
}

herr_t collect(hid_t, const char* name, const H5O_info_t* info, void* out) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

herr_t collect_attr(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

void write_dataset(hid_t file, const std::string& name, bool as_int, const std::vector<double>& v) {
  const hsize_t n = v.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t d = H5Dcreate2(file, name.c_str(), as_int ? H5T_STD_I32LE : H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                       H5P_DEFAULT);
  if (d >= 0 && n) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  if (d >= 0) H5Dclose(d);
  H5Sclose(space);
}

void edit(hid_t file, Bytes& in) {
  std::vector<std::string> sets, attrs;
  H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_NATIVE, collect, &sets, H5O_INFO_BASIC);  // HDF5 1.10 (Debian 12)
  H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_attr, &attrs);
  const std::uint8_t op = in.u8() % 5;
  if (op == 4) {
    if (attrs.empty()) return;
    const std::string& a = attrs[in.u8() % attrs.size()];
    hid_t at = H5Aopen(file, a.c_str(), H5P_DEFAULT);
    hid_t type = H5Aget_type(at);
    const bool numeric = H5Tget_class(type) == H5T_INTEGER || H5Tget_class(type) == H5T_FLOAT;
    hid_t space = H5Aget_space(at);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (numeric && n > 0) {
      std::vector<double> v(static_cast<std::size_t>(n));
      for (auto& x : v) x = in.real();
      H5Awrite(at, H5T_NATIVE_DOUBLE, v.data());
    }
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(at);
    return;
  }
  if (sets.empty()) return;
  const std::string name = sets[in.u8() % sets.size()];
  hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  hid_t type = H5Dget_type(d);
  const H5T_class_t cls = H5Tget_class(type);
  hid_t space = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(space);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Tclose(type);
  const bool numeric = cls == H5T_INTEGER || cls == H5T_FLOAT;
  if (op == 0 && numeric && rank == 1 && n > 0) {
    std::vector<double> v(static_cast<std::size_t>(n));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    v[in.u8() % v.size()] = in.real();
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  }
  H5Sclose(space);
  H5Dclose(d);
  if (op == 1) H5Ldelete(file, name.c_str(), H5P_DEFAULT);
  if ((op == 2 || op == 3) && numeric) {
    std::vector<double> v(in.u8() % 9);
    for (auto& x : v) x = in.real();
    if (op == 3) v.resize(static_cast<std::size_t>(std::max<hssize_t>(n, 0)), 1.0);
    H5Ldelete(file, name.c_str(), H5P_DEFAULT);
    write_dataset(file, name, op == 3 ? cls == H5T_FLOAT : cls == H5T_INTEGER, v);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Bytes in{data, size};
  const LoadMode mode = (in.u8() & 1) ? LoadMode::Branch : LoadMode::Resume;
  const std::string path = fuzz::write("edited.ckpt.h5", base_checkpoint());
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) std::abort();
  for (int k = 0; k < 8 && !in.empty(); ++k) edit(file, in);
  H5Fclose(file);
  auto sim = fuzz::load(fuzz::kBaseScene);
  if (!sim) std::abort();  // the base scene must load
  try {
    read_checkpoint(path, *sim, mode);
  } catch (const Error&) {
    return 0;  // refused, with a message: the intended outcome of a bad edit
  }
  // Accepted: the state must be safe to step (the guard may stop it).
  try {
    for (int i = 0; i < 20; ++i) sim->step();
  } catch (const Error&) {
  }
  return 0;
}

#include <cerrno>
#include <cstring>
#include <cstdio>
#include <filesystem>

#include "gouge/error.hpp"
#include "packing.hpp"

namespace gouge::packing {

const ParamList& PackingText::params() {
  static const ParamList p = {
      Param::string("file", "output file; default: the HDF5 output with .packing.txt (relative: next to it)").def(""),
      Param::enumeration("format", {"xyr", "yade"}, "xyr: 'x y r group'; yade: 'x y z r' for ymport.text").def("xyr"),
  };
  return p;
}

PackingText::PackingText(const Params& p, const Scene&) : file_(p.str("file")), format_(p.str("format")) {}

// The file: `file` relative to the output's directory, or <output stem>.packing.txt.
std::string PackingText::path_for(const RunInfo& info) const {
  namespace fs = std::filesystem;
  fs::path out(info.output_path);
  fs::path path = file_.empty() ? fs::path(out).replace_extension(".packing.txt") : fs::path(file_);
  if (path.is_relative() && !file_.empty()) path = out.parent_path() / path;
  return path.string();
}

void PackingText::open(const Scene&, const RunInfo& info) { path_ = path_for(info); }

// Called for every snapshot; the last one (at the end of the run) wins.
void PackingText::write_snapshot(const Scene& s, std::int64_t) { write(s); }

void PackingText::write(const Scene& s) const {
  const std::string tmp = path_ + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw Error("packing_text: cannot write '" + tmp + "'");
  const auto& P = s.particles;
  std::fprintf(f, "# gouge packing at step %lld, t = %.17g s; %s\n", static_cast<long long>(s.step), s.time,
               format_ == "yade" ? "x y z r [m]" : "x y r [m] group");
  const std::vector<std::int32_t> rows = s.rows_by_uid();  // write in uid order
  for (std::size_t u = 0; u < P.size(); ++u) {
    const std::size_t i = rows.empty() ? u : static_cast<std::size_t>(rows[u]);
    const double x = P.col(s.p.x)[i], y = P.col(s.p.y)[i], r = P.col(s.p.radius)[i];
    if (format_ == "yade")
      std::fprintf(f, "%.17g %.17g 0 %.17g\n", x, y, r);
    else
      std::fprintf(f, "%.17g %.17g %.17g %s\n", x, y, r, s.group_names[static_cast<std::size_t>(P.col(s.p.group)[i])].c_str());
  }
  // Replace the previous packing only with a complete one (a full disk
  // must not leave a truncated packing under the real name).
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed || std::rename(tmp.c_str(), path_.c_str()) != 0) {
    const int why = !ok ? err : errno;
    std::remove(tmp.c_str());
    throw Error("packing_text: cannot write '" + path_ + "': " + std::strerror(why));
  }
}

}  // namespace gouge::packing

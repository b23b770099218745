#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gouge/error.hpp"
#include "gouge/units.hpp"
#include "packing.hpp"

namespace gouge::packing {

namespace {
// A token for an error message, control characters (a NUL, say) shown as \xNN.
std::string printable(const std::string& token) {
  std::string out;
  for (unsigned char c : token) {
    if (c >= ' ' && c != 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}
}  // namespace

const ParamList& TextFile::params() {
  static const ParamList p = [] {
    ParamList l = {
        Param::path("file", "the packing file (relative to the scene file)"),
        Param::enumeration("format", {"xyr", "yade"}, "xyr: 'x y r [group]' per line; yade: 'x y z r' (ymport.text)").def("xyr"),
        Param::string("unit", "length unit of the numbers in the file").def("m"),
        Param::string("group", "group of particles whose line names none").def("gouge"),
        Param::raw("blocked_groups", "blocked DOFs per group, e.g. {bottom_wall: xyZ, top_wall: xyZ}").def("{}"),
    };
    for (auto& d : Material::params()) l.push_back(d);
    return l;
  }();
  return p;
}

TextFile::TextFile(const Params& p, Scene&) : p_(p), mat_(p) {
  double unit = 1;
  try {
    Unit u = parse_unit(p.str("unit"));
    if (!(u.dim == parse_unit("m").dim)) throw Error("'" + p.str("unit") + "' is not a length unit");
    unit = u.factor;
  } catch (const Error& e) {
    throw p.error("unit", e.what());
  }
  const ConfigNode& bg = p.raw("blocked_groups");
  if (bg.is_map()) {
    for (const auto& e : bg.entries()) {
      try {
        blocked_.emplace_back(e.key, dof::parse(e.value.text()));
      } catch (const Error& ex) {
        throw InputError(e.value.loc(), e.key, ex.what());
      }
    }
  } else if (!bg.is_null()) {
    throw p.error("blocked_groups", "expected a mapping {group: letters}");
  }
  const std::string& path = p.str("file");
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw p.error("file", "'" + path + "' is " + (std::filesystem::is_directory(path, ec) ? "a directory" : "not a regular file") +
                              ", not a packing file");
  std::ifstream in(path);
  if (!in) throw p.error("file", "cannot open packing file '" + path + "'");
  const bool yade = p.str("format") == "yade";
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::vector<std::string> cols;
    for (std::string c; ss >> c;) cols.push_back(c);
    if (cols.empty()) continue;
    auto num = [&](std::size_t i) {
      char* end = nullptr;
      double v = std::strtod(cols[i].c_str(), &end);
      // The whole token: strtod stops at an embedded NUL as at the end.
      if (end != cols[i].c_str() + cols[i].size() || !std::isfinite(v)) {
        throw InputError(SourceLoc{path, lineno, 0}, "", "column " + std::to_string(i + 1) + " ('" + printable(cols[i]) +
                                                             "') is not a number");
      }
      return v * unit;
    };
    Row r;
    if (yade) {
      if (cols.size() != 4) throw InputError(SourceLoc{path, lineno, 0}, "", "expected 4 columns 'x y z r', got " + std::to_string(cols.size()));
      r = {num(0), num(1), num(3), p.str("group")};
    } else {
      if (cols.size() != 3 && cols.size() != 4)
        throw InputError(SourceLoc{path, lineno, 0}, "", "expected 3 or 4 columns 'x y r [group]', got " + std::to_string(cols.size()));
      r = {num(0), num(1), num(2), cols.size() == 4 ? cols[3] : p.str("group")};
    }
    if (!(r.r > 0)) throw InputError(SourceLoc{path, lineno, 0}, "", "the radius must be positive");
    rows_.push_back(r);
  }
  if (rows_.empty()) throw p.error("file", "packing file '" + path + "' has no particles");
}

void TextFile::generate(Scene& s) {
  for (const Row& r : rows_) {
    const std::size_t i = mat_.add(s, s.add_group(r.group), r.x, r.y, r.r);
    for (const auto& [g, d] : blocked_)
      if (g == r.group) s.particles.col(s.p.dofs)[i] = d;
  }
}

}  // namespace gouge::packing

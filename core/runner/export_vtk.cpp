// `gouge export-vtk OUT.h5 [-o DIR] [--every K]`: a run's HDF5 snapshots as
// ParaView files, for runs made without the vtk_snapshots writer. The files
// are those the writer gives (gouge/vtk.hpp, the same function), the
// displacement measured from the first snapshot.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "gouge/error.hpp"
#include "gouge/h5.hpp"
#include "gouge/vtk.hpp"

namespace gouge::cli {

int cmd_export_vtk(const Args& a) {
  const std::int64_t every = a.every > 0 ? a.every : 1;
  namespace fs = std::filesystem;
  const std::string& path = a.positional[0];
  const std::string dir = a.output.empty() ? fs::path(path).replace_extension("").string() + "_vtk" : a.output;
  h5::Id f = h5::open_file(path, false);
  if (!h5::exists(f, "snapshots")) throw Error("'" + path + "' has no snapshots (is it a gouge output?)");
  h5::Id snaps = h5::open_group(f, "snapshots");
  std::vector<std::string> names = h5::list(snaps);
  std::vector<std::int64_t> indices;
  for (const auto& n : names) {
    char* end = nullptr;
    const long long k = std::strtoll(n.c_str(), &end, 10);
    if (*end == 0 && k >= 0) indices.push_back(k);
  }
  std::sort(indices.begin(), indices.end());
  if (indices.empty()) throw Error("'" + path + "' has no snapshots");
  double period[2] = {0.0, 0.0};
  {
    h5::Id domain = h5::open_group(h5::open_group(h5::open_group(f, "parameters"), "scene"), "domain");
    for (int ax = 0; ax < 2; ++ax) {
      const std::string key = ax ? "period_y" : "period_x";
      if (h5::has_attr(domain, key)) period[ax] = h5::read_attr_double(domain, key);
    }
  }
  const std::vector<std::string> groups = h5::exists(f, "groups") ? h5::read_strings(f, "groups") : std::vector<std::string>{};
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create '" + dir + "': " + ec.message());

  std::vector<double> ref_x, ref_y;
  std::vector<vtk::Entry> entries;
  for (std::size_t n = 0; n < indices.size(); ++n) {
    const std::int64_t k = indices[n];
    h5::Id g = h5::open_group(snaps, std::to_string(k));
    h5::Id p = h5::open_group(g, "particles");
    vtk::Snapshot s;
    s.time = h5::read_attr_double(g, "time");
    s.period[0] = period[0];
    s.period[1] = period[1];
    s.group_names = groups;
    // Every K-th snapshot and the last; the first is read in any case, as
    // the displacement's reference.
    const bool skip = k % every != 0 && n + 1 != indices.size();
    if (skip && n != 0) continue;
    s.x = h5::read_array<double>(p, "x");
    s.y = h5::read_array<double>(p, "y");
    if (n == 0) {
      ref_x = s.x;
      ref_y = s.y;
    }
    if (skip) continue;
    if (s.x.size() != ref_x.size())
      throw Error("'" + path + "': snapshot " + std::to_string(k) + " has another number of particles than the first");
    s.ref_x = ref_x;
    s.ref_y = ref_y;
    s.radius = h5::read_array<double>(p, "radius");
    s.vx = h5::read_array<double>(p, "vx");
    s.vy = h5::read_array<double>(p, "vy");
    s.omega = h5::read_array<double>(p, "omega");
    s.group = h5::read_array<std::int32_t>(p, "group");
    s.uid = h5::read_array<std::int32_t>(p, "uid");
    if (h5::exists(g, "contacts")) {
      h5::Id c = h5::open_group(g, "contacts");
      if (h5::exists(c, "real") && h5::exists(c, "fn") && h5::exists(c, "fs_x") && h5::exists(c, "fs_y")) {
        const auto id1 = h5::read_array<std::int32_t>(c, "id1"), id2 = h5::read_array<std::int32_t>(c, "id2");
        const auto sx = h5::read_array<std::int32_t>(c, "shift_x"), sy = h5::read_array<std::int32_t>(c, "shift_y");
        const auto real = h5::read_array<std::int32_t>(c, "real");
        const auto fn = h5::read_array<double>(c, "fn"), fsx = h5::read_array<double>(c, "fs_x"),
                   fsy = h5::read_array<double>(c, "fs_y");
        const auto sliding = h5::exists(c, "sliding") ? h5::read_array<std::int32_t>(c, "sliding")
                                                      : std::vector<std::int32_t>(real.size(), 0);
        for (std::size_t j = 0; j < real.size(); ++j) {
          if (real[j] <= 0 || id2[j] < 0) continue;
          s.id1.push_back(id1[j]);
          s.id2.push_back(id2[j]);
          s.shift_x.push_back(sx[j]);
          s.shift_y.push_back(sy[j]);
          s.fn.push_back(fn[j]);
          s.fs.push_back(std::hypot(fsx[j], fsy[j]));
          s.sliding.push_back(sliding[j]);
        }
      }
    }
    vtk::write_snapshot(dir, k, s);
    entries.push_back({k, s.time});
  }
  vtk::write_collections(dir, entries);
  if (!a.quiet)
    std::cout << "export-vtk: " << entries.size() << " snapshot" << (entries.size() == 1 ? "" : "s") << " of " << path
              << " -> " << dir << "/particles.pvd, contacts.pvd\n";
  return kOk;
}

}  // namespace gouge::cli

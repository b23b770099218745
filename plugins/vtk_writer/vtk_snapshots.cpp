// vtk_snapshots: every snapshot of the run as ParaView files (gouge/vtk.hpp:
// particles and contacts as .vtp, one .pvd collection each), in a directory
// beside the HDF5 output. The displacement is measured from the particles'
// positions when the run started (kept in reference.txt, so a resumed run
// goes on measuring from the same start). `gouge export-vtk` writes the same
// files from a finished run's HDF5 snapshots.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gouge/error.hpp"
#include "gouge/plugin.hpp"
#include "gouge/vtk.hpp"
#include "gouge/writer.hpp"

namespace {
using namespace gouge;
namespace fs = std::filesystem;

class VtkSnapshots final : public Writer {
 public:
  static const ParamList& params() {
    static const ParamList p = {
        Param::string("dir", "directory of the files; default: the HDF5 output's name with _vtk (relative: next to it)")
            .def(""),
        Param::boolean("contacts", "also write the contacts (contacts_<k>.vtp)").def("true"),
    };
    return p;
  }
  static const char* example() { return "{dir: run_vtk}"; }
  VtkSnapshots(const Params& p, const Scene&) : dir_(p.str("dir")), contacts_(p.boolean("contacts")) {}

  std::vector<std::string> files(const RunInfo& info) const override {
    const std::string d = dir_for(info);
    return {d + "/particles.pvd", d + "/contacts.pvd", d + "/reference.txt"};
  }
  void check_resume(const RunInfo& info) const override {
    const std::string d = dir_for(info);
    if (!fs::exists(d + "/reference.txt") || !fs::exists(d + "/particles.pvd"))
      throw Error("vtk_snapshots: cannot resume: '" + d + "' has no reference.txt and particles.pvd of the run");
  }
  void open(const Scene& s, const RunInfo& info) override {
    dir_path_ = dir_for(info);
    std::error_code ec;
    fs::create_directories(dir_path_, ec);
    if (ec) throw Error("vtk_snapshots: cannot create '" + dir_path_ + "': " + ec.message());
    if (info.resumed_samples >= 0) {
      entries_ = vtk::read_collection(dir_path_);
      read_reference(s.size());
    } else {
      entries_.clear();
      write_reference(s);
    }
  }
  void write_sample(const Scene&, const std::vector<double>&) override {}
  void write_snapshot(const Scene& s, std::int64_t index) override {
    // A resumed run writes again the snapshots after its checkpoint.
    while (!entries_.empty() && entries_.back().index >= index) entries_.pop_back();
    vtk::Snapshot v = snapshot_of(s);
    vtk::write_snapshot(dir_path_, index, v);
    entries_.push_back({index, s.time});
    vtk::write_collections(dir_path_, entries_);
  }
  void close() override {}

 private:
  std::string dir_for(const RunInfo& info) const {
    fs::path out(info.output_path);
    fs::path d = dir_.empty() ? fs::path(fs::path(out).replace_extension("").string() + "_vtk") : fs::path(dir_);
    if (d.is_relative() && !dir_.empty()) d = out.parent_path() / d;
    return d.string();
  }

  vtk::Snapshot snapshot_of(const Scene& s) const {
    const auto& P = s.particles;
    const std::vector<std::int32_t> by_uid = s.rows_by_uid();
    const std::size_t n = s.size();
    auto row = [&](std::size_t u) { return by_uid.empty() ? u : static_cast<std::size_t>(by_uid[u]); };
    vtk::Snapshot v;
    v.time = s.time;
    v.period[0] = s.cell.period[0];
    v.period[1] = s.cell.period[1];
    v.group_names = s.group_names;
    v.ref_x = ref_x_;
    v.ref_y = ref_y_;
    for (std::size_t u = 0; u < n; ++u) {
      const std::size_t i = row(u);
      v.x.push_back(P.col(s.p.x)[i]);
      v.y.push_back(P.col(s.p.y)[i]);
      v.radius.push_back(P.col(s.p.radius)[i]);
      v.vx.push_back(P.col(s.p.vx)[i]);
      v.vy.push_back(P.col(s.p.vy)[i]);
      v.omega.push_back(P.col(s.p.omega)[i]);
      v.group.push_back(P.col(s.p.group)[i]);
      v.uid.push_back(P.col(s.p.uid)[i]);
    }
    const auto& C = s.contacts;
    const auto real = C.find<std::int8_t>("real");
    const auto fn = C.find<double>("fn"), fsx = C.find<double>("fs_x"), fsy = C.find<double>("fs_y");
    const auto sliding = C.find<std::int8_t>("sliding");
    if (contacts_ && real.valid() && fn.valid() && fsx.valid() && fsy.valid()) {
      const auto& uid = P.col(s.p.uid);
      for (std::size_t k = 0; k < C.size(); ++k) {
        if (C.col(real)[k] <= 0 || C.col(s.c.id2)[k] < 0) continue;
        v.id1.push_back(uid[static_cast<std::size_t>(C.col(s.c.id1)[k])]);
        v.id2.push_back(uid[static_cast<std::size_t>(C.col(s.c.id2)[k])]);
        v.shift_x.push_back(C.col(s.c.shift_x)[k]);
        v.shift_y.push_back(C.col(s.c.shift_y)[k]);
        v.fn.push_back(C.col(fn)[k]);
        v.fs.push_back(std::hypot(C.col(fsx)[k], C.col(fsy)[k]));
        v.sliding.push_back(sliding.valid() ? C.col(sliding)[k] : 0);
      }
    }
    return v;
  }

  // The start positions, uid order, at full precision.
  void write_reference(const Scene& s) {
    const std::vector<std::int32_t> by_uid = s.rows_by_uid();
    ref_x_.resize(s.size());
    ref_y_.resize(s.size());
    for (std::size_t u = 0; u < s.size(); ++u) {
      const std::size_t i = by_uid.empty() ? u : static_cast<std::size_t>(by_uid[u]);
      ref_x_[u] = s.particles.col(s.p.x)[i];
      ref_y_[u] = s.particles.col(s.p.y)[i];
    }
    const std::string path = dir_path_ + "/reference.txt", tmp = path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      char b[64];
      for (std::size_t u = 0; u < ref_x_.size(); ++u) {
        std::snprintf(b, sizeof b, "%.17g %.17g\n", ref_x_[u], ref_y_[u]);
        out << b;
      }
      out.flush();
      if (!out) throw Error("vtk_snapshots: cannot write '" + tmp + "'");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Error("vtk_snapshots: cannot write '" + path + "'");
  }
  void read_reference(std::size_t n) {
    const std::string path = dir_path_ + "/reference.txt";
    std::ifstream in(path);
    ref_x_.clear();
    ref_y_.clear();
    for (double x, y; in >> x >> y;) {
      ref_x_.push_back(x);
      ref_y_.push_back(y);
    }
    if (ref_x_.size() != n)
      throw Error("vtk_snapshots: cannot resume: '" + path + "' has " + std::to_string(ref_x_.size()) +
                  " positions for " + std::to_string(n) + " particles");
  }

  std::string dir_, dir_path_;
  bool contacts_;
  std::vector<double> ref_x_, ref_y_;
  std::vector<vtk::Entry> entries_;
};

void register_components(ComponentRegistry& r) {
  r.add_writer<VtkSnapshots>("vtk_snapshots", "every snapshot as ParaView files (.vtp particles and contacts, .pvd)");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info =
      gouge::make_plugin_info("vtk_writer", "0.1.0", "ParaView (VTK) output of the snapshots", &register_components);
  return &info;
}

#include "gouge/output.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <variant>
#include <type_traits>
#include <ctime>
#include <filesystem>

#include "gouge/error.hpp"
#include "gouge/units.hpp"
#include "gouge/version.hpp"

namespace gouge {

void write_params(hid_t group, const Params& params) {
  for (const auto& [name, v] : params.values()) {
    if (!v.present) continue;
    const ParamDecl& d = *v.decl;
    switch (d.type) {
      case ParamType::Real: h5::attr(group, name, v.real); break;
      case ParamType::Int: h5::attr(group, name, v.integer); break;
      case ParamType::Bool: h5::attr(group, name, static_cast<std::int64_t>(v.boolean)); break;
      case ParamType::String:
      case ParamType::Enum:
      case ParamType::Path: h5::attr(group, name, v.text); break;
      case ParamType::Vec2:
      case ParamType::RealList: h5::attr(group, name, v.reals); break;
      case ParamType::Raw: h5::attr(group, name, v.raw.to_yaml()); break;
      case ParamType::Section: {
        h5::Id g = h5::ensure_group(group, name);
        write_params(g, v.records.front());
        break;
      }
      case ParamType::Records: {
        h5::Id g = h5::ensure_group(group, name);
        for (std::size_t i = 0; i < v.records.size(); ++i) {
          h5::Id gi = h5::ensure_group(g, std::to_string(i));
          write_params(gi, v.records[i]);
        }
        break;
      }
    }
    if (!d.unit.empty() && (d.type == ParamType::Real || d.type == ParamType::Vec2 || d.type == ParamType::RealList)) {
      // The value is SI: record the declared unit when it is SI (factor 1, as
      // "m/s" or "kg/m^3"), else the SI dimension.
      const Unit u = parse_unit(d.unit);
      h5::attr(group, name + ".unit", u.factor == 1.0 ? d.unit : u.dim.str());
    }
  }
}

namespace {
std::string now_text() {
  std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}
}  // namespace

H5Output::H5Output(const std::string& path, const Simulation& sim, std::int64_t keep_samples,
                   std::int64_t keep_snapshots)
    : path_(path), sim_(sim), specs_(sim.series()), width_(specs_.size()) {
  h5::quiet();
  if (keep_samples < 0) {
    std::error_code ec;
    auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    file_ = h5::create_file(path);
    try {
      write_header();
      h5::Id g = h5::create_group(file_, "series");
      for (const auto& s : specs_) {
        h5::Id d = h5::create_series(g, s.name, kSeriesChunk);
        h5::attr(d, "unit", s.unit);
        h5::attr(d, "doc", s.doc);
        series_.push_back(std::move(d));
      }
      h5::create_group(file_, "snapshots");
      h5::attr(file_, "status", std::string("running"));
      flush(0.0);
    } catch (...) {
      // A file that never got past its first flush (a full disk) holds
      // nothing: do not leave a broken one behind.
      series_.clear();
      file_.reset();
      std::remove(path.c_str());
      throw;
    }
    return;
  }
  // Resume: the file must be this run's, with at least the checkpointed
  // rows; every series is checked before any is truncated.
  check_resumable(path, sim, keep_samples);
  file_ = h5::open_file(path, true);
  h5::Id g = h5::open_group(file_, "series");
  for (const auto& s : specs_) {
    hid_t d = H5Dopen2(g, s.name.c_str(), H5P_DEFAULT);
    series_.emplace_back(d, H5Dclose);
    h5::truncate(series_.back(), static_cast<hsize_t>(keep_samples));
  }
  written_ = keep_samples;
  h5::Id snaps = h5::open_group(file_, "snapshots");
  for (const auto& name : h5::list(snaps)) {
    char* end = nullptr;
    long long k = std::strtoll(name.c_str(), &end, 10);
    if (*end == 0 && k >= keep_snapshots) h5::remove(snaps, name);
  }
  snapshots_ = keep_snapshots;
  h5::attr(file_, "status", std::string("running (resumed)"));
  h5::attr(file_, "resumed_at_step", static_cast<std::int64_t>(sim.scene.step));
  flush(0.0);
}

void H5Output::check_resumable(const std::string& path, const Simulation& sim, std::int64_t keep_samples) {
  h5::quiet();
  h5::refuse_if_in_use(path);
  h5::Id f = h5::open_file(path, false);
  h5::Id g = h5::open_group(f, "series");
  for (const auto& s : sim.series()) {
    if (!h5::exists(g, s.name))
      throw Error("cannot resume into '" + path + "': it has no series '" + s.name + "' (was it written by this scene?)");
    const std::int64_t n = h5::length(g, s.name);
    if (n < keep_samples)
      throw Error("cannot resume into '" + path + "': series '" + s.name + "' has " + std::to_string(n) +
                  " rows, the checkpoint expects " + std::to_string(keep_samples));
  }
}

void H5Output::provenance(const std::string& key, const std::string& value) { h5::attr(file_, key.c_str(), value); }
void H5Output::provenance(const std::string& key, std::int64_t value) { h5::attr(file_, key.c_str(), value); }

H5Output::~H5Output() {
  if (!closed_) {
    try {
      close(0.0, "aborted");
    } catch (...) {
      // destructor: nothing sane left to do
    }
  }
}

void H5Output::write_header() {
  h5::attr(file_, "format", std::string("gouge-output"));
  h5::attr(file_, "format_version", static_cast<std::int64_t>(1));
  h5::attr(file_, "gouge_version", std::string(GOUGE_VERSION));
  h5::attr(file_, "git_commit", std::string(gouge::git_commit()));
  h5::attr(file_, "simd", std::string(GOUGE_SIMD_NAME));
  h5::attr(file_, "created", now_text());
  h5::attr(file_, "threads", static_cast<std::int64_t>(sim_.run.threads));
  h5::attr(file_, "scene_path", sim_.source.path);
  h5::attr(file_, "output_file", path_);  // as run (-o overrides output.file)
  h5::attr(file_, "scene_text", sim_.source.files.empty() ? std::string() : sim_.source.files.front().second);
  std::string all;
  for (const auto& [p, t] : sim_.source.files) all += "# ---- file: " + p + "\n" + t + "\n";
  h5::attr(file_, "scene_files", all);
  h5::attr(file_, "scene_resolved", sim_.resolved_yaml);
  h5::attr(file_, "wall_seconds", 0.0);

  h5::Id par = h5::create_group(file_, "parameters");
  h5::Id sc = h5::create_group(par, "scene");
  write_params(sc, sim_.core);
  auto group_list = [&](const char* name, const auto& slots) {
    h5::Id g = h5::create_group(par, name);
    for (const auto& s : slots) {
      h5::Id gi = h5::create_group(g, s.label);
      h5::attr(gi, "type", s.type);
      h5::attr(gi, "plugin", s.plugin);
      write_params(gi, s.params);
    }
  };
  group_list("particles", sim_.generators);
  group_list("engines", sim_.engines);
  group_list("measurements", sim_.measurements);
  group_list("writers", sim_.writers);
  {
    h5::Id g = h5::create_group(par, "plugins");
    for (const auto& n : sim_.plugin_names) h5::attr(g, n, std::string("loaded"));
  }

  Report r = sim_.derived();
  h5::Id der = h5::create_group(file_, "derived");
  for (const auto& d : r.items) {
    h5::attr(der, d.name, d.value);
    h5::attr(der, d.name + ".unit", d.unit);
    h5::attr(der, d.name + ".note", d.note);
  }
  h5::write_strings(file_, "groups", sim_.scene.group_names);
}

void H5Output::append(const std::vector<double>& row) {
  if (row.size() != width_) throw Error("internal: sample row has the wrong width");
  buffer_.insert(buffer_.end(), row.begin(), row.end());
}

void H5Output::snapshot(const Scene& scene, double wall_seconds) { flush(wall_seconds, &scene); }

// Particles in uid order and contacts naming uids, whatever order the
// collider keeps the rows in: snapshots of one run line up row by row.
// Written column by column straight from the tables: only a reordered
// column (or a contact id column in uids) is copied, one at a time, so a
// snapshot adds one column to the run's memory, not its whole state (a
// copy of every column, held until the next flush, was 400 B per disk at
// 1e6 disks: the run's peak; docs/performance.md).
void H5Output::write_snapshot(const Scene& scene) {
  // Between steps the workspace (the law's force records) is dead: its
  // memory goes back rather than sit beside the column copies.
  scene.workspace.release();
  h5::Id snaps = h5::open_group(file_, "snapshots");
  h5::Id g = h5::create_group(snaps, std::to_string(snapshots_));
  h5::attr(g, "step", static_cast<std::int64_t>(scene.step));
  h5::attr(g, "time", scene.time);
  auto put = [](hid_t grp, const ColumnSpec& spec, const auto& v) {
    h5::write_array(grp, spec.name, v);
    h5::Id d(H5Dopen2(grp, spec.name.c_str(), H5P_DEFAULT), H5Dclose);
    h5::attr(d, "unit", spec.unit);
  };
  const std::vector<std::int32_t> rows = scene.rows_by_uid();
  h5::Id pg = h5::create_group(g, "particles");
  for (std::size_t i = 0; i < scene.particles.column_count(); ++i)
    std::visit(
        [&](const auto& v) {
          if (rows.empty()) return put(pg, scene.particles.spec(i), v);
          std::remove_cvref_t<decltype(v)> out(v.size());
          for (std::size_t u = 0; u < rows.size(); ++u) out[u] = v[static_cast<std::size_t>(rows[u])];
          put(pg, scene.particles.spec(i), out);
        },
        scene.particles.storage(i));
  if (sim_.output.snapshot_contacts) {
    h5::Id cg = h5::create_group(g, "contacts");
    const auto& uid = scene.particles.col(scene.p.uid);
    for (std::size_t i = 0; i < scene.contacts.column_count(); ++i) {
      const bool ids = !rows.empty() && (i == scene.c.id1.index || i == scene.c.id2.index);
      if (!ids) {
        std::visit([&](const auto& v) { put(cg, scene.contacts.spec(i), v); }, scene.contacts.storage(i));
        continue;
      }
      Column<std::int32_t> v = std::get<Column<std::int32_t>>(scene.contacts.storage(i));
      for (std::int32_t& id : v)
        if (id >= 0) id = uid[static_cast<std::size_t>(id)];
      put(cg, scene.contacts.spec(i), v);
    }
  }
  ++snapshots_;
}

// What a flush may add to the file, generously: the rows (and a new chunk
// of every series), the snapshot if there is one, and room for HDF5's metadata.
std::uint64_t H5Output::flush_bytes(const Scene* snap) const {
  std::uint64_t b = 2 * buffer_.size() * sizeof(double) + width_ * kSeriesChunk * sizeof(double) + (256u << 10);
  if (snap)
    for (const Table* t : {&snap->particles, &snap->contacts})
      for (std::size_t i = 0; i < t->column_count(); ++i)
        b += 2 * std::visit([](const auto& v) { return v.size() * sizeof(v[0]); }, t->storage(i)) + 4096;
  return b;
}

void H5Output::flush(double wall_seconds, const Scene* snap) {
  if (closed_) return;
  reserved_end_ = std::max(reserved_end_, h5::reserve_space(file_, path_, flush_bytes(snap)));
  std::size_t rows = buffer_.size() / width_;
  if (rows) {
    std::vector<double> colbuf(rows);
    for (std::size_t c = 0; c < width_; ++c) {
      for (std::size_t r = 0; r < rows; ++r) colbuf[r] = buffer_[r * width_ + c];
      h5::append(series_[c], colbuf.data(), rows);
    }
    written_ += static_cast<std::int64_t>(rows);
    buffer_.clear();
  }
  if (snap) write_snapshot(*snap);
  h5::attr(file_, "wall_seconds", wall_seconds);
  h5::attr(file_, "samples", written_);
  h5::flush_file(file_, path_);
}

void H5Output::close(double wall_seconds, const std::string& status) {
  if (closed_) return;
  try {
    flush(wall_seconds);
  } catch (...) {
    // A full disk: release the file once, here; what was flushed stays.
    series_.clear();
    file_.reset();
    closed_ = true;
    h5::release_reserve(path_, reserved_end_);
    throw;
  }
  h5::Id t = h5::ensure_group(file_, "timing");
  for (const auto& e : sim_.engines) {
    h5::attr(t, e.label + ".seconds", e.seconds);
    h5::attr(t, e.label + ".calls", e.calls);
  }
  // The cost of this process's stepping (docs/output.md, validation/bench/).
  h5::attr(t, "stepping_seconds", sim_.cost.stepping_seconds);
  h5::attr(t, "steps", sim_.cost.steps);
  h5::attr(t, "rss_bytes", sim_.cost.rss_bytes);
  h5::attr(t, "peak_rss_bytes", sim_.cost.peak_rss_bytes);
  h5::attr(t, "particles", static_cast<std::int64_t>(sim_.scene.particles.size()));
  h5::attr(t, "contacts", static_cast<std::int64_t>(sim_.scene.contacts.size()));
  // Pairs in touch, if a contact law keeps the `real` flag (the list holds more).
  if (auto real = sim_.scene.contacts.find<std::int8_t>("real"); real.valid()) {
    std::int64_t touching = 0;
    for (std::int8_t v : sim_.scene.contacts.col(real)) touching += v != 0;
    h5::attr(t, "real_contacts", touching);
  }
  h5::attr(t, "particle_row_bytes", static_cast<std::int64_t>(sim_.scene.particles.bytes_per_row()));
  h5::attr(t, "contact_row_bytes", static_cast<std::int64_t>(sim_.scene.contacts.bytes_per_row()));
  h5::attr(file_, "status", status);
  series_.clear();
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  file_.reset();
  closed_ = true;
  h5::release_reserve(path_, reserved_end_);
}

}  // namespace gouge

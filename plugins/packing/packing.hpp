// Particle sources (generators) and the packing export writer.
#pragma once

#include <array>
#include <vector>

#include "gouge/generator.hpp"
#include "gouge/writer.hpp"

namespace gouge::packing {

// The material keys every generator here shares: density, mass model,
// thickness, density scaling, blocked DOFs.
struct Material {
  static ParamList params();
  explicit Material(const Params& p);
  double density, thickness, density_scale;
  MassModel model;
  std::int32_t dofs;
  void report(const std::string& label, Report& r) const {
    if (density_scale != 1.0)
      r.add("density_scale", density_scale, "",
            "mass scaling of the particles of '" + label + "' (the inertial number below includes it)");
  }
  // Appends one particle; returns its row.
  std::size_t add(Scene& s, std::int32_t group, double x, double y, double r) const;
};

// random_disks: a seeded polydisperse packing placed at random without
// overlap (random sequential addition, largest first) in a box; periodic
// images are respected along periodic axes. Radii are uniform in
// [r_min, r_max] or follow a power law N(>r) ∝ r^-D (Morgan 1999: D = 1.6).
// Random placement jams near an area fraction of ~0.55: compact the packing
// afterwards with a wall controller (scenes/consolidate.yaml).
class RandomDisks final : public Generator {
 public:
  static const ParamList& params();
  RandomDisks(const Params& p, Scene& s);
  void generate(Scene& s) override;
  void report(const Scene&, Report& r) const override { mat_.report(p_.label(), r); }

 private:
  Params p_;
  Material mat_;
};

// text_file: particles from a text file, one per line: "x y r [group]"
// (format xyr) or YADE's ymport.text "x y z r" (format yade). '#' starts a comment.
class TextFile final : public Generator {
 public:
  static const ParamList& params();
  TextFile(const Params& p, Scene& s);
  void generate(Scene& s) override;
  void report(const Scene&, Report& r) const override { mat_.report(p_.label(), r); }

 private:
  Params p_;
  Material mat_;
  struct Row {
    double x, y, r;
    std::string group;
  };
  std::vector<Row> rows_;
  std::vector<std::pair<std::string, std::int32_t>> blocked_;  // group -> dofs
};

// hdf5_snapshot: particles of a snapshot of an earlier gouge run (positions,
// velocities, radii, masses, groups, blocked DOFs), so that every experiment
// can start from one consolidated configuration.
class Hdf5Snapshot final : public Generator {
 public:
  static const ParamList& params();
  Hdf5Snapshot(const Params& p, Scene& s);
  void generate(Scene& s) override;
  void report(const Scene&, Report& r) const override {
    if (p_.real("density_scale") != 1.0)
      r.add("density_scale", p_.real("density_scale"), "", "extra mass scaling of the snapshot's particles");
  }

 private:
  Params p_;
};

// packing_text: writes the particles as text ("x y r group", or YADE's
// "x y z r") when the run ends, readable by text_file and by YADE's ymport.
class PackingText final : public Writer {
 public:
  static const ParamList& params();
  PackingText(const Params& p, const Scene& s);
  std::vector<std::string> files(const RunInfo& info) const override { return {path_for(info)}; }
  void open(const Scene&, const RunInfo& info) override;
  void write_sample(const Scene&, const std::vector<double>&) override {}
  void write_snapshot(const Scene& s, std::int64_t index) override;
  void close() override {}

 private:
  std::string path_for(const RunInfo& info) const;
  void write(const Scene& s) const;
  std::string file_, format_, path_;
};

}  // namespace gouge::packing

// Building small simulations from inline scene text for physics tests.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace gouge::test {

// A simulation from scene text (written to a temp dir), with real plugins.
struct Sim {
  TempDir dir;
  PluginManager plugins;
  std::unique_ptr<Simulation> sim;
  explicit Sim(const std::string& yaml, std::vector<std::string> sets = {}) {
    std::string path = dir.write("scene.yaml", yaml);
    LoadOptions lo;
    lo.overrides = std::move(sets);
    lo.output = dir.file("out.h5");
    sim = std::make_unique<Simulation>(path, lo, plugins);
  }
  Scene& scene() { return sim->scene; }
  // Particle `u` by identity (uid: the order the scene file lists them),
  // wherever the collider's spatial sort has put its row.
  std::size_t row(std::size_t u) {
    const auto& uid = scene().particles.col(scene().p.uid);
    for (std::size_t i = 0; i < uid.size(); ++i)
      if (uid[i] == static_cast<std::int32_t>(u)) return i;
    return u;
  }
  double& x(std::size_t u) { return scene().particles.col(scene().p.x)[row(u)]; }
  double& y(std::size_t u) { return scene().particles.col(scene().p.y)[row(u)]; }
  double& vx(std::size_t u) { return scene().particles.col(scene().p.vx)[row(u)]; }
  double& vy(std::size_t u) { return scene().particles.col(scene().p.vy)[row(u)]; }
  double& omega(std::size_t u) { return scene().particles.col(scene().p.omega)[row(u)]; }
  double mass(std::size_t u) { return scene().particles.col(scene().p.mass)[row(u)]; }
  double radius(std::size_t u) { return scene().particles.col(scene().p.radius)[row(u)]; }
  // Contact columns by name (lookups are fine in tests).
  const Column<double>& creal(const std::string& name) {
    return scene().contacts.col(scene().contacts.find<double>(name));
  }
  const Column<std::int32_t>& cint(const std::string& name) {
    return scene().contacts.col(scene().contacts.find<std::int32_t>(name));
  }
  // The one-byte contact flags (`real`, `sliding`).
  const Column<std::int8_t>& cflag(const std::string& name) {
    return scene().contacts.col(scene().contacts.find<std::int8_t>(name));
  }
  void step(std::int64_t n = 1) {
    for (std::int64_t k = 0; k < n; ++k) sim->step();
  }
};

// A number in scene text at full precision (std::to_string keeps 6 decimals).
inline std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The physics plugins every contact test loads.
inline const char* kPhysicsPlugins = "plugins: [integrator, collider, cundall_strack, body_force, walls]\n";

}  // namespace gouge::test

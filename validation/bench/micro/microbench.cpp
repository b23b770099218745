// Micro-benchmarks of gouge's hot kernels on the sheared 2000-disk layer of
// scenes/shear_basic.yaml (free rolling, after 300 warm-up steps), with the
// real plugins loaded by dlopen as the runner does: each engine's step() alone
// on a frozen state, the law and the integrator also inside real stepping
// (items: contacts for the law, particles otherwise), and the collider's pair
// search and spatial sort by themselves. Throughputs are per item.
#include <benchmark/benchmark.h>

#include <memory>

#include "gouge/plugin_loader.hpp"
#include "gouge/simulation.hpp"
#include "pair_search.hpp"

namespace {
using namespace gouge;

struct Layer {
  PluginManager plugins;
  std::unique_ptr<Simulation> sim;
  Layer() {
    LoadOptions lo;
    lo.output = "/tmp/gouge_microbench.h5";
    lo.overrides = {"engines.newton.rolling=1", "output.writers=[]"};
    sim = std::make_unique<Simulation>(std::string(GOUGE_SOURCE_DIR) + "/scenes/shear_basic.yaml", lo, plugins);
    for (int i = 0; i < 300; ++i) sim->step();
    particles = sim->scene.particles;
    contacts = sim->scene.contacts;
  }
  // Back to the warmed-up state: a benchmark that steps one engine alone
  // (newton with frozen forces, say) must not leave the next one a layer
  // that has flown apart.
  void reset() {
    sim->scene.particles = particles;
    sim->scene.contacts = contacts;
    ++sim->scene.particles_generation;
    ++sim->scene.contacts_generation;
  }
  Table particles{"particles"}, contacts{"contacts"};
  EngineSlot& engine(const std::string& type) {
    for (auto& e : sim->engines)
      if (e.type == type) return e;
    throw Error("no engine " + type);
  }
};

Layer& layer() {
  static Layer l;
  return l;
}

void engine_step(benchmark::State& st, const char* type, bool per_contact) {
  Layer& l = layer();
  l.reset();
  EngineSlot& e = l.engine(type);
  for (auto _ : st) e.engine->step(l.sim->scene);
  const auto items = per_contact ? l.sim->scene.contacts.size() : l.sim->scene.size();
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(items));
}
void BM_ContactLaw(benchmark::State& st) { engine_step(st, "cundall_strack", true); }
void BM_Integrator(benchmark::State& st) { engine_step(st, "newton", false); }
void BM_ColliderCheck(benchmark::State& st) { engine_step(st, "verlet_collider", false); }
void BM_ForceReset(benchmark::State& st) { engine_step(st, "force_resetter", false); }
BENCHMARK(BM_ContactLaw);
BENCHMARK(BM_Integrator);
BENCHMARK(BM_ColliderCheck);
BENCHMARK(BM_ForceReset);

// The same engines timed inside real stepping: the whole simulation steps
// (the layer shears on), and each iteration counts only the engine's own
// time. The frozen-state benchmarks above repeat one state, so the branch
// predictor learns its pattern; these do not, and are the ones to compare
// kernels by (docs/performance.md).
void engine_in_stepping(benchmark::State& st, const char* type, bool per_contact) {
  Layer& l = layer();
  l.reset();
  EngineSlot& e = l.engine(type);
  std::size_t items = 0;
  for (auto _ : st) {
    const double before = e.seconds;
    l.sim->step();
    st.SetIterationTime(e.seconds - before);
    items += per_contact ? l.sim->scene.contacts.size() : l.sim->scene.size();
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(items));
}
void BM_ContactLawStepping(benchmark::State& st) { engine_in_stepping(st, "cundall_strack", true); }
void BM_IntegratorStepping(benchmark::State& st) { engine_in_stepping(st, "newton", false); }
BENCHMARK(BM_ContactLawStepping)->UseManualTime();
BENCHMARK(BM_IntegratorStepping)->UseManualTime();

void BM_FindPairs(benchmark::State& st) {
  Layer& l = layer();
  l.reset();
  for (auto _ : st) benchmark::DoNotOptimize(collider::find_pairs(l.sim->scene, 3.5e-5));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(l.sim->scene.size()));
}
BENCHMARK(BM_FindPairs);

void BM_SpatialOrder(benchmark::State& st) {
  Layer& l = layer();
  l.reset();
  for (auto _ : st) benchmark::DoNotOptimize(collider::spatial_order(l.sim->scene, 3.5e-5));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(l.sim->scene.size()));
}
BENCHMARK(BM_SpatialOrder);

}  // namespace

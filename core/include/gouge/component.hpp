// The kinds of component a plugin can provide, and the registry a plugin fills.
//
//   Engine       a step of the engine list (engine.hpp)
//   Measurement  read-only: samples scalar series (measurement.hpp)
//   Writer       writes outputs besides the core HDF5 file (writer.hpp)
//   Generator    creates particles: packings, imports (generator.hpp)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gouge/params.hpp"

namespace gouge {

class Scene;

enum class ComponentKind : std::uint32_t { Engine = 1, Measurement = 2, Writer = 3, Generator = 4 };
const char* to_string(ComponentKind k);

class Component {
 public:
  virtual ~Component() = default;
};

// A derived number printed when a run starts and stored in the output.
struct DerivedNumber {
  std::string name;
  double value = 0.0;
  std::string unit;  // SI unit text
  std::string note;  // what it means / what range is sane
};
struct Report {
  std::vector<DerivedNumber> items;
  void add(std::string name, double value, std::string unit, std::string note) {
    items.push_back(DerivedNumber{std::move(name), value, std::move(unit), std::move(note)});
  }
};

using ComponentFactory = std::unique_ptr<Component> (*)(const Params&, Scene&);

struct ComponentSpec {
  ComponentKind kind = ComponentKind::Engine;
  std::string name;
  std::string summary;
  const ParamList* params = nullptr;
  ComponentFactory create = nullptr;
  std::string plugin;  // filled by the loader
  // One item's keys as YAML flow text ("{kn: 1e5 N/m, friction: 0.5}"), from
  // T::example() if T has one: what `gouge describe` shows, and what it
  // builds the engine from to print its contract when the defaults alone
  // are not a valid item.
  std::string example;
};

class ComponentRegistry {
 public:
  // Registers T, which must have `static const ParamList& params()` and a
  // constructor T(const Params&, Scene&).
  template <class T>
  void add(ComponentKind kind, std::string name, std::string summary) {
    ComponentSpec s;
    s.kind = kind;
    s.name = std::move(name);
    s.summary = std::move(summary);
    s.params = &params_of<T>(s.name);
    s.create = [](const Params& p, Scene& sc) -> std::unique_ptr<Component> { return std::make_unique<T>(p, sc); };
    s.example = example_of<T>();
    specs_.push_back(std::move(s));
  }
  template <class T>
  void add_engine(std::string name, std::string summary) { add<T>(ComponentKind::Engine, std::move(name), std::move(summary)); }
  // Measurements and writers are built from a const Scene: they can never
  // change the state (T(const Params&, const Scene&)).
  template <class T>
  void add_measurement(std::string name, std::string summary) { add_readonly<T>(ComponentKind::Measurement, std::move(name), std::move(summary)); }
  template <class T>
  void add_writer(std::string name, std::string summary) { add_readonly<T>(ComponentKind::Writer, std::move(name), std::move(summary)); }
  template <class T>
  void add_generator(std::string name, std::string summary) { add<T>(ComponentKind::Generator, std::move(name), std::move(summary)); }

  template <class T>
  void add_readonly(ComponentKind kind, std::string name, std::string summary) {
    ComponentSpec s;
    s.kind = kind;
    s.name = std::move(name);
    s.summary = std::move(summary);
    s.params = &params_of<T>(s.name);
    s.create = [](const Params& p, Scene& sc) -> std::unique_ptr<Component> {
      return std::make_unique<T>(p, static_cast<const Scene&>(sc));
    };
    s.example = example_of<T>();
    specs_.push_back(std::move(s));
  }

  std::vector<ComponentSpec>& specs() { return specs_; }
  const std::vector<ComponentSpec>& specs() const { return specs_; }

 private:
  // T's parameter declarations; a bad one (an unknown declared unit) is
  // reported with the component's name.
  template <class T>
  static const ParamList& params_of(const std::string& name) {
    try {
      return T::params();
    } catch (const Error& e) {
      throw Error("component '" + name + "': " + e.what());
    }
  }
  template <class T>
  static std::string example_of() {
    if constexpr (requires { T::example(); }) return T::example();
    else return {};
  }

  std::vector<ComponentSpec> specs_;
};

}  // namespace gouge

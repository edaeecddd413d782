#pragma once
// The loadings a program knows, by the scene section that selects each. A loading registers itself
// from its own folder with one line,
//
//   const RegisterLoading kRegistration{{"platen", "platen compression or Brazilian splitting", read}};
//
// and its library is linked whole (CMakeLists.txt, kolsky_loading), so that the line runs before
// main(). A scene with that section is run with that loading; a scene may have one loading section.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine_scene.hpp"
#include "io/scene_reader.hpp"
#include "loading.hpp"

namespace kolsky {

struct LoadingRegistration {
  std::string section;  // the scene section that selects the loading, e.g. "platen"; also its name in /meta
  std::string what;     // one line for listings
  // Reads the section (and the keys it owns elsewhere, e.g. stop.strain) after the engine's part.
  std::function<std::unique_ptr<LoadingScene>(SceneReader&, const EngineScene&)> read;
  // A Python file whose figures(run, out_dir, name, written) draws this loading's own figures for
  // `kolsky report` (analysis/report/kolsky_report.py); empty: none.
  std::string figure_script;
};

class LoadingRegistry {
 public:
  // Throws std::logic_error for a section registered twice.
  void add(LoadingRegistration registration);
  const LoadingRegistration* find(const std::string& section) const;
  const std::vector<LoadingRegistration>& all() const { return loadings_; }

 private:
  std::vector<LoadingRegistration> loadings_;
};

LoadingRegistry& loading_registry();

struct RegisterLoading {
  explicit RegisterLoading(LoadingRegistration registration) { loading_registry().add(std::move(registration)); }
};

}  // namespace kolsky

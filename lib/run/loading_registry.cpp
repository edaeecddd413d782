#include "loading_registry.hpp"

#include <stdexcept>

namespace kolsky {

void LoadingRegistry::add(LoadingRegistration registration) {
  if (find(registration.section))
    throw std::logic_error("loading section [" + registration.section + "] registered twice");
  loadings_.push_back(std::move(registration));
}

const LoadingRegistration* LoadingRegistry::find(const std::string& section) const {
  for (const auto& l : loadings_)
    if (l.section == section) return &l;
  return nullptr;
}

LoadingRegistry& loading_registry() {
  static LoadingRegistry registry;  // built on first use: registrations run during static initialisation
  return registry;
}

}  // namespace kolsky

#include "interface_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace kolsky {

std::uint8_t InterfaceTable::add_phase(const Phase& p) {
  if (static_cast<int>(phases_.size()) >= kMaxPhases) throw std::length_error("too many phases");
  phases_.push_back(p);
  return static_cast<std::uint8_t>(phases_.size() - 1);
}

std::uint8_t InterfaceTable::add_interface(const InterfaceParams& p) {
  if (static_cast<int>(interfaces_.size()) >= kMaxInterfaces)
    throw std::length_error("too many interface types");
  interfaces_.push_back(p);
  return static_cast<std::uint8_t>(interfaces_.size() - 1);
}

void InterfaceTable::set_rule(std::uint8_t a, std::uint8_t b, std::uint8_t k) {
  rule_[a * kMaxPhases + b] = k;
  rule_[b * kMaxPhases + a] = k;
}

void InterfaceTable::set_rule_between_clumps(std::uint8_t a, std::uint8_t b, std::uint8_t k) {
  between_clumps_[a * kMaxPhases + b] = k;
  between_clumps_[b * kMaxPhases + a] = k;
}

int InterfaceTable::phase_index(const std::string& name) const {
  for (std::size_t k = 0; k < phases_.size(); ++k)
    if (phases_[k].name == name) return static_cast<int>(k);
  return -1;
}

int InterfaceTable::interface_index(const std::string& name) const {
  for (std::size_t k = 0; k < interfaces_.size(); ++k)
    if (interfaces_[k].name == name) return static_cast<int>(k);
  return -1;
}

double InterfaceTable::max_modulus_Pa() const {
  double e = 0.0;
  for (const auto& p : interfaces_) e = std::max(e, p.E_c_Pa);
  return e;
}

}  // namespace kolsky

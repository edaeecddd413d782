#include "interface_table.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace kolsky {

std::uint8_t InterfaceTable::add_phase(const Phase& p) {
  if (static_cast<int>(phases_.size()) >= kMaxPhases) throw std::length_error("too many phases");
  phases_.push_back(p);
  return static_cast<std::uint8_t>(phases_.size() - 1);
}

std::uint8_t InterfaceTable::add_interface(const InterfaceParams& p) {
  if (static_cast<int>(interfaces_.size()) >= kMaxInterfaces)
    throw std::length_error("too many interface types");
  if (scene_interfaces_ != interfaces_.size()) throw std::logic_error("an interface added after the conventions were set");
  interfaces_.push_back(p);
  scene_interfaces_ = interfaces_.size();
  return static_cast<std::uint8_t>(interfaces_.size() - 1);
}

void InterfaceTable::set_conventions(const ContactConventions& c) {
  interfaces_.resize(scene_interfaces_);
  new_contact_.assign(kMaxPhases * kMaxPhases, kNone);
  conventions_ = c;
  for (auto& p : interfaces_) {
    p.signed_broken_reference = c.signed_broken_reference;
    p.deletes_on_tensile_break = c.delete_on_tensile_break;
  }
  if (!c.material_new_contacts) return;
  const std::size_t n = phases_.size();
  if (scene_interfaces_ + n * (n - 1) > static_cast<std::size_t>(kMaxInterfaces))
    throw std::length_error(std::to_string(n) + " phases need " + std::to_string(n * (n - 1)) +
                            " material pairs for new contacts besides the scene's " + std::to_string(scene_interfaces_) +
                            " interfaces, more than " + std::to_string(kMaxInterfaces) + " in all");
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const auto pa = static_cast<std::uint8_t>(a), pb = static_cast<std::uint8_t>(b);
      if (a == b) {
        new_contact_[a * kMaxPhases + b] = rule(pa, pa);
        continue;
      }
      const InterfaceParams& ma = material(pa);
      const InterfaceParams& mb = material(pb);
      InterfaceParams p = ma;
      p.name = phases_[a].name + "|" + phases_[b].name;
      p.E_c_j_Pa = mb.E_c_Pa;
      p.nu_c_j = mb.nu_c;
      p.tan_mu = std::min(ma.tan_mu, mb.tan_mu);  // the smaller friction angle
      p.C_Pa = p.T_Pa = p.T_yield_Pa = p.hardening = 0.0;  // a new contact is never a bond
      interfaces_.push_back(p);
      new_contact_[a * kMaxPhases + b] = static_cast<std::uint8_t>(interfaces_.size() - 1);
    }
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
  for (std::size_t k = 0; k < scene_interfaces_; ++k)  // the scene's: no bond takes a convention's pair
    if (interfaces_[k].name == name) return static_cast<int>(k);
  return -1;
}

double InterfaceTable::max_modulus_Pa() const {
  double e = 0.0;
  for (const auto& p : interfaces_) e = std::max(e, p.E_c_Pa);
  return e;
}

}  // namespace kolsky

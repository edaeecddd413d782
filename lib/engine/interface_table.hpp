#pragma once
// Interface table (docs/model.md sections 2 and 4): the contact parameters belong to the interface type of a
// pair (mortar, ITZ, aggregate, ...), never to an average of the two particles. The table is resolved
// once, when a bond or contact is created; the contact kernel only indexes it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <span>
#include <vector>

#include "contact_conventions.hpp"

namespace kolsky {

// The law's values of one interface type, in SI units: what the force stage reads. A bond given
// values of its own (a bond list's k_n, k_s, strengths: bond_table.hpp) carries one of these too.
struct ContactParams {
  double E_c_Pa = 0.0;        // contact modulus, K_n = E_c 2 R_A R_B / (R_A + R_B)   (eq. 3)
  double nu_c = 0.0;          // stiffness ratio K_s / K_n                            (eq. 3)
  double tan_mu = 0.0;        // Coulomb friction, tan(mu_c)                          (eqs. 4, 5)
  double C_Pa = 0.0;          // cohesion, F_max^s = C R^2                            (eq. 6)
  double T_Pa = 0.0;          // tensile strength, F_min^n = T R^2                    (eq. 6)
  // A bond that yields in tension (steel; docs/model.md section 2): at F_y = T_yield R^2 it
  // stretches plastically, its reference U_0 moving with it, under a yield force that hardens by
  // H = h K_n / (1 - h) per unit of plastic stretch (h = `hardening`: the post-yield stiffness per K_n),
  // until F_min^n; unloading is elastic. 0: elastic until it breaks.
  double T_yield_Pa = 0.0;
  double hardening = 0.0;
  bool yields() const { return T_yield_Pa > 0.0; }
  // The conventions of the run (contact_conventions.hpp), the same on every interface, where the
  // law reads them: a broken bond's contact keeps U_0 signed; a tensile break deletes the contact.
  bool signed_broken_reference = false;
  bool deletes_on_tensile_break = false;
  // A new contact between two materials (new_contact_stiffness = "material"): E_c_Pa and nu_c are
  // sphere i's material, these sphere j's (i < j in the pair list), and K_n, K_s take the harmonic
  // rule (pair_stiffness.hpp); 0 on every other interface.
  double E_c_j_Pa = 0.0;
  double nu_c_j = 0.0;
  bool two_materials() const { return E_c_j_Pa > 0.0; }
  // The tension at which a bond leaves the elastic path: where the 3D lanes hand it to the scalar law.
  double first_tension_Pa() const { return yields() ? std::min(T_yield_Pa, T_Pa) : T_Pa; }
};

// One interface of the table: its values and the name bonds, tables and scenes know it by.
struct InterfaceParams : ContactParams {
  std::string name;
};

struct Phase {
  std::string name;
  double density_kg_m3 = 0.0;
};

class InterfaceTable {
 public:
  static constexpr std::uint8_t kNone = 255;

  // Phases and interfaces are registered by the scene; rules map a phase pair to an interface.
  std::uint8_t add_phase(const Phase& p);
  std::uint8_t add_interface(const InterfaceParams& p);
  void set_rule(std::uint8_t phase_a, std::uint8_t phase_b, std::uint8_t interface_index);
  // The interface of two particles of these phases that belong to two different clumps (two
  // aggregates touching: ITZ in docs/model.md section 4); without such a rule the phase rule applies.
  void set_rule_between_clumps(std::uint8_t phase_a, std::uint8_t phase_b, std::uint8_t interface_index);

  // The rules as set (kNone where none is), for checks of a table.
  std::uint8_t rule(std::uint8_t phase_a, std::uint8_t phase_b) const { return rule_[phase_a * kMaxPhases + phase_b]; }
  std::uint8_t rule_between_clumps(std::uint8_t phase_a, std::uint8_t phase_b) const {
    return between_clumps_[phase_a * kMaxPhases + phase_b];
  }

  // Interface of a pair of particles. Resolved once per new contact, not in the force loop.
  std::uint8_t resolve(std::uint8_t phase_a, std::uint8_t phase_b) const {
    return rule_[phase_a * kMaxPhases + phase_b];
  }
  // Rigid clumps (aggregates = "rigid"): two spheres of one clump are one body and never interact.
  void set_clumps_rigid(bool rigid) { clumps_rigid_ = rigid; }
  bool clumps_rigid() const { return clumps_rigid_; }

  // With clump ids (-1: no clump). Precedence: two spheres of one rigid clump have none; two spheres
  // of two different clumps take the between-clumps rule of their phases if there is one; every
  // other pair takes the rule of its phases.
  std::uint8_t resolve(std::uint8_t phase_a, std::uint8_t phase_b, std::int32_t clump_a, std::int32_t clump_b) const {
    if (clumps_rigid_ && clump_a >= 0 && clump_a == clump_b) return kNone;
    if (clump_a >= 0 && clump_b >= 0 && clump_a != clump_b) {
      const auto k = between_clumps_[phase_a * kMaxPhases + phase_b];
      if (k != kNone) return k;
    }
    return rule_[phase_a * kMaxPhases + phase_b];
  }

  // The conventions (contact_conventions.hpp), set once every phase and interface is in: copies
  // them onto every interface and, for material new contacts, adds one interface for each ordered
  // pair of two phases (after the scene's, so that those keep their indices).
  void set_conventions(const ContactConventions& c);
  const ContactConventions& conventions() const { return conventions_; }
  // The interface of a contact made during the run (no bond): resolve(), or with material new
  // contacts the pair of the two spheres' own materials (a phase's material: its interface with
  // itself; two spheres of one phase take it, whatever their clumps).
  std::uint8_t resolve_new_contact(std::uint8_t phase_a, std::uint8_t phase_b, std::int32_t clump_a,
                                   std::int32_t clump_b) const {
    if (!conventions_.material_new_contacts) return resolve(phase_a, phase_b, clump_a, clump_b);
    if (clumps_rigid_ && clump_a >= 0 && clump_a == clump_b) return kNone;
    return new_contact_[phase_a * kMaxPhases + phase_b];
  }
  // A phase's own material: its interface with itself.
  const InterfaceParams& material(std::uint8_t phase) const { return interfaces_[rule(phase, phase)]; }

  const InterfaceParams& operator[](std::uint8_t k) const { return interfaces_[k]; }
  // The scene's interfaces, those bonds and tables are reported by.
  std::span<const InterfaceParams> interfaces() const { return {interfaces_.data(), scene_interfaces_}; }
  // Every interface a pair may index, the conventions' too: what the force stage reads.
  const InterfaceParams* params() const { return interfaces_.data(); }
  const std::vector<Phase>& phases() const { return phases_; }
  int phase_index(const std::string& name) const;
  int interface_index(const std::string& name) const;
  double max_modulus_Pa() const;

  static constexpr int kMaxPhases = 16;
  static constexpr int kMaxInterfaces = 32;

 private:
  std::vector<Phase> phases_;
  std::vector<InterfaceParams> interfaces_;
  std::vector<std::uint8_t> rule_ = std::vector<std::uint8_t>(kMaxPhases * kMaxPhases, kNone);
  std::vector<std::uint8_t> between_clumps_ = std::vector<std::uint8_t>(kMaxPhases * kMaxPhases, kNone);
  std::vector<std::uint8_t> new_contact_ = std::vector<std::uint8_t>(kMaxPhases * kMaxPhases, kNone);
  std::size_t scene_interfaces_ = 0;
  ContactConventions conventions_;
  bool clumps_rigid_ = false;
};

}  // namespace kolsky

#pragma once
// The choices where codes of the cohesive-frictional law part ways (docs/conventions.md): Kolsky's
// defaults, and the rules YADE's CohFrictMat applies, each switchable on its own under [contacts].
// They are fixed when the interface table is made (InterfaceTable::set_conventions): the contact law
// reads them from the interface it already holds, so a run with the defaults does exactly what it did
// without them.
#include <string>

namespace kolsky {

struct ContactConventions {
  // A contact made during the run (not a bond) between spheres of two different phases:
  // false ("interface"): the parameters of the pair's interface (the ITZ for mortar-aggregate);
  // true ("material"): each sphere's own material, the interface of its phase with itself, combined
  // as YADE does: K_n = 2 (E_a R_a)(E_b R_b) / (E_a R_a + E_b R_b), K_s the same with E nu_c, and the
  // smaller friction angle of the two.
  bool material_new_contacts = false;
  // The stress-free overlap of the contact a broken bond leaves: false ("clamped"): max(U_0, 0), so
  // that a bond made across a gap leaves a contact that starts at touching; true ("signed"): U_0
  // itself, which pushes spheres apart at a distance after a gap bond breaks.
  bool signed_broken_reference = false;
  // A bond that breaks in tension leaves no contact: its spring is released whole, and the pair
  // starts over as a new contact (reference 0, new-contact stiffness) when it next touches.
  bool delete_on_tensile_break = false;
  // A sphere against a wall: false ("wall"): K_n = 2 E_c,wall R for every sphere; true ("material"):
  // the wall's and the sphere's material in series, K_n = 2 R E_w E_s / (E_w + E_s), YADE's box
  // contact (which gives both sides the sphere's radius).
  bool material_walls = false;

  // The three rules of sphere pairs are Kolsky's own: the pair law then reads none of the others
  // (contact_law.hpp).
  bool pairs_by_default() const { return !material_new_contacts && !signed_broken_reference && !delete_on_tensile_break; }
  // YADE's CohFrictMat with fragile bonds, as Kolsky's YADE peer script sets it up.
  static ContactConventions yade() { return {true, true, true, true}; }
  // The four as [contacts] keys, for --explain.
  std::string text() const {
    return std::string("new_contact_stiffness = ") +
           (material_new_contacts ? "material (each sphere's own, harmonic)" : "interface") +
           ", broken_bond_reference = " + (signed_broken_reference ? "signed (U_0)" : "clamped (max(U_0, 0))") +
           ", delete_on_tensile_break = " + (delete_on_tensile_break ? "true" : "false") +
           ", wall_stiffness = " + (material_walls ? "material (wall and sphere in series)" : "wall (2 E_c,wall R)");
  }
};

}  // namespace kolsky

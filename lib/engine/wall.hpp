#pragma once
// Walls: rigid bodies that move with a prescribed velocity and never spin. Two shapes (wall_shape.hpp):
// a plane (platens, bar faces) through `point` with unit `normal` pointing into the specimen, and a
// roller (the supports and loading noses of a bending test): a cylinder of `radius_m` whose axis runs
// through `point` along `axis` (3D; in 2D a disc, its axis along z). A sphere touches a plane with
// U = R - distance and K_n = E_c,wall 2R, a roller with U = R + R_roller - distance to the axis and
// K_n = E_c,wall 2 R R_roller / (R + R_roller) (docs/model.md section 2, eq. 3 with the roller as the
// pair's other sphere in the plane across its axis); frictionless unless tan_mu > 0.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "dimension.hpp"

namespace kolsky {

enum class WallShape { plane, roller };

template <int D>
struct Wall {
  using Vec = typename Dim<D>::Vec;
  std::string name;
  WallShape shape = WallShape::plane;
  Vec point = Vec::Zero();
  Vec normal = Vec::Zero();  // a plane's
  double radius_m = 0.0;     // a roller's
  Vec axis = Vec::Zero();    // a roller's axis in 3D (unit); unused in 2D
  Vec velocity_m_s = Vec::Zero();
  double E_c_Pa = 0.0;
  double nu_c = 0.0;
  double tan_mu = 0.0;
  // A 3D roller that turns freely about its axis: its friction acts only along the axis (a contact
  // slides along it or sticks; across it the roller rolls and carries no tangential force).
  bool grips_along_axis_only = false;

  // Recorded every step: the total force the wall exerts on the particles (now and one step ago, for
  // the trapezoidal work of the wall), and the work done on the specimen so far.
  Vec force_on_particles_N = Vec::Zero();
  Vec previous_force_N = Vec::Zero();
  double work_J = 0.0;
  Vec displacement_m = Vec::Zero();
  Vec last_move_m = Vec::Zero();  // displacement over the last step

  // Particles close enough to touch before the next neighbour rebuild.
  std::vector<int> candidates;
  // Particles the wall never touches (1), by index; empty: it touches all. A rig's choice, made at
  // build (the bending rig's rollers on a round bar pass the spheres its bonds do not hold).
  std::vector<std::uint8_t> passes;
  // A conforming layer between wall and specimen (a cap, a bearing strip), by index, empty: none. A
  // sphere with a bedding b touches the wall b sooner (U = b + R - distance, K_n unchanged): a loading
  // seats every sphere of a rough face within the layer stress-free, so that the load spreads over
  // the face from the first step instead of resting on its highest sphere.
  std::vector<double> bedding_m;
  double bedding(std::size_t i) const { return bedding_m.empty() ? 0.0 : bedding_m[i]; }
  // Spheres glued to the wall (1), by index; empty: none. A glued sphere's normal spring holds
  // tension as well (U = b + R - distance of either sign) and its tangential spring never slides,
  // until the tension exceeds glue_strength_Pa R^2 (as a bond's, eq. 5): the glue breaks, and the
  // contact is an ordinary one from then on. The specimen of a tension test is glued to its platens
  // or bar faces.
  std::vector<std::uint8_t> glued;
  double glue_strength_Pa = 0.0;  // 0: the glue never breaks
  std::size_t glue_broken = 0;
  bool is_glued(std::size_t i) const { return !glued.empty() && glued[i]; }
  // Tangential spring per particle, allocated only for a frictional wall.
  std::vector<typename Dim<D>::Shear> shear_force_N;

  bool frictional() const { return tan_mu > 0.0 && nu_c > 0.0; }

  // wall_stiffness = "material" (contact_conventions.hpp): each phase's modulus, by phase index, and
  // a sphere's contact takes the wall and its material in series, E_w E_s / (E_w + E_s), for E_c in
  // K_n (YADE's box against a sphere). Empty: every sphere's contact takes E_c_Pa.
  std::vector<double> sphere_modulus_by_phase_Pa;
  double contact_modulus_Pa(std::uint8_t phase) const {
    if (sphere_modulus_by_phase_Pa.empty()) return E_c_Pa;
    const double e_s = sphere_modulus_by_phase_Pa[phase];
    return E_c_Pa * e_s / (E_c_Pa + e_s);
  }
  // The stiffest of its contacts' moduli (for the stable step's bound of a sphere that touches nothing).
  double max_contact_modulus_Pa() const {
    double e = sphere_modulus_by_phase_Pa.empty() ? E_c_Pa : 0.0;
    for (std::size_t p = 0; p < sphere_modulus_by_phase_Pa.size(); ++p)
      e = std::max(e, contact_modulus_Pa(static_cast<std::uint8_t>(p)));
    return e;
  }
};

// A frictionless wall on the plane x[axis] = at, its normal along +axis (`facing_up`) or -axis: the
// loading faces on a specimen's two ends (platens, bar faces).
template <int D>
Wall<D> axis_wall(std::string name, int axis, double at, bool facing_up, double E_c_Pa) {
  using Vec = typename Dim<D>::Vec;
  Wall<D> w;
  w.name = std::move(name);
  w.point[axis] = at;
  w.normal = facing_up ? Vec(Vec::Unit(axis)) : Vec(-Vec::Unit(axis));
  w.E_c_Pa = E_c_Pa;
  return w;
}

// A roller of `radius_m` about the axis through `centre` (3D: along `axis`, a unit vector; 2D: z).
template <int D>
Wall<D> roller_wall(std::string name, const typename Dim<D>::Vec& centre, double radius_m,
                    const typename Dim<D>::Vec& axis, double E_c_Pa) {
  Wall<D> w;
  w.name = std::move(name);
  w.shape = WallShape::roller;
  w.point = centre;
  w.radius_m = radius_m;
  w.axis = axis;
  w.E_c_Pa = E_c_Pa;
  return w;
}

}  // namespace kolsky

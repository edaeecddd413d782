#pragma once
// Planar walls (platens): a plane through `point` with unit `normal` pointing into the specimen, moving
// with a prescribed velocity. A sphere touches it with U = R - distance and K_n = E_c,wall 2R (docs/model.md
// section 2: a sphere against an infinitely large radius); frictionless unless tan_mu > 0.
#include <string>
#include <vector>

#include "dimension.hpp"

namespace kolsky {

template <int D>
struct Wall {
  using Vec = typename Dim<D>::Vec;
  std::string name;
  Vec point = Vec::Zero();
  Vec normal = Vec::Zero();
  Vec velocity_m_s = Vec::Zero();
  double E_c_Pa = 0.0;
  double nu_c = 0.0;
  double tan_mu = 0.0;

  // Recorded every step: the total force the wall exerts on the particles (now and one step ago, for
  // the trapezoidal work of the wall), and the work done on the specimen so far.
  Vec force_on_particles_N = Vec::Zero();
  Vec previous_force_N = Vec::Zero();
  double work_J = 0.0;
  Vec displacement_m = Vec::Zero();
  Vec last_move_m = Vec::Zero();  // displacement over the last step

  // Particles close enough to touch before the next neighbour rebuild.
  std::vector<int> candidates;
  // Tangential spring per particle, allocated only for a frictional wall.
  std::vector<typename Dim<D>::Shear> shear_force_N;

  bool frictional() const { return tan_mu > 0.0 && nu_c > 0.0; }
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

}  // namespace kolsky

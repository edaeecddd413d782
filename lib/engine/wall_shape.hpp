#pragma once
// Where a sphere meets a wall of each shape (wall.hpp): its centre's distance from the wall's surface
// (negative inside it), the unit normal there pointing from the wall towards the centre, and the normal
// stiffness of the contact for the contact modulus `E_c` (Wall::contact_modulus_Pa of the sphere's phase). The stages that touch walls (forces, candidates, the stable step, the
// energy sample) take the shape as a template parameter, chosen once per wall (with_wall_shape), so
// that no contact branches on it.
#include <cmath>

#include "contact_formulas.hpp"
#include "wall.hpp"

namespace kolsky {

template <int D, WallShape S>
struct WallSurface;

template <int D>
struct WallSurface<D, WallShape::plane> {
  using Vec = typename Dim<D>::Vec;
  // The distance of x from the plane, with the plane's normal.
  static double distance(const Wall<D>& w, const Vec& x, Vec& normal) {
    normal = w.normal;
    return (x - w.point).dot(w.normal);
  }
  static double normal_stiffness(const Wall<D>&, double r, double E_c) { return contact::wall_normal_stiffness(E_c, r); }
  // The contact of a sphere of radius r at x, if it touches: overlap U > 0, normal and K_n.
  static bool touch(const Wall<D>& w, const Vec& x, double r, double E_c, double& overlap, Vec& normal, double& kn) {
    overlap = r - (x - w.point).dot(w.normal);
    if (overlap <= 0.0) return false;
    normal = w.normal;
    kn = normal_stiffness(w, r, E_c);
    return true;
  }
};

// A roller about the axis through w.point: Axis = 0, 1 or 2 when that axis is a coordinate axis (3D;
// the component along it is dropped, no projection), -1 for any direction (and in 2D, where the
// axis is z, out of the plane).
template <int D, int Axis>
struct RollerSurface {
  using Vec = typename Dim<D>::Vec;
  // The part of x - centre across the axis.
  static Vec across_axis(const Wall<D>& w, const Vec& x) {
    Vec across = x - w.point;
    if constexpr (D == 3 && Axis >= 0) across[Axis] = 0.0;
    else if constexpr (D == 3) across -= across.dot(w.axis) * w.axis;
    return across;
  }
  // The distance of x from the roller's surface, measured across its axis; the normal is radial. A
  // centre on the axis itself (never in a run: the sphere would be inside the roller) gets the
  // loading direction -y, so that the result is finite.
  static double distance(const Wall<D>& w, const Vec& x, Vec& normal) {
    const Vec across = across_axis(w, x);
    const double d = across.norm();
    if (d > 0.0) normal = across / d;
    else normal = -Vec::Unit(1);
    return d - w.radius_m;
  }
  // Eq. 3 with R_B = R_roller: K_n = E_c 2 R R_roller / (R + R_roller).
  static double normal_stiffness(const Wall<D>& w, double r, double E_c) {
    return contact::normal_stiffness(E_c, r, w.radius_m, r + w.radius_m);
  }
  // As the plane's: a candidate that does not touch is told by the squared distance (no root); one
  // that does takes one root and one division for its normal and K_n (1 / (d (R + r)) serves both).
  static bool touch(const Wall<D>& w, const Vec& x, double r, double E_c, double& overlap, Vec& normal, double& kn) {
    const Vec across = across_axis(w, x);
    const double reach = w.radius_m + r, d2 = across.squaredNorm();
    if (d2 >= reach * reach) return false;
    const double d = std::sqrt(d2);
    if (!(d > 0.0)) {
      overlap = reach;
      normal = -Vec::Unit(1);
      kn = normal_stiffness(w, r, E_c);
      return true;
    }
    const double q = 1.0 / (d * reach);
    overlap = reach - d;
    normal = (q * reach) * across;
    kn = 2.0 * E_c * r * w.radius_m * q * d;
    return true;
  }
};

template <int D>
struct WallSurface<D, WallShape::roller> : RollerSurface<D, -1> {};

// Calls f.template operator()<Surface>() with the WallSurface of the wall's shape.
// A 3D roller whose axis is a coordinate axis (the bending rig's are along y) takes the surface that
// drops that component.
template <int D, class F>
decltype(auto) with_wall_shape(const Wall<D>& w, F&& f) {
  if (w.shape == WallShape::roller) {
    if constexpr (D == 3) {
      if (std::abs(w.axis[0]) == 1.0) return f.template operator()<RollerSurface<D, 0>>();
      if (std::abs(w.axis[1]) == 1.0) return f.template operator()<RollerSurface<D, 1>>();
      if (std::abs(w.axis[2]) == 1.0) return f.template operator()<RollerSurface<D, 2>>();
    }
    return f.template operator()<WallSurface<D, WallShape::roller>>();
  }
  return f.template operator()<WallSurface<D, WallShape::plane>>();
}

}  // namespace kolsky

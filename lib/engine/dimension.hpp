#pragma once
// Dimension traits: the 2D/3D choice is made once, at compile time (docs/model.md section 1).
// 2D: one layer of spheres, centres in the x-y plane, translation x, y and rotation about z only.
// 3D: 3 translational and 3 rotational degrees of freedom.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace kolsky {

template <int D> struct Dim;

template <> struct Dim<2> {
  static constexpr int dim = 2;
  static constexpr int rot_dofs = 1;
  using Vec = Eigen::Vector2d;
  using Ang = double;  // angular velocity / torque about z

  // The shear force lies on the tangent t = perp(n) and is stored as its signed component along t,
  // so turning it with the contact ("rotated into the current tangent plane") is exact and free.
  using Shear = double;
  static Shear zero_shear() { return 0.0; }
  static Vec perp(const Vec& n) { return Vec(-n.y(), n.x()); }
  static Vec shear_vector(Shear s, const Vec& n) { return s * perp(n); }
  static Shear tangential(const Vec& v, const Vec& n) { return v.dot(perp(n)); }
  static Shear rotate_shear(Shear s, const Vec&, Ang, double) { return s; }
  // Tangential relative velocity at the contact point, dv + w_b x arm_b - w_a x arm_a with
  // arm_a = l_a n, arm_b = -l_b n; in 2D w x n = w t, so it reduces to a scalar.
  static Shear contact_slip_velocity(const Vec& dv, Ang w_a, Ang w_b, double l_a, double l_b, const Vec& n) {
    return dv.dot(perp(n)) - (l_a * w_a + l_b * w_b);
  }
  // n x F for F = F_n n + F_s: n x n = 0 and n x t = 1.
  static Ang normal_cross_shear(Shear s, const Vec&) { return s; }
  static double norm2(Shear s) { return s * s; }
  static double dot_shear(Shear a, Shear b) { return a * b; }

  static Ang zero_ang() { return 0.0; }
  // a x b for in-plane vectors: the z component.
  static double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }
  // w x r for w along z.
  static Vec cross(Ang w, const Vec& r) { return Vec(-w * r.y(), w * r.x()); }
  static double dot_ang(Ang a, Ang b) { return a * b; }
  static double abs_ang(Ang a) { return std::abs(a); }
};

template <> struct Dim<3> {
  static constexpr int dim = 3;
  static constexpr int rot_dofs = 3;
  using Vec = Eigen::Vector3d;
  using Ang = Eigen::Vector3d;

  // The shear force vector; turned into the current tangent plane by projection, keeping its
  // magnitude, and twisted about the normal with the pair's mean spin.
  using Shear = Eigen::Vector3d;
  static Shear zero_shear() { return Shear::Zero(); }
  static Vec shear_vector(const Shear& s, const Vec&) { return s; }
  static Shear tangential(const Vec& v, const Vec& n) { return v - v.dot(n) * n; }
  static Shear rotate_shear(const Shear& fs, const Vec& n, const Ang& w_mean, double dt) {
    const double norm2 = fs.squaredNorm();
    if (norm2 == 0.0) return fs;
    Vec t = fs - fs.dot(n) * n;
    t += (w_mean.dot(n) * dt) * n.cross(t);  // twist (small rotation)
    const double t2 = t.squaredNorm();
    if (!(t2 > 0.0)) return Vec::Zero();
    // sqrt(norm2 / t2) written as sqrt(norm2 t2) * (1 / t2): the division runs beside the square root.
    const double inv_t2 = 1.0 / t2;
    return t * (std::sqrt(norm2 * t2) * inv_t2);
  }
  static double norm2(const Shear& s) { return s.squaredNorm(); }
  static double dot_shear(const Shear& a, const Shear& b) { return a.dot(b); }
  static Shear contact_slip_velocity(const Vec& dv, const Ang& w_a, const Ang& w_b, double l_a, double l_b,
                                     const Vec& n) {
    const Vec v_rel = dv - (l_a * w_a + l_b * w_b).cross(n);
    return v_rel - v_rel.dot(n) * n;
  }
  static Ang normal_cross_shear(const Shear& s, const Vec& n) { return n.cross(s); }

  static Ang zero_ang() { return Ang::Zero(); }
  static Vec cross(const Vec& a, const Vec& b) { return a.cross(b); }
  static double dot_ang(const Ang& a, const Ang& b) { return a.dot(b); }
  static double abs_ang(const Ang& a) { return a.norm(); }
};

// Scalar access to the k-th component of an angular quantity (Cundall damping acts per DOF).
inline double& ang_component(double& a, int) { return a; }
inline double ang_component(const double& a, int) { return a; }
inline double& ang_component(Eigen::Vector3d& a, int k) { return a[k]; }
inline double ang_component(const Eigen::Vector3d& a, int k) { return a[k]; }

}  // namespace kolsky

#include "inclusion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "grading.hpp"

namespace kolsky {

namespace {

// A uniformly random rotation: an angle in 2D, a unit quaternion from four normal deviates in 3D
// (Eigen's own random quaternion draws from std::rand, which is not seeded per scene).
template <int D>
Eigen::Matrix<double, D, D> random_rotation(std::mt19937_64& rng) {
  if constexpr (D == 2) {
    std::uniform_real_distribution<double> uni(0.0, 2.0 * M_PI);
    const double a = uni(rng);
    Eigen::Matrix2d m;
    m << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return m;
  } else {
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::Quaterniond q;
    do q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng));
    while (q.squaredNorm() < 1e-12);
    return q.normalized().toRotationMatrix();
  }
}

// Stratified random unit directions: jittered angles in 2D, a jittered Fibonacci sphere in 3D, so
// that the tangent planes surround the shape on every side.
template <int D>
std::vector<typename Dim<D>::Vec> stratified_directions(int count, std::mt19937_64& rng) {
  using Vec = typename Dim<D>::Vec;
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<Vec> out;
  if constexpr (D == 2) {
    const double phase = uni(rng);
    for (int k = 0; k < count; ++k) {
      const double a = 2.0 * M_PI * (k + phase + 0.4 * (uni(rng) - 0.5)) / count;
      out.emplace_back(std::cos(a), std::sin(a));
    }
  } else {
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < count; ++k) {
      const double z = 1.0 - 2.0 * (k + 0.5 + 0.4 * (uni(rng) - 0.5)) / count;
      const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double a = golden * k + 0.4 * (uni(rng) - 0.5) * golden;
      out.emplace_back(rho * std::cos(a), rho * std::sin(a), z);
    }
  }
  return out;
}

}  // namespace

template <int D>
double inclusion_measure(const Inclusion<D>& inc, int per_side) {
  using Vec = typename Dim<D>::Vec;
  const double R = inc.bounding_radius_m;
  const double h = 2.0 * R / per_side;
  std::size_t inside = 0, total = 1;
  for (int k = 0; k < D; ++k) total *= static_cast<std::size_t>(per_side);
  for (std::size_t c = 0; c < total; ++c) {
    std::size_t rest = c;
    Vec x;
    for (int k = 0; k < D; ++k) {
      x[k] = inc.centre[k] - R + h * (static_cast<double>(rest % per_side) + 0.5);
      rest /= per_side;
    }
    if (inc.contains(x)) ++inside;
  }
  return static_cast<double>(inside) * std::pow(h, D);
}

template <int D>
Inclusion<D> make_inclusion(const InclusionShapeSpec& spec, double d_m, const typename Dim<D>::Vec& centre,
                            std::mt19937_64& rng) {
  using Vec = typename Dim<D>::Vec;
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Inclusion<D> inc;
  inc.shape = spec.shape;
  inc.centre = centre;
  inc.diameter_m = d_m;
  inc.rotation = random_rotation<D>(rng);
  const double aspect = spec.aspect_min + (spec.aspect_max - spec.aspect_min) * uni(rng);
  // Axes (before scaling to d): longest = aspect x shortest; in 3D the middle axis is their geometric
  // mean. Their product is 1, so the ellipsoid already has the measure of the unit-diameter ball.
  Vec axes;
  if constexpr (D == 2) axes = Vec(std::sqrt(aspect), 1.0 / std::sqrt(aspect));
  else axes = Vec(std::cbrt(aspect), 1.0, 1.0 / std::cbrt(aspect));
  inc.semi_axes = 0.5 * d_m * axes;
  inc.bounding_radius_m = inc.semi_axes.maxCoeff();
  if (spec.shape == InclusionShape::ellipsoid) return inc;

  const int faces = spec.faces_min + static_cast<int>(uni(rng) * (spec.faces_max - spec.faces_min + 1));
  for (const Vec& u : stratified_directions<D>(std::clamp(faces, spec.faces_min, spec.faces_max), rng)) {
    // Plane tangent to the ellipsoid at p = A u: normal along A^-1 u, offset 1 / |A^-1 u|.
    const Vec m = u.cwiseQuotient(inc.semi_axes);
    inc.face_normals.push_back(m.normalized());
    inc.face_offsets.push_back(1.0 / m.norm());
  }
  for (int k = 0; k < D; ++k)
    for (double s : {-1.0, 1.0}) {
      Vec e = Vec::Zero();
      e[k] = s;
      inc.face_normals.push_back(e);
      inc.face_offsets.push_back(1.5 * inc.semi_axes[k]);
    }
  inc.bounding_radius_m = 1.5 * inc.semi_axes.norm();
  // Scale to the equivalent diameter (the tangent planes circumscribe the ellipsoid, so the polytope
  // is larger); the measure is counted on a grid (about 1 % in 3D at 40 points per side).
  const double measure = inclusion_measure(inc, D == 2 ? 160 : 40);
  const double s = std::pow(equivalent_measure(D, d_m) / measure, 1.0 / D);
  for (auto& h : inc.face_offsets) h *= s;
  inc.semi_axes *= s;
  inc.bounding_radius_m *= s;
  return inc;
}

template Inclusion<2> make_inclusion<2>(const InclusionShapeSpec&, double, const Eigen::Vector2d&, std::mt19937_64&);
template Inclusion<3> make_inclusion<3>(const InclusionShapeSpec&, double, const Eigen::Vector3d&, std::mt19937_64&);
template double inclusion_measure<2>(const Inclusion<2>&, int);
template double inclusion_measure<3>(const Inclusion<3>&, int);

}  // namespace kolsky

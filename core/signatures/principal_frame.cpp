#include "core/signatures/principal_frame.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace reebdex {
namespace {

Eigen::Vector3d column(Vec3 p) {
  return {p.x, p.y, p.z};
}

// The area-weighted centroid and the surface's total area.
std::pair<Vec3, double> surface_centroid(const TriangleMesh& mesh) {
  Vec3 weighted;
  double area = 0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const double s = triangle_area(a, b, c);
    weighted = weighted + (a + b + c) * (s / 3);
    area += s;
  }
  return {area > 0 ? weighted * (1 / area) : Vec3{}, area};
}

// The second moment of the surface about `centre`: over a triangle, ∫ x xᵀ dA is
// A/12 (Σ vᵢ vᵢᵀ + s sᵀ) with s = Σ vᵢ, exactly.
Eigen::Matrix3d surface_covariance(const TriangleMesh& mesh, Vec3 centre, double area) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d a = column(mesh.positions[t[0]] - centre),
                          b = column(mesh.positions[t[1]] - centre),
                          c = column(mesh.positions[t[2]] - centre);
    const double s =
        triangle_area(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    const Eigen::Vector3d total = a + b + c;
    sum += (s / 12) *
           (a * a.transpose() + b * b.transpose() + c * c.transpose() + total * total.transpose());
  }
  return sum / area;
}

// The mean distance to `centre` over the surface, by the edge-midpoint rule on each triangle
// (exact for quadratics; a distance is close to one away from the centre).
double surface_mean_radius(const TriangleMesh& mesh, Vec3 centre, double area) {
  double sum = 0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const double r =
        norm((a + b) * 0.5 - centre) + norm((b + c) * 0.5 - centre) + norm((c + a) * 0.5 - centre);
    sum += triangle_area(a, b, c) * r / 3;
  }
  return sum / area;
}

}  // namespace

Result<PrincipalFrame> principal_frame(const TriangleMesh& mesh) {
  const auto [centre, area] = surface_centroid(mesh);
  if (!(area > 0) || !std::isfinite(area))
    return make_error("rigid_descriptor_failed",
                      "the surface has no finite area to take a pose from");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
      surface_covariance(mesh, centre, area));
  PrincipalFrame frame;
  frame.centre = centre;
  frame.mean_radius = surface_mean_radius(mesh, centre, area);
  if (solver.info() != Eigen::Success || !(frame.mean_radius > 0) ||
      !std::isfinite(frame.mean_radius))
    return make_error("rigid_descriptor_failed", "the surface's principal axes are undefined");
  // Eigen sorts the values increasingly: the largest variance becomes the first axis.
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = solver.eigenvectors().col(2 - i);
    frame.axes[i] = {v.x(), v.y(), v.z()};
    frame.variances[i] = solver.eigenvalues()(2 - i);
  }
  // Right-handed, so that the frame is a rotation of the model's and never a mirror of it.
  frame.axes[2] = cross(frame.axes[0], frame.axes[1]);
  return frame;
}

Vec3 frame_coordinates(const PrincipalFrame& frame, Vec3 p) {
  const Vec3 d = p - frame.centre;
  const double s = 1 / frame.mean_radius;
  return {dot(d, frame.axes[0]) * s, dot(d, frame.axes[1]) * s, dot(d, frame.axes[2]) * s};
}

}  // namespace reebdex

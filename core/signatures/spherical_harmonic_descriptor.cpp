#include "core/signatures/spherical_harmonic_descriptor.h"

#include <cmath>
#include <new>
#include <numbers>

#include "core/cleaning/power_of_two_scale.h"
#include "core/signatures/spherical_harmonic_energies.h"
#include "core/signatures/surface_frame.h"

namespace reebdex {
namespace {

bool valid(const SphericalHarmonicOptions& o) {
  return o.grid >= 4 && o.grid <= 512 && o.grid_radius > 0 && std::isfinite(o.grid_radius) &&
         o.gaussian_width > 0 && o.gaussian_width <= 4 && o.spheres >= 1 && o.spheres <= 1024 &&
         o.sphere_samples >= 2 && o.sphere_samples <= 1024 && o.max_degree >= 0 &&
         2 * o.max_degree + 2 <= o.sphere_samples;
}

// Sphere s's samples at radius (s + 1/2) / spheres of the cube's half side, in the order of
// SphericalHarmonicEnergies::samples().
void sample_spheres(const VoxelField& field, const SphericalHarmonicOptions& o,
                    std::span<double> out) {
  const int n = o.sphere_samples;
  std::vector<Vec3> directions;
  directions.reserve(std::size_t(n) * n);
  for (int j = 0; j < n; ++j) {
    const double theta = std::numbers::pi * (j + 0.5) / n;
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * std::numbers::pi * k / n;
      directions.push_back(
          {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  const Vec3 centre = Vec3{1, 1, 1} * ((field.size() - 1) / 2.0);
  const double half_side = field.size() / 2.0;
  std::size_t i = 0;
  for (int s = 0; s < o.spheres; ++s) {
    const double radius = (s + 0.5) / o.spheres * half_side;
    for (const Vec3& d : directions) out[i++] = field.sample(centre + d * radius);
  }
}

}  // namespace

Result<std::vector<float>> spherical_harmonic_descriptor(const TriangleMesh& mesh,
                                                         const SphericalHarmonicOptions& options) {
  if (!valid(options))
    return make_error("rigid_descriptor_failed", "spherical harmonic options out of range");
  // In units of a power of two (exact): a mesh 1e-300 or 1e300 across neither underflows nor
  // overflows the areas, moments and voxels per unit that follow, and others get the same bits.
  TriangleMesh scaled{mesh.positions, mesh.triangles};
  scale_positions(scaled.positions, normalising_exponent(mesh.positions, mesh.triangles));
  const std::optional<SurfaceFrame> frame = surface_frame(scaled);
  if (!frame)
    return make_error("rigid_descriptor_failed",
                      "no triangle of positive area, or the surface is a single point");
  VoxelPlacement placement;
  placement.size = options.grid;
  placement.origin = frame->centroid;
  placement.voxels_per_unit = options.grid / 2.0 / (options.grid_radius * frame->rms_radius);
  try {
    const VoxelField field =
        surface_voxel_field(scaled, placement, options.function, options.gaussian_width);
    SphericalHarmonicEnergies transform(options.spheres, options.sphere_samples,
                                        options.max_degree);
    sample_spheres(field, options, transform.samples());
    const std::vector<double> energies = transform.energies();
    const int degrees = options.max_degree + 1;
    std::vector<double> weighted(energies.size());
    double sum = 0;
    for (std::size_t i = 0; i < energies.size(); ++i) {
      weighted[i] = energies[i] * (int(i) / degrees + 0.5) / options.spheres;
      sum += weighted[i] * weighted[i];
    }
    // Some of the surface is within its root mean square radius of the centroid, inside the
    // spheres: only a grid_radius below 1 with the bare indicator could leave them all at zero
    // (the vector then stays zero).
    const double scale = sum > 0 ? 1 / std::sqrt(sum) : 0;
    std::vector<float> descriptor(energies.size());
    for (std::size_t i = 0; i < energies.size(); ++i) descriptor[i] = float(weighted[i] * scale);
    return descriptor;
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory for the spherical harmonic descriptor");
  }
}

}  // namespace reebdex

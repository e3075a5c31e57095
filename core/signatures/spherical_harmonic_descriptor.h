// The Spherical Harmonic Descriptor of Kazhdan, Funkhouser and Rusinkiewicz ("Rotation invariant
// spherical harmonic representation of 3D shape descriptors", SGP 2003), a rigid (extrinsic)
// descriptor: it tells a chair from a table by where its surface is, which the intrinsic terms
// (charts, spectrum) cannot see.
//
// The surface is placed in a cube of voxels (its area-weighted centroid at the centre, its root
// mean square radius at a fixed number of voxels: surface_frame.h), made a function of space
// (surface_voxel_field.h), sampled on concentric spheres about the centre, and each sphere's
// function expanded in spherical harmonics; the energy of each degree on each sphere
// (spherical_harmonic_energies.h) is the descriptor. Invariant to translation and scale through
// the frame, to rotation by construction (up to the voxels' resampling), and it needs no
// manifold: the triangles are rasterised as they are (soups, open, many parts).
//
// Error codes: "rigid_descriptor_failed" (no triangle of positive finite area, every point at one
// place, or options out of range), "out_of_memory".
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/mesh/mesh.h"
#include "core/signatures/surface_voxel_field.h"

namespace reebdex {

// The defaults ranked best of the variants measured on the development sets, at about 1.3 ms a
// model (docs/matching.md, "Spherical harmonic descriptor (the candidate the panoramic views
// beat)").
struct SphericalHarmonicOptions {
  int grid = 48;  // voxels per side of the cube
  // The cube's half side in root mean square radii of the surface: parts farther from the
  // centroid are left out.
  double grid_radius = 2.0;
  VoxelFunction function = VoxelFunction::gaussian_distance;
  double gaussian_width = 1.5;  // voxels, at most 4
  int spheres = 16;             // radii (s + 1/2) / spheres of the cube's half side
  int sphere_samples = 32;      // per side of each sphere's (theta, phi) grid
  int max_degree = 15;          // < sphere_samples / 2
};

// spheres x (max_degree + 1) values, sphere-major: the norm of the degree-l part of the
// function on sphere s times the sphere's radius (the square of which is the sphere's share of an
// integral over the ball), the whole vector scaled to unit length: a model with more surface in
// the same places (a car's seats inside its body) is not made farther from its class by the
// amount alone. Both choices ranked better than without them.
Result<std::vector<float>> spherical_harmonic_descriptor(
    const TriangleMesh& mesh, const SphericalHarmonicOptions& options = {});

}  // namespace reebdex

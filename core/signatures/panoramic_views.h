// The rigid shape of a surface, as PANORAMA sees it (Papadakis, Pratikakis, Theoharis, Perantonis,
// "PANORAMA: a 3D shape descriptor based on panoramic views", IJCV 2010): the surface in its
// principal frame is projected onto three cylinders, one around each axis; on each, a ray from
// the cylinder towards its axis at every angle and height meets the outermost surface point,
// which gives its distance to the axis and how squarely the ray meets the surface there. The
// magnitudes of the two maps' low 2D Fourier coefficients are the descriptor: invariant to a turn
// about the axis (a shift along the angle) and to a half-turn that flips it.
#pragma once

#include <span>
#include <vector>

#include "core/base/result.h"
#include "core/mesh/mesh.h"

namespace reebdex {

// Stored with each descriptor: a change of what it holds changes this.
constexpr int kPanoramaVersion = 1;

struct PanoramaOptions {
  int angles = 64;              // samples around each cylinder
  int heights = 32;             // samples along its axis
  double half_height = 2.0;     // the cylinder's half height, in mean radii of the surface
  int angular_frequencies = 8;  // Fourier coefficients kept along the angle: 0 .. this
  int height_frequencies = 4;   // and along the height: -this .. this
  // The alignment map holds |cos|^this of the angle between the ray and the surface: PANORAMA's
  // sharpening, which weighs surfaces facing the axis over grazing ones.
  double alignment_power = 4;
};

// How many values panoramic_descriptor returns under `options`.
std::size_t panorama_size(const PanoramaOptions& options = {});

// Works on any triangles (soups, open surfaces, many pieces). Fails with "rigid_descriptor_failed"
// when the surface has no area or no pose (principal_frame), the mesh's fault; with
// "out_of_memory" when the ray caster (Embree) cannot start or allocate, or FFTW cannot plan.
Result<std::vector<float>> panoramic_descriptor(const TriangleMesh& mesh,
                                                const PanoramaOptions& options = {});

// L1 between two descriptors of the same options (each map's coefficients sum to 1), the
// smaller over the six pairings of the two models' cylinders; infinite for different sizes.
// Vectorised (panoramic_distance_kernel.cpp), to the same bits on every machine.
double panoramic_distance(std::span<const float> a, std::span<const float> b);

}  // namespace reebdex

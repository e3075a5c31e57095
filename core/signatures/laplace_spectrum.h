// The Laplace–Beltrami spectrum of a closed mesh (docs/matching.md, Spectral term), ShapeDNA's
// descriptor (Reuter, Wolter, Peinecke 2006): the smallest eigenvalues of the cotangent Laplacian
// against the lumped mass matrix, L x = lambda M x, of the mesh scaled to unit area, so that the
// values are invariant to scale as well as to rigid motion, renumbering and (nearly) to bending.
// The only file of reebdex that includes Eigen and Spectra.
#pragma once

#include <vector>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/mesh/mesh.h"

namespace reebdex {

struct SpectrumOptions {
  // How many non-zero eigenvalues are kept (chosen by measurement, docs/choices.md).
  int eigenvalues = 20;
  // Meshes with more vertices are simplified to this many for the spectrum alone (its cost grows
  // faster than the vertex count). A simplification moves the eigenvalues enough to rank worse:
  // 10,000 rather than 5,000 ranked realworld better and TOSCA the same (docs/choices.md,
  // "Spectrum").
  int max_vertices = 10000;
};

// The `count` smallest non-zero eigenvalues, ascending, of the mesh scaled to unit surface area
// (the constant function's zero eigenvalue left out). `mesh` should be one connected surface (as
// clean_mesh returns; a boundary is taken as free, Neumann's condition) with more vertices than
// count + 1; faces of zero area are left out, with the vertices in no other face. Errors:
// "spectrum_failed" for too few vertices, a solver that does not converge, or eigenvalues that
// are not a connected surface's (a second zero, a negative one), and the deadline's once it is
// reached (checked before the factorisation and at every solve of the Lanczos iteration).
Result<std::vector<double>> laplace_beltrami_spectrum(const TriangleMesh& mesh, int count,
                                                      const AnalysisDeadline& deadline = {});

}  // namespace reebdex

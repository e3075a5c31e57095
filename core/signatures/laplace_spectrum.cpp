#include "core/signatures/laplace_spectrum.h"

#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace reebdex {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// A cotangent of an angle under about 1e-6 radians: such slivers (which wraps and simplifications
// can leave) would put weights of 1e12 and more beside ones of 1, and the factorisation of
// L - sigma M then loses every digit of the small ones. A triangle whose largest cotangent is
// above this has all three scaled by one factor down to it: clamping each alone could make the
// triangle's energy negative (a flat cap: cotangents +c, +c, -c), and L no longer semi-definite.
constexpr double kMaxCotangent = 1e6;

// The cotangent stiffness matrix (positive semi-definite: the weak form of -Δ) and the lumped
// (barycentric) mass of each vertex, divided by the surface area: the mass of the mesh scaled to
// unit area, since cotangents do not change with scale. Faces of zero area (which a simplification
// can leave) carry no mass and no defined angle: left out, and so are the vertices they leave in
// no face (`vertex_of` gives each kept vertex its row, -1 for those left out). False for
// coordinates so large that areas overflow. A full (consistent) mass matrix ranked no better on
// TOSCA and costs a sparse product per iteration (docs/choices.md, "Spectrum").
bool laplacian_and_mass(const TriangleMesh& mesh, SparseMatrix& stiffness, Eigen::VectorXd& mass) {
  std::vector<int> row(mesh.positions.size(), -1);
  std::vector<double> twice_areas(mesh.triangles.size());
  int n = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    twice_areas[f] = norm(cross(b - a, c - a));
    if (!std::isfinite(twice_areas[f])) return false;
    if (twice_areas[f] > 0)
      for (int v : t)
        if (row[v] < 0) row[v] = n++;
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(mesh.triangles.size() * 12);
  mass = Eigen::VectorXd::Zero(n);
  double total_area = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const double twice_area = twice_areas[f];
    if (!(twice_area > 0)) continue;
    const Triangle& t = mesh.triangles[f];
    const Vec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
    double cot[3], largest = 0;
    for (int corner = 0; corner < 3; ++corner) {
      const Vec3 a = p[(corner + 1) % 3] - p[corner], b = p[(corner + 2) % 3] - p[corner];
      cot[corner] = dot(a, b) / twice_area;
      largest = std::max(largest, std::abs(cot[corner]));
    }
    const double scale = largest > kMaxCotangent ? kMaxCotangent / largest : 1.0;
    for (int corner = 0; corner < 3; ++corner) {
      const int i = row[t[(corner + 1) % 3]], j = row[t[(corner + 2) % 3]];
      const double half_cot = 0.5 * scale * cot[corner];  // of the angle opposite edge ij
      entries.emplace_back(i, j, -half_cot);
      entries.emplace_back(j, i, -half_cot);
      entries.emplace_back(i, i, half_cot);
      entries.emplace_back(j, j, half_cot);
      mass[row[t[corner]]] += twice_area / 6;
    }
    total_area += twice_area / 2;
  }
  stiffness.resize(n, n);
  stiffness.setFromTriplets(entries.begin(), entries.end());
  mass /= total_area;
  return n > 0;
}

// (L - sigma M)^-1 x for Spectra's shift-invert mode, by a sparse Cholesky factorisation: L - sigma
// M is positive definite for the negative shift used (L is semi-definite, see kMaxCotangent), so
// LDL^T applies, several times faster than
// the LU that Spectra's own SymShiftInvert uses for sparse matrices.
// Thrown out of the solver when the deadline has passed, and turned into its error.
struct DeadlinePassed {};

class ShiftedInverse {
 public:
  using Scalar = double;
  ShiftedInverse(const SparseMatrix& stiffness, const Eigen::VectorXd& mass,
                 const AnalysisDeadline& deadline)
      : stiffness_(stiffness), mass_(mass), deadline_(deadline) {}
  Eigen::Index rows() const { return stiffness_.rows(); }
  Eigen::Index cols() const { return stiffness_.cols(); }
  void set_shift(double sigma) {
    SparseMatrix shifted = stiffness_;
    shifted.diagonal() -= sigma * mass_;
    solver_.compute(shifted);
    if (solver_.info() != Eigen::Success) throw std::runtime_error("the factorisation failed");
  }
  // One solve per Lanczos step (a fraction of a millisecond at 5,000 vertices): the deadline is
  // checked at each, so that a solver slow to converge stops with it.
  void perform_op(const double* x, double* y) const {
    if (deadline_.passed()) throw DeadlinePassed{};
    Eigen::Map<Eigen::VectorXd>(y, rows()) =
        solver_.solve(Eigen::Map<const Eigen::VectorXd>(x, rows()));
  }

 private:
  const SparseMatrix& stiffness_;
  const Eigen::VectorXd& mass_;
  const AnalysisDeadline& deadline_;
  Eigen::SimplicialLDLT<SparseMatrix> solver_;
};

// y = M x for the diagonal (lumped) mass matrix.
class LumpedMassProduct {
 public:
  using Scalar = double;
  explicit LumpedMassProduct(const Eigen::VectorXd& mass) : mass_(mass) {}
  Eigen::Index rows() const { return mass_.size(); }
  Eigen::Index cols() const { return mass_.size(); }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, rows()) =
        mass_.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, rows()));
  }

 private:
  const Eigen::VectorXd& mass_;
};

// Below every non-zero eigenvalue of a unit-area surface that reebdex analyses (a sphere's first
// is 8 pi; a limb a hundred times longer than wide still has one near 1e-2), so that the
// eigenvalues nearest the shift are the smallest, and far enough from zero that L - sigma M is
// well conditioned.
constexpr double kShift = -1e-2;
// A Lanczos basis of twice the eigenvalues wanted and Spectra's relative tolerance of 1e-10: with
// a basis of 1.5 times, or a tolerance of 1e-6 or 1e-8, the solver converged before it had found
// every member of the sphere's multiplets, and returned the next multiplet's values in their place
// (the icosphere test fails so); a basis of three times as many is no better and no faster.
constexpr int kBasisPerWanted = 2;
constexpr double kTolerance = 1e-10;

Error spectrum_failed(const std::string& why) {
  return make_error("spectrum_failed",
                    "the Laplace-Beltrami spectrum could not be computed: " + why);
}

// The eigenvalues of a connected surface, ascending: one zero (the constant function), the rest
// positive. Anything else (a second zero from a surface in two pieces once zero-area faces are
// left out, a negative value from rounding) is refused rather than stored: ranking by it would be
// silently wrong, and the index refuses such values when it loads (storage/spectrum_table.h).
Result<std::vector<double>> surface_spectrum(std::vector<double> sorted) {
  // The zero comes out within the solver's tolerance of the largest value kept.
  const double zero_tolerance = 1e-6 * std::max(1.0, std::abs(sorted.back()));
  if (!(std::abs(sorted[0]) <= zero_tolerance))
    return spectrum_failed("the smallest eigenvalue is not zero (" + std::to_string(sorted[0]) +
                           ")");
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (!(sorted[i] > zero_tolerance) || !std::isfinite(sorted[i]))
      return spectrum_failed("eigenvalue " + std::to_string(i) + " is " +
                             std::to_string(sorted[i]) +
                             ": the surface is not in one piece, or not a surface");
  sorted.erase(sorted.begin());
  return sorted;
}

}  // namespace

Result<std::vector<double>> laplace_beltrami_spectrum(const TriangleMesh& mesh, int count,
                                                      const AnalysisDeadline& deadline) {
  const int wanted = count + 1;  // with the zero eigenvalue
  SparseMatrix stiffness;
  Eigen::VectorXd mass;
  if (!laplacian_and_mass(mesh, stiffness, mass))
    return spectrum_failed("no face has a finite, non-zero area");
  const int vertices = int(mass.size());
  if (count < 1 || vertices <= wanted + 1)
    return spectrum_failed("the mesh has too few vertices for " + std::to_string(count) +
                           " eigenvalues");
  if (auto stop = deadline.reached()) return *stop;
  try {
    ShiftedInverse inverse(stiffness, mass, deadline);
    LumpedMassProduct mass_product(mass);
    const int basis = std::min(vertices, kBasisPerWanted * wanted);
    Spectra::SymGEigsShiftSolver<ShiftedInverse, LumpedMassProduct, Spectra::GEigsMode::ShiftInvert>
        solver(inverse, mass_product, wanted, basis, kShift);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, 1000, kTolerance);
    if (solver.info() != Spectra::CompInfo::Successful)
      return spectrum_failed("the eigensolver did not converge");
    const Eigen::VectorXd values = solver.eigenvalues();
    std::vector<double> out(values.data(), values.data() + values.size());
    std::sort(out.begin(), out.end());
    return surface_spectrum(std::move(out));
  } catch (const DeadlinePassed&) {
    if (auto stop = deadline.reached()) return *stop;
    return spectrum_failed("the deadline passed");  // a time limit reached, then not: unreachable
  } catch (const std::exception& e) {
    return spectrum_failed(e.what());
  }
}

}  // namespace reebdex

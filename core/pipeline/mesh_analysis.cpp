#include "core/pipeline/mesh_analysis.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include "core/base/watched_thread.h"
#include "core/cleaning/power_of_two_scale.h"
#include "core/mesh/mesh_writing.h"
#include "core/reading/soup_validation.h"
#include "core/simplification/mesh_simplification.h"
#include "core/simplification/welded_triangles.h"

namespace reebdex {
namespace {

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

// The caps in the scaled mesh's units.
std::vector<HoleCap> scaled_cuts(std::vector<HoleCap> caps, int exponent) {
  for (HoleCap& c : caps) c.radius = std::ldexp(c.radius, exponent);
  return caps;
}

// A mesh of a few hundred vertices cannot resolve the level sets of f (on a tetrahedron the two
// diameter ends are neighbours and the Reeb graph collapses to one arc): refine it first.
void refine_coarse_mesh(CleanMesh& clean, int min_vertices) {
  const int before = clean.mesh.vertex_count();
  if (before >= min_vertices) return;
  int rounds = 0;
  while (clean.mesh.vertex_count() < min_vertices) {
    clean.mesh = midpoint_subdivision(clean.mesh);
    ++rounds;
  }
  clean.repairs.push_back({"subdivided_coarse_mesh", rounds,
                           "subdivided " + std::to_string(rounds) +
                               " times (midpoint, shape "
                               "unchanged) from " +
                               std::to_string(before) + " to " +
                               std::to_string(clean.mesh.vertex_count()) + " vertices"});
}

// A soup with more distinct positions than the budget becomes its simplification, the repair
// "simplified" last among the reading's, so that cleaning reports it first. Done before cleaning:
// each cleaning step costs up to half a second on 2M vertices, and a simplified mesh still goes
// through every one of them. A soup cleaning would refuse is left for it to name the defect.
std::optional<Error> simplify_large_soup(PolygonSoup& soup, int budget,
                                         const AnalysisDeadline& deadline) {
  if (soup.positions.size() <= static_cast<std::size_t>(budget)) return std::nullopt;
  if (validate_soup(soup, soup.positions.size())) return std::nullopt;
  try {
    TriangleMesh welded = welded_triangles(soup);
    if (auto stop = deadline.reached()) return *stop;
    const int from = welded.vertex_count();
    if (from <= budget) return std::nullopt;
    std::string message;
    if (soup.positions.size() != static_cast<std::size_t>(from))
      message = "; the file's " + std::to_string(soup.positions.size()) + " vertices had " +
                std::to_string(from) + " distinct positions";
    std::vector<Repair> repairs = std::move(soup.reading_repairs);
    // The soup (56 bytes a triangle) goes before the simplifier allocates its own arrays.
    soup = PolygonSoup{};
    // On two threads, the one stage that is: on a large mesh it is most of the analysis, and its
    // result does not depend on the thread count.
    SimplifiedMesh simplified =
        simplify_mesh(welded, budget, {.threads = 2, .deadline = &deadline});
    welded = TriangleMesh{};
    if (auto stop = deadline.reached()) return *stop;  // the mesh means nothing then
    const int to = simplified.mesh.vertex_count();
    repairs.push_back(
        {"simplified", from - to, simplification_message(from, simplified) + message});
    soup = polygon_soup(std::move(simplified.mesh));
    soup.reading_repairs = std::move(repairs);
    return std::nullopt;
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory to simplify the mesh");
  }
}

struct RigidTerms {
  std::vector<float> panorama;
  D2Histogram d2{};
};

// The analysed mesh's rigid descriptors. Both read nothing but its triangles; a wrap's are the
// wrap's, which the ranking compares with other wraps and clean meshes alike.
Result<RigidTerms> rigid_terms(const TriangleMesh& mesh, const PanoramaOptions& options) {
  try {
    auto panorama = panoramic_descriptor(mesh, options);
    if (!panorama) return panorama.error();
    return RigidTerms{std::move(*panorama), d2_distribution(mesh)};
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory for the mesh's panoramic views");
  }
}

// The spectrum of the analysed mesh, of its simplification when it has more vertices than the
// spectrum's budget; none when no eigenvalues are asked for (collections made before the spectrum).
Result<std::vector<double>> analysed_spectrum(const TriangleMesh& mesh,
                                              const SpectrumOptions& options,
                                              const AnalysisDeadline& deadline) {
  if (options.eigenvalues == 0) return std::vector<double>{};
  if (mesh.vertex_count() <= options.max_vertices)
    return laplace_beltrami_spectrum(mesh, options.eigenvalues, deadline);
  try {
    const SimplifiedMesh coarse =
        simplify_mesh(mesh, options.max_vertices, {.deadline = &deadline});
    if (auto stop = deadline.reached()) return *stop;  // the coarse mesh means nothing then
    return laplace_beltrami_spectrum(coarse.mesh, options.eigenvalues, deadline);
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory to simplify the mesh for its spectrum");
  }
}

Result<MeshAnalysis> analyse_read(Result<PolygonSoup> soup, double read_ms,
                                  const AnalysisOptions& options) {
  if (!soup) return soup.error();
  if (auto stop = options.deadline.reached()) return *stop;
  MeshAnalysis out;
  out.read_ms = read_ms;
  const auto simplify_start = std::chrono::steady_clock::now();
  if (auto error = simplify_large_soup(*soup, options.simplify_above, options.deadline))
    return *error;
  out.simplify_ms = elapsed_ms(simplify_start);
  if (auto stop = options.deadline.reached()) return *stop;
  const auto start = std::chrono::steady_clock::now();
  CleanOptions clean_options = options.clean;
  clean_options.max_vertices = std::min(clean_options.max_vertices, options.read.max_vertices);
  // The soup (a vector per face: 56 bytes a triangle) is not needed past cleaning; freed there
  // it is not part of the signature's peak (270 MB of a 2M-vertex mesh's).
  auto surface = clean_or_wrap(std::move(*soup), clean_options, options.repair, options.wrap,
                               options.deadline);
  if (!surface) return surface.error();
  out.clean = std::move(surface->clean);
  out.wrap = surface->wrap;
  // Analysed with the largest side of the box in [0.5, 1), a power-of-two scaling: bit for bit the
  // same charts as in the file's units for ordinary meshes, and no overflow or underflow (nor
  // float edge lengths out of range) for coordinates of 1e-300 or 1e300. Given back in file units.
  TriangleMesh& mesh = out.clean.mesh;
  const int exponent = normalising_exponent(mesh.positions, mesh.triangles);
  scale_positions(mesh.positions, exponent);
  refine_coarse_mesh(out.clean, options.min_vertices);
  out.clean_ms = elapsed_ms(start);
  // The spectrum needs the mesh only: computed beside the signature, on a thread of its own, it
  // adds less to an analysis's latency (warm daemon, 5,000 vertices: 52-57 ms against 74-76 ms
  // one after the other). Both only read the mesh; the thread is joined before it is scaled back.
  // That thread stops with this one's deadline (core/base/watched_thread.h): the daemon's "client
  // gone" hook answers on the request's thread only.
  const TriangleMesh& analysed = mesh;
  std::optional<Error> spectrum_error;
  auto spectrum_of_mesh = [&out, &analysed, &options,
                           &spectrum_error](const AnalysisDeadline& deadline) {
    const auto spectrum_start = std::chrono::steady_clock::now();
    try {
      Result<std::vector<double>> spectrum =
          analysed_spectrum(analysed, options.spectrum, deadline);
      if (spectrum)
        out.spectrum.swap(*spectrum);
      else
        spectrum_error = spectrum.error();
    } catch (...) {  // nothing may leave the thread (std::terminate): only bad_alloc can
      spectrum_error = make_error("out_of_memory", "not enough memory for the mesh's spectrum");
    }
    out.spectrum_ms = elapsed_ms(spectrum_start);
    if (!spectrum_error) spectrum_error = deadline.reached();
    if (spectrum_error) return;
    const auto rigid_start = std::chrono::steady_clock::now();
    auto rigid = rigid_terms(analysed, options.panorama);
    if (rigid) {
      out.rigid.swap(rigid->panorama);
      out.d2 = rigid->d2;
    } else {
      spectrum_error = rigid.error();
    }
    out.rigid_ms = elapsed_ms(rigid_start);
  };
  std::optional<WatchedThread> beside;
  if (options.spectrum_beside_signature) {
    try {
      beside.emplace(options.deadline, spectrum_of_mesh);
    } catch (const std::system_error&) {
      // No thread to be had: the spectrum after the signature, on this one.
    }
  }
  out.spectrum_in_parallel = beside.has_value();
  const std::vector<HoleCap> cuts = options.holes_are_cuts && !out.wrap
                                        ? scaled_cuts(widest_cuts(out.clean.caps), exponent)
                                        : std::vector<HoleCap>{};
  auto signature =
      compute_shape_signature(mesh, out.clean.genus, options.signature, options.deadline, cuts);
  if (beside) {
    if (!signature) beside->abandon();  // the spectrum would be thrown away
    beside->wait();
  } else if (signature) {
    spectrum_of_mesh(options.deadline);
  }
  scale_positions(mesh.positions, -exponent);
  if (!signature) return signature.error();
  // The deadline's own reason first: a spectrum abandoned for it would say "cancelled" either way.
  if (spectrum_error) return options.deadline.reached().value_or(*spectrum_error);
  out.signature = std::move(*signature);
  scale_lengths(out.signature, -exponent);
  return out;
}

}  // namespace

Result<MeshAnalysis> analyse_mesh_file(const std::string& path, const AnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReadOptions read = options.read;
  read.deadline = &options.deadline;
  auto soup = read_mesh_file(path, read);
  return analyse_read(std::move(soup), elapsed_ms(start), options);
}

std::vector<HoleCap> widest_cuts(std::vector<HoleCap> caps) {
  std::stable_sort(caps.begin(), caps.end(),
                   [](const HoleCap& a, const HoleCap& b) { return a.radius > b.radius; });
  if (caps.size() > kMaxCuts) caps.resize(kMaxCuts);
  return caps;
}

AnalysisOptions part_analysis_options(AnalysisOptions options) {
  options.clean.max_hole_area_fraction = std::numeric_limits<double>::infinity();
  options.holes_are_cuts = true;
  return options;
}

Result<MeshAnalysis> analyse_mesh_bytes(std::string_view bytes, MeshFormat format,
                                        const AnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReadOptions read = options.read;
  read.deadline = &options.deadline;
  auto soup = read_mesh(bytes, format, read);
  return analyse_read(std::move(soup), elapsed_ms(start), options);
}

Result<MeshAnalysis> analyse_polygon_soup(const PolygonSoup& soup, const AnalysisOptions& options) {
  return analyse_read(PolygonSoup(soup), 0, options);
}

}  // namespace reebdex

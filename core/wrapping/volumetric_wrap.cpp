// wrap_soup: the only file that includes OpenVDB (its headers take ~16 s to compile).
#include "core/wrapping/volumetric_wrap.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <new>
#include <string>

#include "core/base/disjoint_sets.h"
#include "core/wrapping/exterior_fill.h"

namespace reebdex {
namespace {

using openvdb::FloatGrid;
using openvdb::Vec3I;
using openvdb::Vec3s;
using openvdb::Vec4I;

// OpenVDB asks its interrupter between chunks of work: the analysis deadline.
class DeadlineInterrupter : public openvdb::util::NullInterrupter {
 public:
  explicit DeadlineInterrupter(const AnalysisDeadline& deadline) : deadline_(deadline) {}
  bool wasInterrupted(int = -1) override { return deadline_.passed(); }

 private:
  const AnalysisDeadline& deadline_;
};

// The type OpenVDB's mesh-to-volume code is instantiated for. The fuzz build passes the virtual
// base, NullInterrupter&, for which libopenvdb holds that code compiled (explicit instantiation):
// instantiated here under the sanitizers it was 160 s of that build, the suite's longest file.
// The release build instantiates it for the derived type, at -O3: its wraps measured 6-10 %
// faster than with libopenvdb's code (m997.obj, 3 pairs).
#ifdef REEBDEX_WRAP_WITH_LIBRARY_INSTANCES
using WrapInterrupter = openvdb::util::NullInterrupter;
#else
using WrapInterrupter = DeadlineInterrupter;
#endif

// Triangles in a frame where the box's centre is at 0 and its diagonal is 1: floats (OpenVDB's
// positions) are precise enough there whatever the file's units, and distances are already
// fractions of the diagonal.
struct FloatSoup {
  Vec3 centre;
  double diagonal = 0;
  std::vector<Vec3s> points;
  std::vector<Vec3I> triangles;
};

FloatSoup normalised_triangles(const PolygonSoup& soup) {
  FloatSoup out;
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 low{inf, inf, inf}, high{-inf, -inf, -inf};
  for (const auto& face : soup.faces) {
    if (face.size() < 3) continue;
    for (std::int64_t v : face) {
      const Vec3& p = soup.positions[std::size_t(v)];
      low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
      high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
    }
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
      out.triangles.emplace_back(unsigned(face[0]), unsigned(face[i]), unsigned(face[i + 1]));
  }
  if (out.triangles.empty()) return out;
  out.centre = 0.5 * (low + high);
  out.diagonal = norm(high - low);
  if (!(out.diagonal > 0) || !std::isfinite(out.diagonal)) return out;
  out.points.reserve(soup.positions.size());
  for (const Vec3& p : soup.positions) {
    const Vec3 q = (p - out.centre) * (1 / out.diagonal);
    out.points.emplace_back(float(q.x), float(q.y), float(q.z));
  }
  return out;
}

// The offset surface's solid: the distance minus the offset outside, negative everywhere else
// (within the offset, and in enclosed cavities, whose walls are then never meshed).
FloatGrid::Ptr exterior_level_set(const FloatGrid& udf, float offset) {
  openvdb::CoordBBox box = udf.evalActiveVoxelBoundingBox();
  box.expand(2);  // a border of background voxels, from which the exterior is filled
  openvdb::tools::Dense<float> values(box, udf.background());
  openvdb::tools::copyToDense(udf, values);
  const openvdb::Coord dim = box.dim();
  const VoxelBox voxels{dim.x(), dim.y(), dim.z()};
  float* data = values.data();
  std::vector<char> blocked(voxels.size());
  for (std::size_t v = 0; v < voxels.size(); ++v) blocked[v] = data[v] < offset;
  const std::vector<char> outside = exterior_voxels(voxels, blocked);
  for (std::size_t v = 0; v < voxels.size(); ++v)
    data[v] = outside[v] ? data[v] - offset : -std::abs(data[v] - offset);
  FloatGrid::Ptr solid = FloatGrid::create(udf.background() - offset);
  solid->setTransform(udf.transform().copy());
  openvdb::tools::copyFromDense(values, *solid, 0.0f);
  // Blocks of one value become tiles, which fast sweeping (measure_deviation) refuses.
  solid->tree().voxelizeActiveTiles();
  return solid;
}

struct Polygons {
  std::vector<Vec3s> points;
  std::vector<Vec3I> triangles;
};

// Quads split along their shorter diagonal.
void add_quads(const std::vector<Vec4I>& quads, Polygons& out) {
  for (const Vec4I& q : quads) {
    const float ac = (out.points[q[0]] - out.points[q[2]]).lengthSqr();
    const float bd = (out.points[q[1]] - out.points[q[3]]).lengthSqr();
    if (ac <= bd) {
      out.triangles.emplace_back(q[0], q[1], q[2]);
      out.triangles.emplace_back(q[0], q[2], q[3]);
    } else {
      out.triangles.emplace_back(q[0], q[1], q[3]);
      out.triangles.emplace_back(q[1], q[2], q[3]);
    }
  }
}

double area_of(const Polygons& p, const Vec3I& t) {
  return 0.5 *
         double((p.points[t[1]] - p.points[t[0]]).cross(p.points[t[2]] - p.points[t[0]]).length());
}

double signed_volume(const Polygons& p) {
  double volume = 0;
  for (const Vec3I& t : p.triangles)
    volume += double(p.points[t[0]].dot(p.points[t[1]].cross(p.points[t[2]]))) / 6;
  return volume;
}

// Keeps the shell (vertex-connected part) of largest area; the others are pieces of the input
// too far from the rest to merge at this offset.
void keep_largest_shell(Polygons& polygons, WrappedMesh& out) {
  const int n = int(polygons.points.size());
  DisjointSets sets(n);
  for (const Vec3I& t : polygons.triangles)
    sets.unite(int(t[0]), int(t[1])), sets.unite(int(t[0]), int(t[2]));
  std::vector<double> area(n, 0);
  double total = 0;
  for (const Vec3I& t : polygons.triangles) {
    const double a = area_of(polygons, t);
    area[sets.find(int(t[0]))] += a;
    total += a;
  }
  int best = -1, shells = 0;
  for (int v = 0; v < n; ++v) {
    if (sets.find(v) != v || area[v] <= 0) continue;
    ++shells;
    if (best < 0 || area[v] > area[best]) best = v;
  }
  if (shells <= 1) return;
  out.dropped_shells = shells - 1;
  out.dropped_area_fraction = total > 0 ? 1 - area[best] / total : 0;
  std::vector<int> index(n, -1);
  Polygons kept;
  for (int v = 0; v < n; ++v)
    if (sets.find(v) == best)
      index[v] = int(kept.points.size()), kept.points.push_back(polygons.points[v]);
  for (const Vec3I& t : polygons.triangles)
    if (index[t[0]] >= 0) kept.triangles.emplace_back(index[t[0]], index[t[1]], index[t[2]]);
  polygons = std::move(kept);
}

// Sample points of the input: its triangles' corners and centroids, at most about 2^16.
std::vector<Vec3s> input_samples(const FloatSoup& soup) {
  std::vector<Vec3s> samples;
  const std::size_t stride = std::max<std::size_t>(1, soup.triangles.size() / 32768);
  for (std::size_t t = 0; t < soup.triangles.size(); t += stride) {
    const Vec3I& f = soup.triangles[t];
    samples.push_back(soup.points[f[0]]);
    samples.push_back((soup.points[f[0]] + soup.points[f[1]] + soup.points[f[2]]) / 3.0f);
  }
  return samples;
}

// Wrap to input: the input's distance field at the wrap's vertices. Input to wrap: the wrap's
// signed distance at the input's samples, by fast sweeping (the Eikonal equation solved over the
// solid's voxels from its zero crossing, libopenvdb's sdfToSdf), so that parts hidden deep inside
// the wrap get their whole distance. A distance field of the wrap's triangles (OpenVDB's
// mesh-to-volume, as for the input) cost two thirds of a realworld file's analysis in a band of
// 4 voxels, and saturated at it.
WrapDeviation measure_deviation(const FloatGrid& udf, const FloatGrid& solid, const Polygons& wrap,
                                const FloatSoup& soup) {
  WrapDeviation deviation;
  openvdb::tools::GridSampler<FloatGrid, openvdb::tools::BoxSampler> to_input(udf);
  for (const Vec3s& p : wrap.points) {
    const double d = to_input.wsSample(p);
    deviation.wrap_to_input_max = std::max(deviation.wrap_to_input_max, d);
    deviation.wrap_to_input_mean += d / double(wrap.points.size());
  }
  FloatGrid::Ptr wrap_sdf = openvdb::tools::sdfToSdf(solid, 0.0f);
  openvdb::tools::GridSampler<FloatGrid, openvdb::tools::BoxSampler> to_wrap(*wrap_sdf);
  const std::vector<Vec3s> samples = input_samples(soup);
  for (const Vec3s& p : samples) {
    const double d = std::abs(double(to_wrap.wsSample(p)));
    deviation.input_to_wrap_max = std::max(deviation.input_to_wrap_max, d);
    deviation.input_to_wrap_mean += d / double(samples.size());
  }
  return deviation;
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

Repair wrapped_repair(const WrappedMesh& w, const WrapOptions& options) {
  const WrapDeviation& d = w.deviation;
  return {"wrapped", w.mesh.vertex_count(),
          "wrapped in the outer surface at " + number(options.offset_voxels) +
              " voxel of its distance field, " + std::to_string(options.resolution) +
              " voxels across the diagonal (voxel " + number(w.voxel_size) +
              "); deviation / diagonal: wrap to input max " + number(d.wrap_to_input_max) +
              " mean " + number(d.wrap_to_input_mean) + ", input to wrap max " +
              number(d.input_to_wrap_max) + " mean " + number(d.input_to_wrap_mean) + "; " +
              std::to_string(w.mesh.vertex_count()) + " vertices"};
}

Result<WrappedMesh> run_wrap(const PolygonSoup& soup, const WrapOptions& options,
                             const AnalysisDeadline& deadline) {
  const FloatSoup input = normalised_triangles(soup);
  if (input.points.empty())
    return make_error("mesh_no_area", "no face spans a box with a positive diagonal");
  const double voxel = 1.0 / options.resolution;
  const float offset = float(options.offset_voxels * voxel);
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(voxel);
  DeadlineInterrupter deadline_interrupter(deadline);
  WrapInterrupter& interrupter = deadline_interrupter;
  FloatGrid::Ptr udf = openvdb::tools::meshToUnsignedDistanceField<FloatGrid>(
      interrupter, *xform, input.points, input.triangles, std::vector<Vec4I>{},
      float(options.offset_voxels + 1));
  if (auto stop = deadline.reached()) return *stop;
  FloatGrid::Ptr solid = exterior_level_set(*udf, offset);
  if (auto stop = deadline.reached()) return *stop;
  Polygons wrap;
  std::vector<Vec4I> quads;
  openvdb::tools::volumeToMesh(*solid, wrap.points, wrap.triangles, quads, 0.0, options.adaptivity);
  add_quads(quads, wrap);
  if (wrap.triangles.empty())
    return make_error("wrap_failed", "the distance field has no surface at the offset");
  WrappedMesh out;
  keep_largest_shell(wrap, out);
  if (signed_volume(wrap) < 0)
    for (Vec3I& t : wrap.triangles) std::swap(t[1], t[2]);
  if (auto stop = deadline.reached()) return *stop;
  out.deviation = measure_deviation(*udf, *solid, wrap, input);
  if (auto stop = deadline.reached()) return *stop;
  out.diagonal = input.diagonal;
  out.voxel_size = voxel * input.diagonal;
  out.mesh.positions.reserve(wrap.points.size());
  for (const Vec3s& p : wrap.points)
    out.mesh.positions.push_back(input.centre + Vec3{p.x(), p.y(), p.z()} * input.diagonal);
  for (const Vec3I& t : wrap.triangles)
    out.mesh.triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
  out.repairs.push_back(wrapped_repair(out, options));
  if (out.dropped_shells > 0)
    out.repairs.push_back(
        {"dropped_components", out.dropped_shells,
         "the wrap has " + std::to_string(out.dropped_shells + 1) +
             " separate shells (pieces more than " + number(2 * options.offset_voxels) +
             " voxels apart): kept the largest, dropped " + std::to_string(out.dropped_shells) +
             " with " + number(100 * out.dropped_area_fraction) + " % of its area"});
  return out;
}

}  // namespace

Result<WrappedMesh> wrap_soup(const PolygonSoup& soup, const WrapOptions& options,
                              const AnalysisDeadline& deadline) {
  try {
    // One thread, in an arena of its own: the analyses already run a mesh per core, and OpenVDB's
    // parallel loops waited for descheduled workers on a loaded machine (433 ms of wall time for
    // 40 ms of work on a 4,500-face soup).
    tbb::task_arena arena(1);
    return arena.execute([&] { return run_wrap(soup, options, deadline); });
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory to wrap the mesh");
  } catch (const std::exception& e) {
    return make_error("wrap_failed", std::string("the volumetric wrap failed: ") + e.what());
  }
}

}  // namespace reebdex

#include "core/signatures/panoramic_views.h"

#include <embree3/rtcore.h>
#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "core/signatures/principal_frame.h"

namespace reebdex {
namespace {

struct DeviceRelease {
  void operator()(RTCDevice d) const { rtcReleaseDevice(d); }
};
struct SceneRelease {
  void operator()(RTCScene s) const { rtcReleaseScene(s); }
};
using Device = std::unique_ptr<RTCDeviceTy, DeviceRelease>;
using Scene = std::unique_ptr<RTCSceneTy, SceneRelease>;

Error ray_caster_short_of_memory() {
  return make_error("out_of_memory", "not enough memory for the ray caster (Embree)");
}

// The vertices in the principal frame, in mean radii: computed once, read by the scene and by
// each cylinder's radius.
std::vector<Vec3> framed_positions(const TriangleMesh& mesh, const PrincipalFrame& frame) {
  std::vector<Vec3> out;
  out.reserve(mesh.positions.size());
  for (Vec3 p : mesh.positions) out.push_back(frame_coordinates(frame, p));
  return out;
}

// The surface in its frame as Embree's triangles. Embree reports a failure (memory, mostly) by
// null handles and buffers and its device's error, never by throwing.
Result<Scene> framed_scene(RTCDevice device, const std::vector<Vec3>& framed,
                           const std::vector<Triangle>& triangles) {
  Scene scene(rtcNewScene(device));
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (!scene || !geometry) {
    if (geometry) rtcReleaseGeometry(geometry);
    return ray_caster_short_of_memory();
  }
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), framed.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), triangles.size()));
  if (!vertices || !indices) {
    rtcReleaseGeometry(geometry);
    return ray_caster_short_of_memory();
  }
  for (std::size_t i = 0; i < framed.size(); ++i) {
    vertices[3 * i] = static_cast<float>(framed[i].x);
    vertices[3 * i + 1] = static_cast<float>(framed[i].y);
    vertices[3 * i + 2] = static_cast<float>(framed[i].z);
  }
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(triangles[i][k]);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene.get(), geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene.get());
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) return ray_caster_short_of_memory();
  return scene;
}

double component(Vec3 p, int axis) {
  return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
}

// The largest distance of a vertex from the axis, in the frame.
double outer_radius(const std::vector<Vec3>& framed, int axis) {
  double largest = 0;
  for (Vec3 q : framed) {
    const double along = component(q, axis);
    largest = std::max(largest, std::sqrt(std::max(0.0, dot(q, q) - along * along)));
  }
  return largest;
}

struct CylinderMaps {
  std::vector<double> distance, alignment;  // heights × angles, row-major
};

// One cylinder's two panoramas: at each (height, angle), the distance to the axis of the
// outermost surface point and |cos| of the angle at which the ray meets it (0 and 0 on a miss).
CylinderMaps cylinder_maps(RTCScene scene, double radius, int axis,
                           const PanoramaOptions& options) {
  const int n = options.heights * options.angles;
  CylinderMaps maps{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double start = radius * 1.001 + 1e-6;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (int h = 0; h < options.heights; ++h) {
    const double along = options.half_height * (2.0 * (h + 0.5) / options.heights - 1.0);
    for (int a = 0; a < options.angles; ++a) {
      const double phi = 2 * std::numbers::pi * a / options.angles;
      float origin[3], direction[3] = {0, 0, 0};
      origin[axis] = static_cast<float>(along);
      origin[u] = static_cast<float>(start * std::cos(phi));
      origin[v] = static_cast<float>(start * std::sin(phi));
      direction[u] = static_cast<float>(-std::cos(phi));
      direction[v] = static_cast<float>(-std::sin(phi));
      RTCRayHit hit{};
      hit.ray.org_x = origin[0], hit.ray.org_y = origin[1], hit.ray.org_z = origin[2];
      hit.ray.dir_x = direction[0], hit.ray.dir_y = direction[1], hit.ray.dir_z = direction[2];
      hit.ray.tnear = 0;
      hit.ray.tfar = static_cast<float>(start);
      hit.ray.mask = ~0u;
      hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &hit);
      if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      const int cell = h * options.angles + a;
      maps.distance[cell] = start - hit.ray.tfar;
      const double nx = hit.hit.Ng_x, ny = hit.hit.Ng_y, nz = hit.hit.Ng_z;
      const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (length > 0)
        maps.alignment[cell] =
            std::pow(std::abs(nx * direction[0] + ny * direction[1] + nz * direction[2]) / length,
                     options.alignment_power);
    }
  }
  return maps;
}

// FFTW's planner is not thread-safe; fftw_make_planner_thread_safe makes plan creation safe
// from several analyses at once (executing a plan always is).
class PanoramaTransform {
 public:
  explicit PanoramaTransform(const PanoramaOptions& options)
      : options_(options), columns_(options.angles / 2 + 1) {
    fftw_make_planner_thread_safe();
    in_ = fftw_alloc_real(options.heights * options.angles);
    out_ = fftw_alloc_complex(options.heights * columns_);
    plan_ = fftw_plan_dft_r2c_2d(options.heights, options.angles, in_, out_, FFTW_ESTIMATE);
    if (!in_ || !out_ || !plan_) {
      release();
      throw std::bad_alloc();  // rigid_terms answers it as out_of_memory
    }
  }
  ~PanoramaTransform() { release(); }
  PanoramaTransform(const PanoramaTransform&) = delete;
  PanoramaTransform& operator=(const PanoramaTransform&) = delete;

  // The low coefficients' magnitudes of one map, appended to `out`, scaled to sum 1 (a map of
  // nothing but misses stays 0).
  void append_magnitudes(const std::vector<double>& map, std::vector<float>& out) {
    std::copy(map.begin(), map.end(), in_);
    fftw_execute(plan_);
    const std::size_t first = out.size();
    double sum = 0;
    for (int l = -options_.height_frequencies; l <= options_.height_frequencies; ++l) {
      const int row = (l + options_.heights) % options_.heights;
      for (int k = 0; k <= options_.angular_frequencies; ++k) {
        const fftw_complex& c = out_[row * columns_ + k];
        const double magnitude = std::hypot(c[0], c[1]);
        out.push_back(static_cast<float>(magnitude));
        sum += magnitude;
      }
    }
    if (sum > 0)
      for (std::size_t i = first; i < out.size(); ++i) out[i] = static_cast<float>(out[i] / sum);
  }

 private:
  void release() {
    if (plan_) fftw_destroy_plan(plan_);
    fftw_free(in_);
    fftw_free(out_);
    plan_ = nullptr;
    in_ = nullptr;
    out_ = nullptr;
  }

  PanoramaOptions options_;
  int columns_;
  double* in_ = nullptr;
  fftw_complex* out_ = nullptr;
  fftw_plan plan_ = nullptr;
};

}  // namespace

std::size_t panorama_size(const PanoramaOptions& options) {
  return static_cast<std::size_t>(3 * 2 * (2 * options.height_frequencies + 1) *
                                  (options.angular_frequencies + 1));
}

Result<std::vector<float>> panoramic_descriptor(const TriangleMesh& mesh,
                                                const PanoramaOptions& options) {
  auto frame = principal_frame(mesh);
  if (!frame) return frame.error();
  Device device(rtcNewDevice("threads=1,verbose=0"));
  if (!device) return ray_caster_short_of_memory();
  const std::vector<Vec3> framed = framed_positions(mesh, *frame);
  auto scene = framed_scene(device.get(), framed, mesh.triangles);
  if (!scene) return scene.error();
  PanoramaTransform transform(options);
  std::vector<float> out;
  out.reserve(panorama_size(options));
  for (int axis = 0; axis < 3; ++axis) {
    const CylinderMaps maps =
        cylinder_maps(scene->get(), outer_radius(framed, axis), axis, options);
    transform.append_magnitudes(maps.distance, out);
    transform.append_magnitudes(maps.alignment, out);
  }
  return out;
}

}  // namespace reebdex

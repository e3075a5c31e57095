// Shapes with closed-form answers: the icosphere, the torus, the flat disk and the open cone
// (support/shapes.h says what every generator promises).
#pragma once

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// Subdivided icosahedron projected onto the sphere: 10 * 4^subdivisions + 2 vertices
// (0: 12, 3: 642, 4: 2562, 5: 10242). Vertices 0..11 are the icosahedron's.
TriangleMesh icosphere(int subdivisions, double radius = 1.0);

// Torus around the z axis: major_segments * minor_segments vertices; vertex i * minor_segments + j
// is at angle 2*pi*i/major_segments around z and 2*pi*j/minor_segments around the tube (j = 0 on
// the outer equator). Genus 1.
TriangleMesh uv_torus(int major_segments, int minor_segments, double major_radius,
                      double minor_radius);

// Open planar disk in z = 0, normal +z. Vertex 0 is the centre; ring k = 1..rings holds
// k * segments_per_ring_base vertices at radius k * radius / rings, so triangles are nearly
// equilateral for segments_per_ring_base = 6. Vertices: 1 + base * rings * (rings + 1) / 2.
// The outer ring (the last base * rings vertices) is the boundary.
TriangleMesh flat_disk(int rings, int segments_per_ring_base, double radius);

// Open lateral surface of a cone, apex at vertex 0 = (0, 0, height), base circle of the given
// radius in z = 0 left open (the boundary). Ring k = 1..rings is at slant distance k * L / rings
// from the apex (L = sqrt(radius^2 + height^2)) and holds max(3, round(k * segments / rings))
// vertices, so `segments` is the vertex count of the base circle and triangles stay roughly
// uniform. Normal points away from the axis.
TriangleMesh cone(double radius, double height, int rings, int segments);

}  // namespace reebdex::shapes

// A small closed capsule and the ways an upload of it can go wrong: a second component, duplicate
// faces, a hole small enough to cap and one far too large, a fin (an edge with three faces).
#pragma once

#include "core/mesh/mesh.h"

namespace reebdex::testing {

TriangleMesh capsule();  // shapes::limb(0, 16): 530 vertices, closed, genus 0
// The capsule and a sphere beside it: two components.
TriangleMesh two_components();
// Five of the capsule's triangles a second time.
TriangleMesh with_duplicate_faces();
// One triangle less: a small hole, capped by cleaning.
TriangleMesh with_small_hole();
// Half the triangles gone: an opening far too large to cap.
TriangleMesh cut_in_half();
// A fin: one more triangle on an existing edge, which then has three faces.
TriangleMesh with_fin();

}  // namespace reebdex::testing

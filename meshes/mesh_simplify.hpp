// A coarser level of detail of a triangle mesh for interactive drawing, by
// quadric-error edge collapse (Garland & Heckbert 1997, "Surface
// simplification using quadric error metrics"), as implemented by
// meshoptimizer's meshopt_simplify (Debian's libmeshoptimizer-dev).
//
// Collapses keep the source's vertices (a subset, with their normals and
// colours), never move a vertex, keep open borders (locked: the rims of a
// CAD mesh's holes and T-junction seams stay where they are, so no new
// cracks open) and attribute seams
// (creases: one position with several normals) in place, and stop before
// the surface would move farther than max_error_m from the source (the
// library's error is the square root of the quadric error, a distance).
// Seen from a camera where one pixel covers more than max_error_m, the
// silhouette and the shading stay within about a pixel of the full mesh's.
// The index order is then optimised for the post-transform vertex cache.
#pragma once

#include "meshes/mesh.hpp"

namespace swivel {

struct SimplifiedMesh {
  TriangleMesh mesh;
  float max_error_m = 0;       // what was allowed
  float achieved_error_m = 0;  // what the library reports for the result
  size_t source_triangles = 0;
};

// Requires max_error_m > 0 and finite (std::invalid_argument otherwise).
// `closed` is re-derived from the result (mark_closed): collapses may pinch
// a closed surface into non-manifold edges, which then draw both sides.
// `outward` is the source's (or the result's own, mark_closed).
SimplifiedMesh simplify_mesh(const TriangleMesh& m, float max_error_m);

}  // namespace swivel

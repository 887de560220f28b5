// A cover of a part's geometry by bounding spheres (issue 15; docs/collision.md,
// "Cheap lower bounds and local levers"): a mesh's triangles are grouped by
// the grid cell of their centroid, each group bounded by one sphere that
// contains all its vertices — hence, a ball being convex, all its triangles.
// Primitives get their own bounding sphere. The spheres give
//  - lower bounds of distances in nanoseconds (sphere–sphere, and exact
//    sphere–box / sphere–cylinder / sphere–sphere-obstacle distances), and
//  - local lever arms: the speed bound of a sphere's points uses the
//    sphere's own distance from the axis or point its body turns about
//    instead of the whole body's.
#pragma once

#include <array>
#include <vector>

#include "meshes/collision/collision_model.hpp"

namespace swivel {

struct CoverSphere {
  Vec3 centre = Vec3::Zero();  // in the part's frame (robot: body frame; obstacles: base frame)
  double radius = 0;
};

// Spheres covering every shape (`cell_m`: the grid of the mesh groups).
std::vector<CoverSphere> sphere_cover(const std::vector<CollisionShape>& shapes, double cell_m);

// A tree of such spheres: node 0 the root, its children the grid leaves
// grouped by a grid 3× coarser, their children the grid leaves; with
// `triangles`, a grid leaf of more than 4 mesh triangles gets a binary tree
// of them below it (split at the median centroid along the longest side,
// down to at most 4 triangles a leaf). Every node's sphere contains all
// the geometry below it: the grid levels contain the grid leaves' spheres
// (the root's is fitted to the leaves, not to the groups), a node of the
// binary trees the vertices of its triangles.
struct CoverNode {
  CoverSphere sphere;
  int first_child = 0, children = 0;  // children are nodes [first_child, first_child + children)
  // Mesh nodes from the grid leaves down: their triangles, [first_triangle, first_triangle +
  // triangles) of `triangles` below; a leaf of a primitive has none (`primitive` is its shape's index).
  int first_triangle = 0, triangles = 0, primitive = -1;
};
using Triangle3 = std::array<Vec3, 3>;
// With `triangles`, the mesh triangles (in the part's frame), leaf by leaf, and the binary trees.
std::vector<CoverNode> sphere_tree(const std::vector<CollisionShape>& shapes, double leaf_cell_m,
                                   std::vector<Triangle3>* triangles = nullptr);

// A lower bound on the distance from the ball (centre c, radius r; base
// frame) to a solid primitive obstacle `s` posed by `shape_to_base` (box,
// cylinder, sphere: the exact point–solid distance minus r; negative when
// they may overlap). Mesh obstacles are not primitives: use their cover.
double ball_primitive_distance(const Vec3& c, double r, const CollisionShape& s, const Pose& shape_to_base);

}  // namespace swivel

// Meshing a signed distance function (negative inside) with surface nets
// (Gibson 1998, "Constrained elastic surface nets"): one vertex per grid
// cell the surface crosses, projected onto the surface, with the SDF's
// gradient as its normal; one quad per grid edge the surface crosses.
// Watertight, smooth, and exact to the grid spacing.
#pragma once

#include <functional>

#include "meshes/mesh.hpp"

namespace swivel {

using Sdf = std::function<float(const Vec3f&)>;

// Meshes {p in box : sdf(p) = 0} on a grid of spacing h (the box is padded
// by 2h). Counter-clockwise outside.
TriangleMesh mesh_sdf(const Sdf& sdf, const Bounds& box, float h);

}  // namespace swivel

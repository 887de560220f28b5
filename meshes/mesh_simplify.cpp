#include "meshes/mesh_simplify.hpp"

#include <meshoptimizer.h>

#include <cmath>
#include <stdexcept>

namespace swivel {

SimplifiedMesh simplify_mesh(const TriangleMesh& m, float max_error_m) {
  if (!(max_error_m > 0) || !std::isfinite(max_error_m))
    throw std::invalid_argument("simplify_mesh: max_error_m must be a positive finite length");
  SimplifiedMesh out;
  out.max_error_m = max_error_m;
  out.source_triangles = m.triangle_count();
  if (m.empty()) {
    out.mesh = m;
    return out;
  }
  static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f must be three packed floats");
  const float* xyz = m.positions.front().data();
  const size_t nv = m.vertex_count(), ni = 3 * m.triangle_count();
  const uint32_t* src = m.triangles.front().data();

  // meshopt's error is relative to the mesh's extent.
  const float scale = meshopt_simplifyScale(xyz, nv, sizeof(Vec3f));
  std::vector<uint32_t> idx(ni);
  float rel_error = 0;
  idx.resize(meshopt_simplify(idx.data(), src, ni, xyz, nv, sizeof(Vec3f), /*target_index_count=*/0,
                              max_error_m / scale, meshopt_SimplifyLockBorder, &rel_error));  // holes' rims stay
  out.achieved_error_m = rel_error * scale;
  meshopt_optimizeVertexCache(idx.data(), idx.data(), idx.size(), nv);

  // Keep the vertices the triangles use, in first-use order.
  std::vector<uint32_t> remap(nv, UINT32_MAX);
  TriangleMesh& r = out.mesh;
  const bool colored = !m.colors.empty();
  for (uint32_t& i : idx) {
    if (remap[i] == UINT32_MAX) {
      remap[i] = static_cast<uint32_t>(r.positions.size());
      r.positions.push_back(m.positions[i]);
      r.normals.push_back(m.normals[i]);
      if (colored) r.colors.push_back(m.colors[i]);
    }
    i = remap[i];
  }
  r.triangles.resize(idx.size() / 3);
  for (size_t t = 0; t < r.triangles.size(); ++t) r.triangles[t] = {idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]};
  mark_closed(r);
  // Collapses keep each kept triangle's winding and (locked) the holes'
  // rims, but may pinch two sheets together along an edge, which
  // mark_closed then counts against the result: outward stays the source's.
  r.outward = r.outward || m.outward;
  return out;
}

}  // namespace swivel

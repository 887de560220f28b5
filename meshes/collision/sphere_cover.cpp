#include "meshes/collision/sphere_cover.hpp"

#include <cmath>
#include <algorithm>
#include <limits>
#include <map>
#include <tuple>

namespace swivel {

namespace {

struct Leaf {
  CoverSphere sphere;
  std::vector<Triangle3> triangles;  // in the part's frame
  int primitive = -1;
};

std::vector<Leaf> leaves_of(const std::vector<CollisionShape>& shapes, double cell_m) {
  std::vector<Leaf> out;
  for (size_t si = 0; si < shapes.size(); ++si) {
    const CollisionShape& s = shapes[si];
    if (s.kind != CollisionShape::Kind::Mesh || s.triangles.empty()) {
      out.push_back({{s.centre, s.bound_radius}, {}, static_cast<int>(si)});  // finish_shape(): contains the primitive
      continue;
    }
    // Group the triangles by the cell of their centroid; each group's sphere
    // is centred on its vertices' bounding box and reaches the farthest one.
    std::map<std::tuple<long, long, long>, std::vector<uint32_t>> cells;
    for (const auto& t : s.triangles) {
      const Vec3 m = (s.vertices[t[0]] + s.vertices[t[1]] + s.vertices[t[2]]) / 3.0;
      const Vec3 g = s.offset.R * m + s.offset.p;
      auto& v = cells[{std::lround(std::floor(g.x() / cell_m)), std::lround(std::floor(g.y() / cell_m)),
                       std::lround(std::floor(g.z() / cell_m))}];
      v.insert(v.end(), t.begin(), t.end());
    }
    for (const auto& [key, idx] : cells) {
      Leaf leaf;
      Eigen::AlignedBox3d box;
      for (uint32_t i : idx) box.extend(s.offset.R * s.vertices[i] + s.offset.p);
      CoverSphere& c = leaf.sphere;
      c.centre = box.center();
      for (uint32_t i : idx) c.radius = std::max(c.radius, (s.offset.R * s.vertices[i] + s.offset.p - c.centre).norm());
      c.radius += 1e-9;  // rounding of the transformed vertices
      for (size_t t = 0; t + 2 < idx.size(); t += 3)
        leaf.triangles.push_back({s.offset.R * s.vertices[idx[t]] + s.offset.p, s.offset.R * s.vertices[idx[t + 1]] + s.offset.p,
                                  s.offset.R * s.vertices[idx[t + 2]] + s.offset.p});
      out.push_back(std::move(leaf));
    }
  }
  return out;
}

}  // namespace

std::vector<CoverSphere> sphere_cover(const std::vector<CollisionShape>& shapes, double cell_m) {
  std::vector<CoverSphere> out;
  for (const Leaf& l : leaves_of(shapes, cell_m)) out.push_back(l.sphere);
  return out;
}

namespace {

// The sphere around spheres [b, e): centred on their boxes' centre.
CoverSphere enclosing(const std::vector<CoverSphere>& v, size_t b, size_t e) {
  Eigen::AlignedBox3d box;
  for (size_t i = b; i < e; ++i) box.extend(v[i].centre - Vec3::Constant(v[i].radius)), box.extend(v[i].centre + Vec3::Constant(v[i].radius));
  CoverSphere c;
  c.centre = box.center();
  for (size_t i = b; i < e; ++i) c.radius = std::max(c.radius, (v[i].centre - c.centre).norm() + v[i].radius);
  c.radius += 1e-12;
  return c;
}

// The ball around triangles [b, e): centred on their vertices' box, out to
// the farthest vertex (so it holds them all).
CoverSphere triangles_ball(const std::vector<Triangle3>& t, int b, int e) {
  Eigen::AlignedBox3d box;
  for (int i = b; i < e; ++i)
    for (const Vec3& v : t[i]) box.extend(v);
  CoverSphere c;
  c.centre = box.center();
  for (int i = b; i < e; ++i)
    for (const Vec3& v : t[i]) c.radius = std::max(c.radius, (v - c.centre).norm());
  c.radius += 1e-9;
  return c;
}

// Below each mesh leaf, a binary tree of its triangles: a node of more than
// kLeafTriangles is split at the median centroid along the longest side of
// their box, each half under a ball of its own vertices. A grid cell of a
// fine mesh holds hundreds of triangles; the branch and bound of two such
// leaves then visits the few triangle pairs near each other instead of
// all of them. Every node's ball holds all triangles below it (not
// necessarily its children's balls), which is what the bounds use.
constexpr int kLeafTriangles = 4;

void split_leaves(std::vector<CoverNode>& nodes, std::vector<Triangle3>& tris) {
  std::vector<int> todo;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    if (nodes[i].children == 0 && nodes[i].triangles > kLeafTriangles) todo.push_back(i);
  while (!todo.empty()) {
    const int n = todo.back();
    todo.pop_back();
    const int b = nodes[n].first_triangle, e = b + nodes[n].triangles;
    Eigen::AlignedBox3d box;
    for (int i = b; i < e; ++i) box.extend((tris[i][0] + tris[i][1] + tris[i][2]) / 3.0);
    int axis;
    box.sizes().maxCoeff(&axis);
    const int m = b + (e - b) / 2;
    std::nth_element(tris.begin() + b, tris.begin() + m, tris.begin() + e, [axis](const Triangle3& x, const Triangle3& y) {
      return x[0][axis] + x[1][axis] + x[2][axis] < y[0][axis] + y[1][axis] + y[2][axis];
    });
    const int first = static_cast<int>(nodes.size());
    for (const auto& [lo, hi] : {std::pair{b, m}, std::pair{m, e}}) {
      CoverNode c;
      c.sphere = triangles_ball(tris, lo, hi);
      c.first_triangle = lo;
      c.triangles = hi - lo;
      nodes.push_back(c);
      if (hi - lo > kLeafTriangles) todo.push_back(static_cast<int>(nodes.size()) - 1);
    }
    nodes[n].first_child = first;
    nodes[n].children = 2;
  }
}

}  // namespace

std::vector<CoverNode> sphere_tree(const std::vector<CollisionShape>& shapes, double leaf_cell_m, std::vector<Triangle3>* triangles) {
  const std::vector<Leaf> leaf_list = leaves_of(shapes, leaf_cell_m);
  std::vector<CoverSphere> leaves;
  for (const Leaf& l : leaf_list) leaves.push_back(l.sphere);
  std::vector<CoverNode> nodes;
  if (leaves.empty()) return nodes;
  // Group the leaves by the coarse cell of their centres.
  const double cell = 3 * leaf_cell_m;
  std::map<std::tuple<long, long, long>, std::vector<size_t>> groups;
  for (size_t i = 0; i < leaves.size(); ++i) {
    const Vec3& c = leaves[i].centre;
    groups[{std::lround(std::floor(c.x() / cell)), std::lround(std::floor(c.y() / cell)), std::lround(std::floor(c.z() / cell))}].push_back(i);
  }
  std::vector<CoverSphere> ordered;  // leaves, group by group
  std::vector<size_t> order;
  std::vector<std::pair<size_t, size_t>> ranges;
  for (const auto& [key, idx] : groups) {
    const size_t b = ordered.size();
    for (size_t i : idx) ordered.push_back(leaves[i]), order.push_back(i);
    ranges.emplace_back(b, ordered.size());
  }
  const int n_mid = static_cast<int>(ranges.size());
  nodes.resize(1 + n_mid + ordered.size());
  nodes[0].sphere = enclosing(ordered, 0, ordered.size());
  nodes[0].first_child = 1;
  nodes[0].children = n_mid;
  for (int g = 0; g < n_mid; ++g) {
    CoverNode& m = nodes[1 + g];
    m.sphere = enclosing(ordered, ranges[g].first, ranges[g].second);
    m.first_child = 1 + n_mid + static_cast<int>(ranges[g].first);
    m.children = static_cast<int>(ranges[g].second - ranges[g].first);
  }
  for (size_t i = 0; i < ordered.size(); ++i) {
    CoverNode& leaf = nodes[1 + n_mid + i];
    const Leaf& l = leaf_list[order[i]];
    leaf.sphere = ordered[i];
    leaf.primitive = l.primitive;
    if (triangles) {
      leaf.first_triangle = static_cast<int>(triangles->size());
      leaf.triangles = static_cast<int>(l.triangles.size());
      triangles->insert(triangles->end(), l.triangles.begin(), l.triangles.end());
    }
  }
  // A root or a group of one sphere is that sphere: keep the tighter one.
  for (CoverNode& n : nodes)
    if (n.children == 1) n.sphere = nodes[n.first_child].sphere;
  if (triangles) split_leaves(nodes, *triangles);
  return nodes;
}

double ball_primitive_distance(const Vec3& c, double r, const CollisionShape& s, const Pose& T) {
  const Vec3 x = T.R.transpose() * (c - T.p);  // in the shape's frame
  switch (s.kind) {
    case CollisionShape::Kind::Box:  // distance to the solid box: the outside part of |x| − half
      return (x.cwiseAbs() - 0.5 * s.size).cwiseMax(0.0).norm() - r;
    case CollisionShape::Kind::Cylinder: {
      const double radial = std::max(std::sqrt(x.x() * x.x() + x.y() * x.y()) - s.radius, 0.0);  // sqrt: std::hypot is ~10x slower here
      const double axial = std::max(std::abs(x.z()) - 0.5 * s.length, 0.0);
      return std::sqrt(radial * radial + axial * axial) - r;
    }
    case CollisionShape::Kind::Sphere:
      return x.norm() - s.radius - r;
    case CollisionShape::Kind::Mesh:
      break;
  }
  return -std::numeric_limits<double>::infinity();
}

}  // namespace swivel

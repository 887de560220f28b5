#include "meshes/collision/sphere_cover.hpp"

#include <cmath>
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

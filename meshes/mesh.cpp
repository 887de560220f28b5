#include "meshes/mesh.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

namespace swivel {

Bounds TriangleMesh::bounds() const {
  Bounds b;
  for (const auto& p : positions) b.add(p);
  return b;
}

Bounds TriangleMesh::bounds(const Eigen::Affine3f& T) const {
  Bounds b;
  for (const auto& p : positions) b.add(T * p);
  return b;
}

void TriangleMesh::append(const TriangleMesh& m, const Eigen::Affine3f& T) {
  const bool was_empty = positions.empty();
  if (!was_empty && colors.empty() != m.colors.empty())
    throw std::logic_error("mesh: append mixes coloured and uncoloured vertices (pass a colour)");
  const uint32_t base = static_cast<uint32_t>(positions.size());
  const Eigen::Matrix3f N = T.linear().inverse().transpose();
  for (size_t i = 0; i < m.positions.size(); ++i) {
    positions.push_back(T * m.positions[i]);
    normals.push_back((N * m.normals[i]).normalized());
  }
  colors.insert(colors.end(), m.colors.begin(), m.colors.end());
  for (const auto& t : m.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  // Closed (outward) pieces under a proper motion make a mesh closed (outward)
  // piece by piece, which is what culling back faces needs, even where the
  // pieces intersect or touch.
  if (!m.empty()) {
    const bool proper = T.linear().determinant() > 0;
    closed = proper && m.closed && (was_empty || closed);
    outward = proper && m.outward && (was_empty || outward);
  }
}

void TriangleMesh::append(const TriangleMesh& m, const Eigen::Affine3f& T, const Vec3f& color) {
  if (!positions.empty() && colors.empty())
    throw std::logic_error("mesh: coloured append to an uncoloured mesh");
  TriangleMesh painted = m;
  painted.paint(color);
  append(painted, T);
}

void TriangleMesh::paint(const Vec3f& color) { colors.assign(positions.size(), color); }

void TriangleMesh::check() const {
  if (normals.size() != positions.size()) throw std::logic_error("mesh: normals and positions differ in size");
  if (!colors.empty() && colors.size() != positions.size())
    throw std::logic_error("mesh: colors and positions differ in size");
  for (const auto& t : triangles)
    for (uint32_t i : t)
      if (i >= positions.size()) throw std::logic_error("mesh: triangle index out of range");
}

namespace {

struct KeyHash {
  template <size_t N>
  size_t operator()(const std::array<uint32_t, N>& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t v : k) h = (h ^ v) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

std::array<uint32_t, 3> bits(const Vec3f& p) {
  std::array<uint32_t, 3> k;
  for (int i = 0; i < 3; ++i) {
    float v = p[i] == 0.0f ? 0.0f : p[i];  // -0 and +0 weld
    std::memcpy(&k[i], &v, 4);
  }
  return k;
}

}  // namespace

TriangleMesh smooth_normals(const TriangleMesh& m, double crease_deg) {
  // Weld identical positions.
  std::unordered_map<std::array<uint32_t, 3>, uint32_t, KeyHash> index;
  std::vector<uint32_t> weld(m.positions.size());
  std::vector<Vec3f> points;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    auto [it, inserted] = index.emplace(bits(m.positions[i]), static_cast<uint32_t>(points.size()));
    if (inserted) points.push_back(m.positions[i]);
    weld[i] = it->second;
  }
  // Faces on welded points, with area-weighted normals (|n| = 2·area).
  std::vector<std::array<uint32_t, 3>> faces;
  std::vector<Vec3f> face_n, face_u;
  std::vector<uint32_t> face_src;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    const std::array<uint32_t, 3> w{weld[t[0]], weld[t[1]], weld[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    const Vec3f n = (points[w[1]] - points[w[0]]).cross(points[w[2]] - points[w[0]]);
    const float len = n.norm();
    if (!(len > 0.0f)) continue;
    faces.push_back(w);
    face_n.push_back(n);
    face_u.push_back(n / len);
    face_src.push_back(static_cast<uint32_t>(f));
  }
  // Point → faces incidence (CSR).
  std::vector<uint32_t> start(points.size() + 1, 0);
  for (const auto& f : faces)
    for (uint32_t v : f) ++start[v + 1];
  for (size_t i = 0; i < points.size(); ++i) start[i + 1] += start[i];
  std::vector<uint32_t> incident(start.back());
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (uint32_t f = 0; f < faces.size(); ++f)
    for (uint32_t v : faces[f]) incident[fill[v]++] = f;

  const float cos_crease = static_cast<float>(std::cos(crease_deg * 3.14159265358979323846 / 180.0));
  TriangleMesh out;
  const bool colored = !m.colors.empty();
  std::unordered_map<std::array<uint32_t, 7>, uint32_t, KeyHash> corner_index;
  auto corner = [&](uint32_t f, int k) -> uint32_t {
    const uint32_t v = faces[f][k];
    Vec3f n = Vec3f::Zero();
    for (uint32_t j = start[v]; j < start[v + 1]; ++j) {
      const uint32_t g = incident[j];
      if (face_u[g].dot(face_u[f]) >= cos_crease) n += face_n[g];
    }
    n.normalize();
    // Corners share a vertex when position, normal and colour agree.
    const Vec3f c = colored ? m.colors[m.triangles[face_src[f]][k]] : Vec3f(1, 1, 1);
    const auto nb = bits(n), cb = bits(c);
    const std::array<uint32_t, 7> key{v, nb[0], nb[1], nb[2], cb[0], cb[1], cb[2]};
    auto [it, inserted] = corner_index.emplace(key, static_cast<uint32_t>(out.positions.size()));
    if (inserted) {
      out.positions.push_back(points[v]);
      out.normals.push_back(n);
      if (colored) out.colors.push_back(c);
    }
    return it->second;
  };
  out.triangles.reserve(faces.size());
  for (uint32_t f = 0; f < faces.size(); ++f) out.triangles.push_back({corner(f, 0), corner(f, 1), corner(f, 2)});
  return out;
}

void mark_closed(TriangleMesh& m) {
  m.closed = m.outward = false;
  if (m.triangles.empty()) return;
  std::unordered_map<std::array<uint32_t, 3>, uint32_t, KeyHash> index;
  std::vector<uint32_t> id(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i)
    id[i] = index.emplace(bits(m.positions[i]), static_cast<uint32_t>(index.size())).first->second;
  // Directed edge (a, b) → count; a closed oriented surface has each once
  // and its reverse once.
  struct EdgeHash {
    size_t operator()(uint64_t e) const { return std::hash<uint64_t>()(e * 0x9E3779B97F4A7C15ull); }
  };
  std::unordered_map<uint64_t, int, EdgeHash> edges;
  edges.reserve(m.triangles.size() * 3);
  double volume = 0;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint64_t a = id[t[k]], b = id[t[(k + 1) % 3]];
      if (a == b) return;  // degenerate: not a clean surface
      if (++edges[(a << 32) | b] > 1) return;
    }
    volume += m.positions[t[0]].cast<double>().dot(m.positions[t[1]].cast<double>().cross(m.positions[t[2]].cast<double>()));
  }
  m.outward = volume > 0;
  for (const auto& [e, n] : edges)
    if (!edges.count((e << 32) | (e >> 32))) return;  // a hole
  m.closed = m.outward;
}

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
  if (!(c > 0.0f)) return 0.0f;
  if (c >= 1.0f) return 1.0f;
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace swivel

#include "meshes/primitives.hpp"

#include <algorithm>
#include <cmath>

namespace swivel {
namespace {

Vec3f f(const Vec3& v) { return v.cast<float>(); }

uint32_t push(TriangleMesh& m, const Vec3& p, const Vec3& n) {
  m.positions.push_back(f(p));
  m.normals.push_back(f(n.normalized()));
  return static_cast<uint32_t>(m.positions.size() - 1);
}

// Quads between consecutive rings of `count` vertices starting at a and b
// (ring b after ring a), closed around. Counter-clockwise seen from outside
// when the rings advance along +t and a ring runs counter-clockwise about t.
void stitch(TriangleMesh& m, uint32_t a, uint32_t b, int count) {
  for (int k = 0; k < count; ++k) {
    const uint32_t k1 = static_cast<uint32_t>((k + 1) % count);
    m.triangles.push_back({a + k, a + k1, b + k1});
    m.triangles.push_back({a + k, b + k1, b + k});
  }
}

// A ring of `count` points about centre c in the plane (e0, e1), radius r,
// normals radial.
uint32_t ring(TriangleMesh& m, const Vec3& c, const Vec3& e0, const Vec3& e1, double r, int count) {
  const uint32_t first = static_cast<uint32_t>(m.positions.size());
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    const Vec3 d = std::cos(a) * e0 + std::sin(a) * e1;
    push(m, c + r * d, d);
  }
  return first;
}

// A flat disc facing ±n (fan) on the ring of ring(): same points, so caps
// and sides share their edges.
void disc(TriangleMesh& m, const Vec3& c, const Vec3& e0, const Vec3& e1, double r, int count, bool flip) {
  const Vec3 n = flip ? Vec3(-e0.cross(e1)) : Vec3(e0.cross(e1));
  const uint32_t centre = push(m, c, n);
  const uint32_t first = static_cast<uint32_t>(m.positions.size());
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    push(m, c + r * (std::cos(a) * e0 + std::sin(a) * e1), n);
  }
  for (int k = 0; k < count; ++k) {
    const uint32_t a = first + k, b = first + static_cast<uint32_t>((k + 1) % count);
    m.triangles.push_back(flip ? std::array<uint32_t, 3>{centre, b, a} : std::array<uint32_t, 3>{centre, a, b});
  }
}

}  // namespace

void orthonormal_basis(const Vec3& axis, Vec3& e0, Vec3& e1) {
  const Vec3 a = axis.normalized();
  const Vec3 helper = std::abs(a.x()) < 0.6 ? Vec3::UnitX() : (std::abs(a.y()) < 0.6 ? Vec3::UnitY() : Vec3::UnitZ());
  e0 = (helper - helper.dot(a) * a).normalized();
  e1 = a.cross(e0);
}

TriangleMesh sphere(const Vec3& centre, double radius, int segments, int rings) {
  return ellipsoid(centre, radius * Mat3::Identity(), segments, rings);
}

TriangleMesh ellipsoid(const Vec3& centre, const Mat3& axes, int segments, int rings) {
  TriangleMesh m;
  // Normals: the cofactor matrix maps the unit sphere's normals to the
  // ellipsoid's (cof A = det(A) A^-T, defined for singular A too).
  Mat3 cof;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      cof(i, j) = axes(i1, j1) * axes(i2, j2) - axes(i1, j2) * axes(i2, j1);
    }
  for (int r = 0; r <= rings; ++r) {
    // Exactly the poles on the first and last rings, and the seam's two
    // columns the same points: the surface welds closed (mark_closed).
    const double th = kPi * r / rings;
    const double st = r == 0 || r == rings ? 0.0 : std::sin(th), ct = r == rings ? -1.0 : std::cos(th);
    for (int s = 0; s <= segments; ++s) {
      const double ph = 2.0 * kPi * (s % segments) / segments;
      const Vec3 u(st * std::cos(ph), st * std::sin(ph), ct);
      Vec3 n = cof * u;
      if (n.dot(axes * u) < 0) n = -n;
      if (!(n.norm() > 1e-12)) n = u;
      push(m, centre + axes * u, n);
    }
  }
  const uint32_t w = static_cast<uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = r * w + s, b = a + 1, c = a + w, d = c + 1;
      if (r != 0) m.triangles.push_back({a, c, b});
      if (r != rings - 1) m.triangles.push_back({b, c, d});
    }
  // Keep counter-clockwise outside for left-handed axes.
  if (axes.determinant() < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  m.closed = m.outward = axes.determinant() != 0;  // the poles' rings are welded by position
  return m;
}

TriangleMesh cylinder(const Vec3& a, const Vec3& b, double radius, int segments, bool caps) {
  TriangleMesh m;
  const Vec3 d = b - a;
  if (!(d.norm() > 0)) return m;
  const Vec3 t = d.normalized();
  Vec3 e0, e1;
  orthonormal_basis(t, e0, e1);
  const uint32_t r0 = ring(m, a, e0, e1, radius, segments);
  const uint32_t r1 = ring(m, b, e0, e1, radius, segments);
  stitch(m, r0, r1, segments);
  if (caps) {
    disc(m, b, e0, e1, radius, segments, false);
    disc(m, a, e0, e1, radius, segments, true);
  }
  m.closed = caps && radius > 0;
  m.outward = radius > 0;
  return m;
}

TriangleMesh cone(const Vec3& base, const Vec3& tip, double radius, int segments) {
  TriangleMesh m;
  const Vec3 d = tip - base;
  const double h = d.norm();
  if (!(h > 0)) return m;
  const Vec3 t = d / h;
  Vec3 e0, e1;
  orthonormal_basis(t, e0, e1);
  // Side normals tilt towards the apex by atan(r/h).
  const uint32_t first = static_cast<uint32_t>(m.positions.size());
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * kPi * k / segments;
    const double am = 2.0 * kPi * (k + 0.5) / segments;
    const Vec3 r = std::cos(a) * e0 + std::sin(a) * e1;
    const Vec3 rm = std::cos(am) * e0 + std::sin(am) * e1;
    push(m, base + radius * r, h * r + radius * t);
    push(m, tip, h * rm + radius * t);
  }
  for (int k = 0; k < segments; ++k) {
    const uint32_t k1 = static_cast<uint32_t>((k + 1) % segments);
    m.triangles.push_back({first + 2 * k, first + 2 * k1, first + 2 * k + 1});
  }
  disc(m, base, e0, e1, radius, segments, true);
  m.closed = m.outward = radius > 0;
  return m;
}

TriangleMesh arrow(const Vec3& from, const Vec3& to, double radius, int segments) {
  const Vec3 d = to - from;
  const double len = d.norm();
  if (!(len > 0)) return {};
  const double head = std::min(7.0 * radius, 0.4 * len);
  const Vec3 neck = to - head * d / len;
  TriangleMesh m = cylinder(from, neck, radius, segments, true);
  m.append(cone(neck, to, 2.2 * radius, segments));
  return m;
}

TriangleMesh torus_arc(const Vec3& centre, const Vec3& axis, const Vec3& zero_dir, double major_radius,
                       double minor_radius, double psi_from, double psi_to, int tube_segments, bool caps) {
  TriangleMesh m;
  const Vec3 a = axis.normalized();
  Vec3 e0 = zero_dir - zero_dir.dot(a) * a;
  if (!(e0.norm() > 1e-12)) {
    Vec3 unused;
    orthonormal_basis(a, e0, unused);
  }
  e0.normalize();
  const Vec3 e1 = a.cross(e0);
  const double span = psi_to - psi_from;
  if (!(span > 0)) return m;
  const bool closed = span >= 2.0 * kPi - 1e-12;
  const int steps = std::max(4, static_cast<int>(std::ceil(std::min(span, 2.0 * kPi) / (2.0 * kPi) * 160)));
  const int rings = closed ? steps : steps + 1;
  for (int i = 0; i < rings; ++i) {
    const double psi = psi_from + (closed ? 2.0 * kPi : span) * i / steps;
    const Vec3 radial = std::cos(psi) * e0 + std::sin(psi) * e1;
    ring(m, centre + major_radius * radial, radial, a, minor_radius, tube_segments);
  }
  for (int i = 0; i + 1 < rings; ++i) stitch(m, i * tube_segments, (i + 1) * tube_segments, tube_segments);
  if (closed) stitch(m, (rings - 1) * tube_segments, 0, tube_segments);
  // Ring (radial, a) runs counter-clockwise about the tangent −(a × radial)…
  // i.e. about −t: flip to keep the outside counter-clockwise.
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  m.closed = closed && minor_radius > 0 && major_radius > minor_radius;
  m.outward = minor_radius > 0 && major_radius > minor_radius;  // an arc: open at its ends (or capped by spheres)
  if (!closed && caps)
    for (double psi : {psi_from, psi_to}) {
      const Vec3 radial = std::cos(psi) * e0 + std::sin(psi) * e1;
      m.append(sphere(centre + major_radius * radial, minor_radius, tube_segments, tube_segments / 2));
    }
  return m;
}

TriangleMesh tube(const std::vector<Vec3>& points, double radius, int segments, bool caps) {
  TriangleMesh m;
  std::vector<Vec3> p;
  for (const auto& q : points)
    if (p.empty() || (q - p.back()).norm() > 1e-9) p.push_back(q);
  if (p.size() < 2) return m;
  const size_t n = p.size();
  // Tangents at the points: the mean of the adjacent segment directions.
  std::vector<Vec3> t(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 in = i > 0 ? (p[i] - p[i - 1]).normalized() : Vec3::Zero();
    const Vec3 out = i + 1 < n ? (p[i + 1] - p[i]).normalized() : Vec3::Zero();
    t[i] = (in + out).norm() > 1e-9 ? (in + out).normalized() : (out.norm() > 0 ? out : in);
  }
  Vec3 e0, e1;
  orthonormal_basis(t[0], e0, e1);
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) {  // parallel transport: remove the e0 component along the new tangent
      e0 = (e0 - e0.dot(t[i]) * t[i]).normalized();
      e1 = t[i].cross(e0);
    }
    ring(m, p[i], e0, e1, radius, segments);
  }
  for (size_t i = 0; i + 1 < n; ++i)
    stitch(m, static_cast<uint32_t>(i * segments), static_cast<uint32_t>((i + 1) * segments), segments);
  m.outward = radius > 0;  // open at its ends (or capped by spheres)
  if (caps) {
    m.append(sphere(p.front(), radius, segments, segments / 2));
    m.append(sphere(p.back(), radius, segments, segments / 2));
  }
  return m;
}

TriangleMesh triad(const Pose& frame, double length, double radius) {
  TriangleMesh m;
  const Vec3f colors[3] = {palette::axis_x, palette::axis_y, palette::axis_z};
  for (int k = 0; k < 3; ++k) {
    TriangleMesh a = arrow(frame.p, frame.p + length * frame.R.col(k), radius, 16);
    m.append(a, Eigen::Affine3f::Identity(), colors[k]);
  }
  return m;
}

TriangleMesh box(const Pose& pose, const Vec3& h) {
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint32_t first = static_cast<uint32_t>(m.positions.size());
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Vec3 local = Vec3::Zero();
        local[axis] = sign * h[axis];
        local[u] = su[k] * h[u];
        local[v] = sv[k] * h[v];
        push(m, pose.R * local + pose.p, pose.R * n);
      }
      if (sign > 0) {
        m.triangles.push_back({first, first + 1, first + 2});
        m.triangles.push_back({first, first + 2, first + 3});
      } else {
        m.triangles.push_back({first, first + 2, first + 1});
        m.triangles.push_back({first, first + 3, first + 2});
      }
    }
  m.closed = m.outward = h.x() > 0 && h.y() > 0 && h.z() > 0;
  return m;
}

TriangleMesh triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriangleMesh m;
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 nn = n.norm() > 0 ? n.normalized() : Vec3::UnitZ();
  push(m, a, nn);
  push(m, b, nn);
  push(m, c, nn);
  m.triangles.push_back({0, 1, 2});
  return m;
}

TriangleMesh floor_quad(double e, double z) {
  TriangleMesh m;
  for (auto [x, y] : {std::pair{-e, -e}, {e, -e}, {e, e}, {-e, e}}) push(m, Vec3(x, y, z), Vec3::UnitZ());
  m.triangles.push_back({0, 1, 2});
  m.triangles.push_back({0, 2, 3});
  return m;
}

TriangleMesh lathe(const std::vector<std::pair<double, double>>& profile, int segments) {
  TriangleMesh m;
  const size_t n = profile.size();
  if (n < 2) return m;
  auto pt = [&](size_t i) { return Eigen::Vector2d(profile[i].first, profile[i].second); };
  std::vector<Eigen::Vector2d> normal(n);
  for (size_t i = 0; i < n; ++i) {
    // A repeated point is a sharp corner: each copy takes its own side.
    const bool dup_prev = i > 0 && (pt(i) - pt(i - 1)).norm() < 1e-12;
    const bool dup_next = i + 1 < n && (pt(i + 1) - pt(i)).norm() < 1e-12;
    Eigen::Vector2d t;
    if ((i == 0 || dup_prev) && i + 1 < n)
      t = pt(i + 1) - pt(i);
    else if (i + 1 == n || dup_next)
      t = pt(i) - pt(i - 1);
    else
      t = (pt(i + 1) - pt(i)).normalized() + (pt(i) - pt(i - 1)).normalized();
    if (!(t.norm() > 1e-15)) t = Eigen::Vector2d(0, 1);
    normal[i] = Eigen::Vector2d(t.y(), -t.x()).normalized();
  }
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * kPi * k / segments;
      const Vec3 d(std::cos(a), std::sin(a), 0);
      push(m, profile[i].first * d + Vec3(0, 0, profile[i].second), normal[i].x() * d + Vec3(0, 0, normal[i].y()));
    }
  for (size_t i = 0; i + 1 < n; ++i) {
    if ((pt(i + 1) - pt(i)).norm() < 1e-12) continue;
    const uint32_t a = static_cast<uint32_t>(i * segments), b = a + segments;
    for (int k = 0; k < segments; ++k) {
      const uint32_t k1 = static_cast<uint32_t>((k + 1) % segments);
      if (profile[i].first > 0) m.triangles.push_back({a + k, a + k1, b + k1});
      if (profile[i + 1].first > 0) m.triangles.push_back({a + k, b + k1, b + k});
    }
  }
  return m;
}

}  // namespace swivel

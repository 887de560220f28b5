#include "meshes/collision/triangle_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swivel {

CoverSphere triangle_ball(const Triangle3& t) {
  const Vec3 c = (t[0] + t[1] + t[2]) / 3.0;
  return {c, std::max({(t[0] - c).norm(), (t[1] - c).norm(), (t[2] - c).norm()}) + 1e-12};
}

Vec3 closest_on_triangle(const Vec3& p, const Triangle3& t) {
  const Vec3 &a = t[0], &b = t[1], &c = t[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;  // vertex region a
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;  // vertex region b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;  // edge ab
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;  // vertex region c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;  // edge ac
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);  // edge bc
  const double denom = va + vb + vc;
  if (!(denom > 0)) {  // a degenerate (zero-area) triangle: its edges
    Vec3 best = a;
    for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const Vec3 e = v - u;
      const double l2 = e.squaredNorm();
      const Vec3 q = l2 > 0 ? Vec3(u + std::clamp((p - u).dot(e) / l2, 0.0, 1.0) * e) : u;
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    }
    return best;
  }
  return a + ab * (vb / denom) + ac * (vc / denom);  // the face
}

namespace {

// Nearest points of segments p1 + s d1 and p2 + t d2, s, t ∈ [0, 1]
// (Ericson §5.1.9); returns the squared distance, sets s.
double segment_segment(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2, double& s) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double t;
  if (a <= 0 && e <= 0) {
    s = 0;
    return r.squaredNorm();
  }
  if (a <= 0) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + d1 * s - (p2 + d2 * t)).squaredNorm();
}

}  // namespace

SegmentTriangle segment_triangle(const Vec3& p0, const Vec3& p1, const Triangle3& t) {
  // Crossing: the ends on opposite sides of the plane, the crossing point
  // inside the triangle (barycentric coordinates ≥ 0).
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double h0 = n.dot(p0 - t[0]), h1 = n.dot(p1 - t[0]);
  if (h0 * h1 <= 0 && h0 != h1) {
    const double s = h0 / (h0 - h1);
    const Vec3 x = p0 + s * (p1 - p0);
    const double n2 = n.squaredNorm();
    const double u = n.dot((t[1] - x).cross(t[2] - x)) / n2, v = n.dot((t[2] - x).cross(t[0] - x)) / n2;
    if (u >= 0 && v >= 0 && u + v <= 1) return {0.0, s};
  }
  SegmentTriangle best{(closest_on_triangle(p0, t) - p0).squaredNorm(), 0.0};
  const double e1 = (closest_on_triangle(p1, t) - p1).squaredNorm();
  if (e1 < best.distance) best = {e1, 1.0};
  for (int k = 0; k < 3; ++k) {
    double s;
    const double d = segment_segment(p0, p1, t[k], t[(k + 1) % 3], s);
    if (d < best.distance) best = {d, s};
  }
  best.distance = std::sqrt(best.distance);
  return best;
}

double gap_along(const Vec3& u, const Triangle3& a, const Triangle3& b) {
  const double a0 = u.dot(a[0]), a1 = u.dot(a[1]), a2 = u.dot(a[2]);
  const double b0 = u.dot(b[0]), b1 = u.dot(b[1]), b2 = u.dot(b[2]);
  return std::max(std::min({b0, b1, b2}) - std::max({a0, a1, a2}), std::min({a0, a1, a2}) - std::max({b0, b1, b2}));
}

double triangle_triangle_nearest(const Triangle3& a, const Triangle3& b, Vec3& pa, Vec3& pb) {
  double d = std::numeric_limits<double>::infinity();
  for (int side = 0; side < 2; ++side) {
    const Triangle3 &edges = side ? b : a, &face = side ? a : b;
    for (int e = 0; e < 3; ++e) {
      const Vec3 &p0 = edges[e], &p1 = edges[(e + 1) % 3];
      const SegmentTriangle st = segment_triangle(p0, p1, face);
      if (!(st.distance < d)) continue;
      d = st.distance;
      const Vec3 on_edge = p0 + st.s * (p1 - p0), on_face = closest_on_triangle(on_edge, face);
      pa = side ? on_face : on_edge;
      pb = side ? on_edge : on_face;
    }
  }
  return d;
}

double triangle_triangle_distance(const Triangle3& a, const Triangle3& b) {
  double d = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 3 && d > 0; ++e)
    d = std::min({d, segment_triangle(a[e], a[(e + 1) % 3], b).distance, segment_triangle(b[e], b[(e + 1) % 3], a).distance});
  return d;
}

namespace {

// The triangle and the box [−half, half] overlap along axis a.
bool overlap_along(const Vec3& a, const Triangle3& t, const Vec3& half) {
  const double p0 = a.dot(t[0]), p1 = a.dot(t[1]), p2 = a.dot(t[2]);
  const double r = half.x() * std::abs(a.x()) + half.y() * std::abs(a.y()) + half.z() * std::abs(a.z());
  return !(std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r);
}

bool triangle_meets_box(const Triangle3& t, const Vec3& half) {
  const Vec3 e[3] = {t[1] - t[0], t[2] - t[1], t[0] - t[2]};
  for (int k = 0; k < 3; ++k)
    if (!overlap_along(Vec3::Unit(k), t, half)) return false;
  if (!overlap_along(e[0].cross(e[1]), t, half)) return false;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      if (!overlap_along(Vec3::Unit(k).cross(e[j]), t, half)) return false;
  return true;
}

}  // namespace

double triangle_box_distance(const Triangle3& t, const Vec3& half) {
  if (triangle_meets_box(t, half)) return 0.0;
  double d2 = std::numeric_limits<double>::infinity();
  for (const Vec3& v : t) d2 = std::min(d2, (v.cwiseAbs() - half).cwiseMax(0.0).squaredNorm());
  Vec3 corner[8];
  for (int c = 0; c < 8; ++c) {
    corner[c] = Vec3(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z());
    d2 = std::min(d2, (closest_on_triangle(corner[c], t) - corner[c]).squaredNorm());
  }
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k) {
      const int o = c ^ (1 << k);  // the corner across edge k
      if (o < c) continue;
      for (int j = 0; j < 3; ++j) {
        double s;
        d2 = std::min(d2, segment_segment(corner[c], corner[o], t[j], t[(j + 1) % 3], s));
      }
    }
  return std::sqrt(d2);
}

CylinderDistance triangle_cylinder_distance(const Triangle3& t, double radius, double length) {
  const Vec3 bottom(0, 0, -0.5 * length), top(0, 0, 0.5 * length);
  const SegmentTriangle st = segment_triangle(bottom, top, t);
  return {st.distance - radius, st.s > 0 && st.s < 1};
}

double triangle_sphere_distance(const Triangle3& t, const Vec3& c, double r) {
  return (closest_on_triangle(c, t) - c).norm() - r;
}

}  // namespace swivel

// Exact distances from one triangle to a point, a segment, a solid sphere
// and a solid cylinder, in closed form (issue 15; docs/collision.md,
// "Mesh–primitive distances"). They replace FCL's GJK per triangle in the
// branch and bound of a link's mesh against a cylinder or sphere obstacle:
// ~0.1 µs a triangle instead of several µs, and exact to rounding.
//
// Triangle–cylinder: the solid cylinder C (axis z of its frame, centred,
// radius r, length L) lies inside the capsule of radius r around its axis
// segment s, so d(T, C) ≥ d(T, s) − r. Let (x*, s*) be a closest pair of T
// and s. When s* is inside the segment (not an end), s* is x*'s orthogonal
// projection on the axis, so the point s* + r·(x* − s*)/|x* − s*| is on C's
// side and d(T, C) ≤ |x* − s*| − r: the two bounds meet, the distance is
// exact. Then d(T, s) < r means x* lies inside C (its projection is within
// the caps, its radial distance below r): they intersect. When s* is an end
// the capsule gives a lower bound only (`exact` false).
#pragma once

#include "meshes/collision/sphere_cover.hpp"

namespace swivel {

// The point of the triangle nearest to p (Ericson, Real-Time Collision
// Detection, §5.1.5: by the Voronoi regions of its vertices and edges).
Vec3 closest_on_triangle(const Vec3& p, const Triangle3& t);

struct SegmentTriangle {
  double distance = 0;  // 0 when they cross
  double s = 0;         // the parameter in [0, 1] of a nearest point of the segment p0 + s (p1 − p0)
};
// A disjoint segment and triangle have a nearest pair with an end of the
// segment or a point of an edge of the triangle (a nearest pair of two
// interior points needs the segment parallel to the plane, and then one
// of those exists too), so the distance is the least of the two ends'
// point–triangle distances and the three segment–edge distances.
SegmentTriangle segment_triangle(const Vec3& p0, const Vec3& p1, const Triangle3& t);

// The distance from the triangle (in the cylinder's frame) to the solid
// cylinder; ≤ 0 when they intersect. `exact` is false when the capsule's
// nearest axis point is an end: the value is then a lower bound only.
struct CylinderDistance {
  double distance = 0;
  bool exact = true;
};
CylinderDistance triangle_cylinder_distance(const Triangle3& t, double radius, double length);

// The distance from the triangle to the solid sphere (centre c, radius r);
// ≤ 0 when they intersect. Exact.
double triangle_sphere_distance(const Triangle3& t, const Vec3& c, double r);

}  // namespace swivel

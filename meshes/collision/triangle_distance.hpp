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

// The ball around a triangle: its centroid, out to its farthest vertex.
CoverSphere triangle_ball(const Triangle3& t);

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

// A lower bound of the distance of two triangles: their extents along a
// unit direction u are intervals, and the gap between the intervals is a
// lower bound (any two points are at least that far apart along u).
double gap_along(const Vec3& u, const Triangle3& a, const Triangle3& b);

// The distance of two triangles (0 when they cross): a nearest pair has a
// point on an edge of one of them (two interior nearest points need
// parallel planes, and then an edge point is nearest too), and crossing
// triangles have an edge crossing the other, so it is the least of the six
// edge–triangle distances.
double triangle_triangle_distance(const Triangle3& a, const Triangle3& b);

// A nearest pair (pa on a, pb on b) of two triangles, by the same six
// edge–triangle distances; returns their distance.
double triangle_triangle_nearest(const Triangle3& a, const Triangle3& b, Vec3& pa, Vec3& pb);

// The distance from the triangle (in the box's frame: centred, axis-aligned,
// half extents `half`) to the solid box; 0 when they intersect. Two convex
// polytopes that do not meet have a nearest pair made of a vertex of one
// and a point of the other, or of two edges: the least of the 3 vertex–box
// (clamping), 8 corner–triangle and 36 edge–edge distances. Whether they
// meet is the separating-axis test (the 3 box normals, the triangle's
// normal, the 9 edge cross products; Akenine-Möller 2001).
double triangle_box_distance(const Triangle3& t, const Vec3& half);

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

// The closed-form triangle distances (meshes/collision/triangle_distance.hpp)
// against two independent routes: FCL 0.7's GJK (shapeTriangleDistance, to
// 1e-9) and dense sampling of the triangle and the segment.
#include <gtest/gtest.h>

#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>

#include <random>

#include "meshes/collision/clearance.hpp"
#include "meshes/collision/triangle_distance.hpp"

namespace swivel {
namespace {

Vec3 random_point(std::mt19937_64& rng, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return {u(rng), u(rng), u(rng)};
}

Triangle3 random_triangle(std::mt19937_64& rng, double half, double size) {
  const Vec3 c = random_point(rng, half);
  return {c + random_point(rng, size), c + random_point(rng, size), c + random_point(rng, size)};
}

// The triangle's points on a barycentric grid of n steps per edge.
std::vector<Vec3> grid(const Triangle3& t, int n) {
  std::vector<Vec3> out;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      out.push_back(t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]));
    }
  return out;
}

double longest_edge(const Triangle3& t) {
  return std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()});
}

// No sampled point is closer than closest_on_triangle's, and it lies on the
// triangle (its own distance to the sampled grid is within the grid step).
TEST(TriangleDistance, ClosestPointBeatsDenseSampling) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 400; ++k) {
    const Triangle3 t = random_triangle(rng, 0.2, 0.1);
    const Vec3 p = random_point(rng, 0.3);
    const Vec3 q = closest_on_triangle(p, t);
    const double mine = (q - p).norm();
    double sampled = 1e9, to_grid = 1e9;
    for (const Vec3& x : grid(t, 60)) sampled = std::min(sampled, (x - p).norm()), to_grid = std::min(to_grid, (x - q).norm());
    EXPECT_LE(mine, sampled + 1e-12) << k;
    EXPECT_LE(to_grid, longest_edge(t) / 60) << k;  // q is on the triangle
  }
}

// Segment–triangle: a lower bound of the sampled pairs' distances and
// within the sampling steps of them; crossing segments give 0.
TEST(TriangleDistance, SegmentTriangleMatchesDenseSampling) {
  std::mt19937_64 rng(12);
  int crossing = 0;
  for (int k = 0; k < 300; ++k) {
    const Triangle3 t = random_triangle(rng, 0.1, 0.2);
    const Vec3 p0 = random_point(rng, 0.2), p1 = random_point(rng, 0.2);
    const SegmentTriangle st = segment_triangle(p0, p1, t);
    const auto pts = grid(t, 40);
    double sampled = 1e9;
    for (int i = 0; i <= 200; ++i) {
      const Vec3 x = p0 + (i / 200.0) * (p1 - p0);
      for (const Vec3& y : pts) sampled = std::min(sampled, (x - y).norm());
    }
    const double step = longest_edge(t) / 40 + (p1 - p0).norm() / 200;
    EXPECT_LE(st.distance, sampled + 1e-12) << k;
    EXPECT_GE(st.distance, sampled - step) << k;
    // The segment point at s is that close to the triangle.
    const Vec3 x = p0 + st.s * (p1 - p0);
    EXPECT_NEAR((closest_on_triangle(x, t) - x).norm(), st.distance, 1e-9) << k;
    crossing += st.distance == 0;
  }
  EXPECT_GT(crossing, 10);
}

// Triangle–solid cylinder and sphere against FCL's GJK. Where `exact` is
// set the two agree to 1e-7 m (GJK's tolerance) and on intersecting; where
// it is not, the value is a lower bound of FCL's.
TEST(TriangleDistance, CylinderAndSphereAreFclsDistance) {
  std::mt19937_64 rng(13);
  fcl::detail::GJKSolver_indep<double> solver;
  solver.gjk_tolerance = 1e-9;
  const double radius = 0.06, length = 0.5;
  const fcl::Cylinderd cyl(radius, length);
  const fcl::Sphered sph(0.08);
  const fcl::Transform3d at = fcl::Transform3d::Identity();
  int exact = 0, bound = 0, hits = 0;
  for (int k = 0; k < 4000; ++k) {
    const Triangle3 t = random_triangle(rng, 0.35, 0.08);
    double ref = 0;
    const bool apart = solver.shapeTriangleDistance(cyl, at, t[0], t[1], t[2], &ref);
    const CylinderDistance cd = triangle_cylinder_distance(t, radius, length);
    if (cd.exact) {
      ++exact;
      EXPECT_EQ(cd.distance > 0, apart) << k << " " << cd.distance << " " << ref;
      if (apart) EXPECT_NEAR(cd.distance, ref, 1e-7) << k;
      hits += !apart;
    } else {
      ++bound;
      if (apart) EXPECT_LE(cd.distance, ref + 1e-9) << k;
    }
    double sref = 0;
    const bool sapart = solver.shapeTriangleDistance(sph, at, t[0], t[1], t[2], &sref);
    const double sd = triangle_sphere_distance(t, Vec3::Zero(), 0.08);
    EXPECT_EQ(sd > 0, sapart) << k;
    if (sapart) EXPECT_NEAR(sd, sref, 1e-7) << k;
  }
  EXPECT_GT(exact, 1000);
  EXPECT_GT(bound, 100);
  EXPECT_GT(hits, 50);
}

// Triangle–triangle against FCL's exact triangle distance (Eric Larsen's
// PQP routine, an independent route) and dense sampling of both; the gaps
// along a direction are lower bounds of it.
TEST(TriangleDistance, TriangleTriangleIsFclsAndDenseSampling) {
  std::mt19937_64 rng(14);
  int crossing = 0;
  for (int k = 0; k < 3000; ++k) {
    const Triangle3 a = random_triangle(rng, 0.1, 0.1), b = random_triangle(rng, 0.1, 0.1);
    const double d = triangle_triangle_distance(a, b);
    Vec3 pa, pb;  // the nearest pair: on a, on b, that far apart
    EXPECT_NEAR(triangle_triangle_nearest(a, b, pa, pb), d, 1e-15) << k;
    EXPECT_NEAR((pa - pb).norm(), d, 1e-12) << k;
    EXPECT_LT((closest_on_triangle(pa, a) - pa).norm(), 1e-12) << k;
    EXPECT_LT((closest_on_triangle(pb, b) - pb).norm(), 1e-12) << k;
    fcl::Vector3d P, Q;
    const double ref = fcl::detail::TriangleDistance<double>::triDistance(a[0], a[1], a[2], b[0], b[1], b[2], P, Q);
    EXPECT_NEAR(d, ref, 1e-12) << k;
    crossing += d == 0;
    if (k < 100) {
      const auto pa = grid(a, 30), pb = grid(b, 30);
      double sampled = 1e9;
      for (const Vec3& x : pa)
        for (const Vec3& y : pb) sampled = std::min(sampled, (x - y).norm());
      EXPECT_LE(d, sampled + 1e-12) << k;
      EXPECT_GE(d, sampled - (longest_edge(a) + longest_edge(b)) / 30) << k;
    }
    const Vec3 u = random_point(rng, 1).normalized();
    EXPECT_LE(gap_along(u, a, b), d + 1e-12) << k;
    const CoverSphere ball = triangle_ball(a);
    for (const Vec3& v : a) EXPECT_LE((v - ball.centre).norm(), ball.radius) << k;
  }
  EXPECT_GT(crossing, 100);
}

// A triangle against a solid cylinder (closed form on the side, GJK at the
// caps) and a solid box (closed form): against FCL's GJK for the cylinder,
// and for the box against dense sampling of the triangle (the distance
// from a point to a box is exact; FCL's GJK was seen 8 mm off here). The
// sphere is triangle_sphere_distance, tested above.
TEST(TriangleDistance, TriangleSolidIsFclsAndDenseSampling) {
  std::mt19937_64 rng(15);
  fcl::detail::GJKSolver_indep<double> solver;
  solver.gjk_tolerance = 1e-9;
  CollisionShape box, cyl;
  box.kind = CollisionShape::Kind::Box, box.size = Vec3(0.2, 0.1, 0.3);
  cyl.kind = CollisionShape::Kind::Cylinder, cyl.radius = 0.06, cyl.length = 0.5;
  const fcl::Cylinderd fcyl(cyl.radius, cyl.length);
  const fcl::Transform3d at = fcl::Transform3d::Identity();
  int box_hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Triangle3 t = random_triangle(rng, 0.3, 0.08);
    double ref = 0;
    const bool apart = solver.shapeTriangleDistance(fcyl, at, t[0], t[1], t[2], &ref);
    const double dc = triangle_solid_distance(t, cyl);
    EXPECT_EQ(dc > 0, apart) << k;
    if (apart) EXPECT_NEAR(dc, ref, 1e-7) << k;
    const double db = triangle_solid_distance(t, box);
    double sampled = 1e9;
    for (const Vec3& x : grid(t, 40)) sampled = std::min(sampled, (x.cwiseAbs() - 0.5 * box.size).cwiseMax(0.0).norm());
    EXPECT_LE(db, sampled + 1e-7) << k;
    EXPECT_GE(db, sampled - longest_edge(t) / 40 - 1e-7) << k;
    box_hits += db <= 0;
  }
  EXPECT_GT(box_hits, 50);
}

}  // namespace
}  // namespace swivel

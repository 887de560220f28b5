#include "meshes/collision/clearance.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>

#include "analysis/kinematics/kinematics.hpp"
#include "meshes/collision/triangle_distance.hpp"

namespace swivel {
namespace {

fcl::Transform3d to_fcl(const Pose& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.R;
  t.translation() = p.p;
  return t;
}

Pose pose_of(const ScenePart& part, const PartPoses& poses) {
  return part.body >= 0 ? poses.body[part.body] : Pose{};
}

// Lowest point of the shapes above the floor: a mesh's minimum height is at
// a vertex, a box's at a corner, a sphere's its radius below the centre, a
// cylinder's on the rim of its lower cap. Exact.
double floor_distance(const ScenePart& part, const Pose& T, double floor_z) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const CollisionShape& s : part.shapes) {
    const Pose W = compose(T, s.offset);
    if (s.kind == CollisionShape::Kind::Mesh) {
      const Eigen::RowVector3d rz = W.R.row(2);
      for (const Vec3& v : s.vertices) lowest = std::min(lowest, rz.dot(v) + W.p.z());
    } else if (s.kind == CollisionShape::Kind::Cylinder) {
      // The lowest point of a solid cylinder (centred, axis a = local z): the
      // lower cap's centre, L/2·|a_z| below the centre, then its rim, r·√(1 − a_z²)
      // lower along the cap's steepest downward direction. Exact.
      const double az = W.R(2, 2);
      lowest = std::min(lowest, W.p.z() - 0.5 * s.length * std::abs(az) - s.radius * std::sqrt(std::max(0.0, 1.0 - az * az)));
    } else {
      double r;
      CollisionShape local = s;
      local.offset = Pose{};
      for (const Vec3& v : hull_points(local, r)) lowest = std::min(lowest, W.R.row(2).dot(v) + W.p.z() - r);
    }
  }
  return lowest - floor_z;
}

// A part covered by mesh leaves only, against one cylinder or sphere obstacle.
bool by_cover(const ScenePart& A, const ScenePart& B) {
  if (B.body >= 0 || B.floor || B.shapes.size() != 1 || !A.meshes_only) return false;
  const CollisionShape::Kind k = B.shapes[0].kind;
  return k == CollisionShape::Kind::Cylinder || k == CollisionShape::Kind::Sphere;
}

// A robot part made of meshes against one cylinder or sphere obstacle: the
// exact distance, by branch and bound over the part's sphere cover — a node
// whose ball is farther from the solid than the best triangle so far (or
// than `prune_above`) is skipped — and the closed-form triangle distances
// of triangle_distance.hpp for the triangles left (FCL's GJK where the
// cylinder's nearest point may be on a cap). It returns as soon as a
// triangle within `stop_at` is found (0: they intersect; a collision test
// passes its padding). FCL's own mesh–shape traversal bounds its OBBRSS
// nodes by GJK and is ~100× slower near a contact. NaN when the pair is
// not of that kind.
double cover_primitive_distance(const ScenePart& A, const Pose& Ta, const ScenePart& B, double stop_at = 0.0,
                                double prune_above = std::numeric_limits<double>::infinity()) {
  if (!by_cover(A, B)) return std::nan("");
  const CollisionShape& sh = B.shapes[0];
  const bool cylinder = sh.kind == CollisionShape::Kind::Cylinder;
  // Everything in A's frame: the solid at Ta⁻¹·pose.
  const Pose rel = compose(inverse(Ta), sh.offset);
  const Eigen::Matrix3d to_solid = rel.R.transpose();
  double best = std::numeric_limits<double>::infinity();
  auto pruned = [&](double lower) { return lower >= best || lower > prune_above; };
  std::vector<std::pair<double, int>> stack{{-std::numeric_limits<double>::infinity(), 0}};
  while (!stack.empty()) {
    const auto [lb_parent, n] = stack.back();
    stack.pop_back();
    if (pruned(lb_parent)) continue;
    const CoverNode& node = A.cover[n];
    if (node.children == 0) {
      for (int t = node.first_triangle; t < node.first_triangle + node.triangles; ++t) {
        const Triangle3& tri = A.cover_triangles[t];
        const CoverSphere ball = triangle_ball(tri);  // a lower bound first
        if (pruned(ball_primitive_distance(ball.centre, ball.radius, sh, rel))) continue;
        const Triangle3 local{to_solid * (tri[0] - rel.p), to_solid * (tri[1] - rel.p), to_solid * (tri[2] - rel.p)};
        if (cylinder) {  // where a cap may be nearest, the capsule's bound before GJK
          const CylinderDistance cd = triangle_cylinder_distance(local, sh.radius, sh.length);
          if (!cd.exact && pruned(cd.distance)) continue;
        }
        const double d = triangle_solid_distance(local, sh);
        best = std::min(best, std::max(d, 0.0));
        if (best <= stop_at) return best;
      }
      continue;
    }
    // Children nearest first (pushed last).
    std::array<std::pair<double, int>, 64> kids;
    int k = 0;
    for (int c = node.first_child; c < node.first_child + node.children; ++c) {
      const double lb = ball_primitive_distance(A.cover[c].sphere.centre, A.cover[c].sphere.radius, sh, rel);
      if (pruned(lb)) continue;
      if (k == static_cast<int>(kids.size())) {  // more children than the array holds: no ordering for the rest
        stack.push_back({lb, c});
        continue;
      }
      kids[k++] = {lb, c};
    }
    std::sort(kids.begin(), kids.begin() + k, [](const auto& x, const auto& y) { return x.first > y.first; });
    for (int i = 0; i < k; ++i) stack.push_back(kids[i]);
  }
  return best;
}

// A triangle with what the cheap lower bounds of triangles_within() need.
struct BoundedTriangle {
  Triangle3 v;
  CoverSphere ball;  // its centroid, out to its farthest vertex
  Vec3 n;            // unit normal (zero for a degenerate triangle)
};

BoundedTriangle bounded(const Triangle3& t) {
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double len = n.norm();
  return {t, triangle_ball(t), len > 0 ? Vec3(n / len) : Vec3::Zero()};
}

// Two triangles are within `gap` when one of the six edge–triangle
// distances is: a nearest pair of two triangles has a point on an edge of
// one of them (two interior nearest points need parallel planes, and then
// an edge point is nearest too), and crossing triangles have an edge
// crossing the other (distance 0). The gaps along the two normals and the
// line of the centroids reject most pairs first.
bool triangles_within(const BoundedTriangle& a, const BoundedTriangle& b, double gap) {
  const Vec3 d = b.ball.centre - a.ball.centre;
  const double dn = d.norm();
  if (dn - a.ball.radius - b.ball.radius > gap) return false;
  if (dn > 0 && gap_along(d / dn, a.v, b.v) > gap) return false;
  if (gap_along(a.n, a.v, b.v) > gap || gap_along(b.n, a.v, b.v) > gap) return false;
  for (int e = 0; e < 3; ++e)
    if (segment_triangle(a.v[e], a.v[(e + 1) % 3], b.v).distance <= gap || segment_triangle(b.v[e], b.v[(e + 1) % 3], a.v).distance <= gap)
      return true;
  return false;
}

// Two robot parts made of meshes: is some pair of their triangles within
// `gap`? Depth first over the two sphere trees (b's in a's frame): node
// pairs whose balls are farther apart than gap are pruned, so are triangle
// pairs that the bounds above separate; the rest get the closed-form test.
// It stops at the first pair within gap. Meshes as surfaces, as FCL takes
// them.
bool cover_meshes_within(const ScenePart& A, const Pose& Ta, const ScenePart& B, const Pose& Tb, double gap) {
  const Pose rel = compose(inverse(Ta), Tb);  // b's frame to a's
  auto ball_b = [&](int n) { return CoverSphere{rel.R * B.cover[n].sphere.centre + rel.p, B.cover[n].sphere.radius}; };
  auto apart = [gap](const CoverSphere& x, const CoverSphere& y) { return (x.centre - y.centre).norm() - x.radius - y.radius > gap; };
  std::vector<BoundedTriangle> tb;
  std::vector<std::pair<int, int>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [na, nb] = stack.back();
    stack.pop_back();
    const CoverNode &a = A.cover[na], &b = B.cover[nb];
    const CoverSphere leaf_b = ball_b(nb);
    if (apart(a.sphere, leaf_b)) continue;
    if (a.children == 0 && b.children == 0) {
      tb.clear();
      for (int t = b.first_triangle; t < b.first_triangle + b.triangles; ++t) {
        const Triangle3& x = B.cover_triangles[t];
        const Triangle3 moved{rel.R * x[0] + rel.p, rel.R * x[1] + rel.p, rel.R * x[2] + rel.p};
        if (!apart(triangle_ball(moved), a.sphere)) tb.push_back(bounded(moved));
      }
      for (int i = a.first_triangle; i < a.first_triangle + a.triangles; ++i) {
        const BoundedTriangle ta = bounded(A.cover_triangles[i]);
        if (apart(ta.ball, leaf_b)) continue;  // farther than gap from all of b's leaf
        for (const BoundedTriangle& t : tb)
          if (triangles_within(ta, t, gap)) return true;
      }
      continue;
    }
    if (b.children == 0 || (a.children > 0 && a.sphere.radius >= b.sphere.radius)) {
      for (int c = a.first_child; c < a.first_child + a.children; ++c) stack.push_back({c, nb});
    } else {
      for (int c = b.first_child; c < b.first_child + b.children; ++c) stack.push_back({na, c});
    }
  }
  return false;
}

}  // namespace

PartPoses part_poses(const CollisionScene& scene, const Joints& q) {
  const ArmFrames a = fk(scene.robot, q);
  PartPoses p;
  for (int k = 0; k < 8; ++k) p.body[k] = a.frames[k];
  p.body[kToolBody] = compose(a.frames[7], scene.model.bodies[kToolBody].offset);
  return p;
}

namespace {

double distance(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double enough, double rel_err, bool covers) {
  const ScenePart& A = scene.parts[pair.a];
  const ScenePart& B = scene.parts[pair.b];
  const Pose Ta = pose_of(A, poses);
  if (B.floor) return floor_distance(A, Ta, *scene.env.floor_z_m);
  if (covers) {
    const double by_cover = cover_primitive_distance(A, Ta, B);
    if (!std::isnan(by_cover)) return by_cover;
  }
  const Pose Tb = pose_of(B, poses);
  double best = std::numeric_limits<double>::infinity();
  fcl::DistanceRequestd req;
  req.gjk_solver_type = fcl::GST_INDEP;
  req.distance_tolerance = 1e-9;
  if (rel_err > 0) {
    req.rel_err = rel_err;
    req.abs_err = std::numeric_limits<double>::infinity();
  }
  for (const CollisionShape& sa : A.shapes)
    for (const CollisionShape& sb : B.shapes) {
      const double centres = ((Ta.R * sa.centre + Ta.p) - (Tb.R * sb.centre + Tb.p)).norm();
      const double lower = centres - sa.bound_radius - sb.bound_radius;
      if (lower >= enough) {
        best = std::min(best, lower);
        continue;
      }
      fcl::DistanceResultd res;
      const Pose Pa = compose(Ta, sa.offset), Pb = compose(Tb, sb.offset);
      fcl::distance(sa.geometry.get(), to_fcl(Pa), sb.geometry.get(), to_fcl(Pb), req, res);
      double d = res.min_distance > 0 && rel_err > 0 ? res.min_distance / (1 + rel_err) : res.min_distance;
      // A solid obstacle held as its surface mesh: a body wholly inside it
      // touches no triangle. Then any of its points is inside.
      if (d > 0 && sb.primitive) {
        double r;
        CollisionShape local = sa;
        local.offset = Pose{};
        const auto pts = hull_points(local, r);
        if (!pts.empty() && inside_primitive(sb, Pb.R.transpose() * (Pa.R * pts.front() + Pa.p - Pb.p))) d = 0;
      }
      best = std::min(best, std::max(d, lower));
    }
  return best;
}

}  // namespace

double pair_distance(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double enough, double rel_err) {
  return distance(scene, pair, poses, enough, rel_err, true);
}

double fcl_pair_distance(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses) {
  return distance(scene, pair, poses, std::numeric_limits<double>::infinity(), 0.0, false);
}

bool pair_collides(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double gjk_tolerance) {
  const ScenePart& A = scene.parts[pair.a];
  const ScenePart& B = scene.parts[pair.b];
  const Pose Ta = pose_of(A, poses);
  fcl::CollisionRequestd req;
  req.gjk_solver_type = fcl::GST_INDEP;
  req.gjk_tolerance = gjk_tolerance;
  if (B.floor) {
    // The table as a 100 m box below floor_z (what a cell model gives a
    // sampling planner; FCL's Halfspace against a mesh visits every node of
    // its tree, ~100x slower).
    static const fcl::Boxd floor(100.0, 100.0, 100.0);
    fcl::Transform3d at = fcl::Transform3d::Identity();
    at.translation() = fcl::Vector3d(0, 0, *scene.env.floor_z_m - 50.0);
    for (const CollisionShape& sa : A.shapes) {
      fcl::CollisionResultd res;
      if (fcl::collide(sa.geometry.get(), to_fcl(compose(Ta, sa.offset)), &floor, at, req, res) > 0) return true;
    }
    return false;
  }
  const Pose Tb = pose_of(B, poses);
  for (const CollisionShape& sa : A.shapes)
    for (const CollisionShape& sb : B.shapes) {
      fcl::CollisionResultd res;
      const auto* ga = (sa.primitive ? sa.primitive : sa.geometry).get();
      const auto* gb = (sb.primitive ? sb.primitive : sb.geometry).get();
      if (fcl::collide(ga, to_fcl(compose(Ta, sa.offset)), gb, to_fcl(compose(Tb, sb.offset)), req, res) > 0) return true;
    }
  return false;
}

double triangle_solid_distance(const Triangle3& t, const CollisionShape& solid) {
  if (solid.kind == CollisionShape::Kind::Sphere) return triangle_sphere_distance(t, Vec3::Zero(), solid.radius);
  if (solid.kind == CollisionShape::Kind::Box) return triangle_box_distance(t, 0.5 * solid.size);
  const CylinderDistance cd = triangle_cylinder_distance(t, solid.radius, solid.length);
  if (cd.exact) return cd.distance;
  fcl::detail::GJKSolver_indep<double> solver;  // the nearest point may be on a cap
  solver.gjk_tolerance = 1e-9;
  double d = 0;
  const bool apart = solver.shapeTriangleDistance(fcl::Cylinderd(solid.radius, solid.length), fcl::Transform3d::Identity(), t[0], t[1], t[2], &d);
  return apart ? d : 0.0;
}

double penetration_depth(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses) {
  const ScenePart &A = scene.parts[pair.a], &B = scene.parts[pair.b];
  if (!by_cover(A, B)) return 0;
  const CollisionShape& sh = B.shapes[0];
  const Pose rel = compose(inverse(pose_of(A, poses)), sh.offset);  // the solid in A's frame
  const Eigen::Matrix3d to_solid = rel.R.transpose();
  // How far a point (in the solid's frame) is inside: its distance to the
  // boundary, ≤ 0 outside; 1-Lipschitz (a minimum of distances to planes,
  // a cylinder's side, a sphere), so a node's ball of centre depth d and
  // radius ρ holds depths within d ± ρ only, and ≥ d − ρ at its vertices.
  auto depth = [&](const Vec3& x) {
    if (sh.kind == CollisionShape::Kind::Sphere) return sh.radius - x.norm();
    return std::min(sh.radius - std::sqrt(x.x() * x.x() + x.y() * x.y()), 0.5 * sh.length - std::abs(x.z()));
  };
  // Branch and bound for the maximum: a node whose d + ρ does not beat the
  // deepest found is skipped; the deepest child is opened first.
  double deepest = 0;
  std::vector<std::pair<double, int>> stack{{std::numeric_limits<double>::infinity(), 0}};  // (d + ρ, node)
  while (!stack.empty()) {
    const auto [upper, n] = stack.back();
    stack.pop_back();
    if (!(upper > deepest)) continue;
    const CoverNode& node = A.cover[n];
    if (node.children == 0) {
      for (int t = node.first_triangle; t < node.first_triangle + node.triangles; ++t)
        for (const Vec3& v : A.cover_triangles[t]) deepest = std::max(deepest, depth(to_solid * (v - rel.p)));
      continue;
    }
    const size_t mark = stack.size();
    for (int c = node.first_child; c < node.first_child + node.children; ++c) {
      const CoverSphere& b = A.cover[c].sphere;
      const double d = depth(to_solid * (b.centre - rel.p));
      if (A.cover[c].children > 0 || A.cover[c].triangles > 0) deepest = std::max(deepest, d - b.radius);  // some vertex is inside the ball
      if (d + b.radius > deepest) stack.push_back({d + b.radius, c});
    }
    std::sort(stack.begin() + mark, stack.end());  // the largest bound last: popped first
  }
  return deepest;
}

bool distance_is_exact(const CollisionScene& scene, const CheckedPair& pair) {
  return by_cover(scene.parts[pair.a], scene.parts[pair.b]);
}

bool pair_within(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double gap) {
  const ScenePart &A = scene.parts[pair.a], &B = scene.parts[pair.b];
  if (!B.floor) {
    const double d = cover_primitive_distance(A, pose_of(A, poses), B, gap, gap);
    if (!std::isnan(d)) return d <= gap;
  }
  // Gap 0: FCL's collision test, whose oriented boxes prune overlap tests
  // tighter than the balls (~2× faster on the built-in model).
  if (!(gap > 0)) return pair_collides(scene, pair, poses);
  if (B.body >= 0 && A.meshes_only && B.meshes_only) return cover_meshes_within(A, pose_of(A, poses), B, pose_of(B, poses), gap);
  // FCL's traversal with rel_err = 1 prunes much more and still bounds the
  // true distance from below (pair_distance): most pairs end here.
  if (pair_distance(scene, pair, poses, gap, 1.0) > gap) return false;
  return pair_distance(scene, pair, poses) <= gap;
}

bool pair_touches(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses) {
  return pair_within(scene, pair, poses, scene.env.padding_m);
}

Clearance clearance(const CollisionScene& scene, const Joints& q) {
  const PartPoses poses = part_poses(scene, q);
  Clearance c;
  for (size_t i = 0; i < scene.pairs.size(); ++i) {
    const double d = pair_distance(scene, scene.pairs[i], poses, c.distance_m);
    if (d < c.distance_m) {
      c.distance_m = d;
      c.pair = static_cast<int>(i);
    }
  }
  if (c.distance_m < 0) c.distance_m = 0;  // touching or overlapping
  return c;
}

bool fcl_in_collision(const CollisionScene& scene, const Joints& q, int* pair, double gjk_tolerance) {
  const PartPoses poses = part_poses(scene, q);
  for (size_t i = 0; i < scene.pairs.size(); ++i) {
    const bool hit = scene.env.padding_m > 0 ? fcl_pair_distance(scene, scene.pairs[i], poses) <= scene.env.padding_m
                                             : pair_collides(scene, scene.pairs[i], poses, gjk_tolerance);
    if (hit) {
      if (pair) *pair = static_cast<int>(i);
      return true;
    }
  }
  return false;
}

namespace {

struct CoverTest {
  const ScenePart &a, &b;
  Pose Ta, Tb;
  double gap;
  bool b_tree;  // b's own cover (robot parts, mesh obstacles); else b's primitives or the floor
  double floor_z = 0;

  Vec3 centre(const ScenePart& p, const Pose& T, int n) const { return T.R * p.cover[n].sphere.centre + T.p; }

  // Lower bound on the distance from a's node na to b's node nb (nb < 0: to b itself).
  double lower(int na, int nb) const {
    const Vec3 ca = centre(a, Ta, na);
    const double ra = a.cover[na].sphere.radius;
    if (nb < 0) {
      if (b.floor) return ca.z() - ra - floor_z;
      double d = std::numeric_limits<double>::infinity();
      for (const CollisionShape& sh : b.shapes) d = std::min(d, ball_primitive_distance(ca, ra, sh, sh.offset));
      return d;
    }
    return (ca - centre(b, Tb, nb)).norm() - ra - b.cover[nb].sphere.radius;
  }

  mutable int budget = 48;  // node pairs visited before leaving the pair to FCL

  // Every leaf pair below (na, nb) farther apart than gap (pruned where a node pair already is).
  bool apart(int na, int nb) const {
    if (--budget < 0) return false;
    if (lower(na, nb) > gap) return true;
    const CoverNode& A = a.cover[na];
    const int kb = nb < 0 ? 0 : b.cover[nb].children;
    if (A.children == 0 && kb == 0) return false;
    if (kb == 0 || (A.children > 0 && A.sphere.radius >= b.cover[nb].sphere.radius)) {
      for (int c = A.first_child; c < A.first_child + A.children; ++c)
        if (!apart(c, nb)) return false;
      return true;
    }
    const CoverNode& B = b.cover[nb];
    for (int c = B.first_child; c < B.first_child + B.children; ++c)
      if (!apart(na, c)) return false;
    return true;
  }
};

}  // namespace

bool covers_apart(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double gap) {
  const ScenePart &A = scene.parts[pair.a], &B = scene.parts[pair.b];
  if (A.cover.empty()) return true;  // no geometry
  bool b_tree = !B.floor && !B.cover.empty();
  if (b_tree && B.body < 0) b_tree = std::any_of(B.shapes.begin(), B.shapes.end(), [](const CollisionShape& s) { return s.kind == CollisionShape::Kind::Mesh; });
  CoverTest t{A, B, pose_of(A, poses), pose_of(B, poses), gap, b_tree, B.floor ? *scene.env.floor_z_m : 0.0, 48};
  return t.apart(0, b_tree ? 0 : -1);
}

bool in_collision(const CollisionScene& scene, const Joints& q, int* pair, int* hint) {
  const PartPoses poses = part_poses(scene, q);
  const double pad = scene.env.padding_m;
  const int n = static_cast<int>(scene.pairs.size());
  const int first = hint && *hint >= 0 && *hint < n ? *hint : -1;
  for (int k = -1; k < n; ++k) {
    const int i = k < 0 ? first : k;
    if (i < 0 || (k >= 0 && i == first)) continue;
    const CheckedPair& p = scene.pairs[i];
    if (covers_apart(scene, p, poses, pad)) continue;
    const bool hit = pair_touches(scene, p, poses);
    if (hit) {
      if (pair) *pair = i;
      if (hint) *hint = i;
      return true;
    }
  }
  return false;
}

}  // namespace swivel

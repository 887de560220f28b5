#include "meshes/collision/clearance.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>

#include "analysis/kinematics/kinematics.hpp"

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
// a vertex, a box's at a corner; a sphere's and a cylinder's at most their
// radius below the centre / axis ends (a lower bound, exact for spheres).
double floor_distance(const ScenePart& part, const Pose& T, double floor_z) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const CollisionShape& s : part.shapes) {
    const Pose W = compose(T, s.offset);
    if (s.kind == CollisionShape::Kind::Mesh) {
      const Eigen::RowVector3d rz = W.R.row(2);
      for (const Vec3& v : s.vertices) lowest = std::min(lowest, rz.dot(v) + W.p.z());
    } else {
      double r;
      CollisionShape local = s;
      local.offset = Pose{};
      for (const Vec3& v : hull_points(local, r)) lowest = std::min(lowest, W.R.row(2).dot(v) + W.p.z() - r);
    }
  }
  return lowest - floor_z;
}

}  // namespace

PartPoses part_poses(const CollisionScene& scene, const Joints& q) {
  const ArmFrames a = fk(scene.robot, q);
  PartPoses p;
  for (int k = 0; k < 8; ++k) p.body[k] = a.frames[k];
  p.body[kToolBody] = compose(a.frames[7], scene.model.bodies[kToolBody].offset);
  return p;
}

double pair_distance(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double enough, double rel_err) {
  const ScenePart& A = scene.parts[pair.a];
  const ScenePart& B = scene.parts[pair.b];
  const Pose Ta = pose_of(A, poses);
  if (B.floor) return floor_distance(A, Ta, *scene.env.floor_z_m);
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

bool pair_collides(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses) {
  const ScenePart& A = scene.parts[pair.a];
  const ScenePart& B = scene.parts[pair.b];
  const Pose Ta = pose_of(A, poses);
  fcl::CollisionRequestd req;
  req.gjk_solver_type = fcl::GST_INDEP;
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

bool fcl_in_collision(const CollisionScene& scene, const Joints& q, int* pair) {
  const PartPoses poses = part_poses(scene, q);
  for (size_t i = 0; i < scene.pairs.size(); ++i) {
    const bool hit = scene.env.padding_m > 0 ? pair_distance(scene, scene.pairs[i], poses) <= scene.env.padding_m
                                             : pair_collides(scene, scene.pairs[i], poses);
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

  // Every leaf pair below (na, nb) farther apart than gap (pruned where a node pair already is).
  bool apart(int na, int nb) const {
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
  CoverTest t{A, B, pose_of(A, poses), pose_of(B, poses), gap, b_tree, B.floor ? *scene.env.floor_z_m : 0.0};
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
    const bool hit = pad > 0 ? pair_distance(scene, p, poses) <= pad : pair_collides(scene, p, poses);
    if (hit) {
      if (pair) *pair = i;
      if (hint) *hint = i;
      return true;
    }
  }
  return false;
}

}  // namespace swivel

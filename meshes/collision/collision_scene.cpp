#include "meshes/collision/collision_scene.hpp"

#include <algorithm>

#include "analysis/kinematics/kinematics.hpp"
#include "meshes/collision/clearance.hpp"

namespace swivel {

CollisionScene make_scene(const Robot& robot, CollisionModel model, Environment env, double cover_cell_m) {
  CollisionScene s;
  s.robot = robot;
  s.model = std::move(model);
  s.env = std::move(env);
  for (int k = 0; k < 9; ++k) {
    ScenePart p;
    p.name = s.model.bodies[k].name;
    p.body = k;
    p.shapes = s.model.bodies[k].shapes;
    s.parts.push_back(std::move(p));
  }
  if (s.env.floor_z_m) {
    ScenePart f;
    f.name = "floor";
    f.floor = true;
    s.floor_part = static_cast<int>(s.parts.size());
    s.parts.push_back(std::move(f));
  }
  for (const Obstacle& o : s.env.obstacles) {
    ScenePart p;
    p.name = o.name;
    CollisionShape sh;
    sh.offset = o.pose;
    switch (o.shape) {
      case Obstacle::Shape::Box:
        sh.kind = CollisionShape::Kind::Box;
        sh.size = o.size_m;
        break;
      case Obstacle::Shape::Cylinder:
        sh.kind = CollisionShape::Kind::Cylinder;
        sh.radius = o.radius_m;
        sh.length = o.length_m;
        break;
      case Obstacle::Shape::Sphere:
        sh.kind = CollisionShape::Kind::Sphere;
        sh.radius = o.radius_m;
        break;
      case Obstacle::Shape::Mesh:
        sh.kind = CollisionShape::Kind::Mesh;
        for (const auto& v : o.mesh->positions) sh.vertices.push_back(v.cast<double>());
        sh.triangles = o.mesh->triangles;
        break;
    }
    finish_shape(sh, true);
    p.shapes.push_back(std::move(sh));
    s.parts.push_back(std::move(p));
  }

  for (ScenePart& p : s.parts) {
    p.cover = sphere_tree(p.shapes, cover_cell_m, &p.cover_triangles);
    p.meshes_only = !p.cover.empty() &&
                    std::none_of(p.cover.begin(), p.cover.end(), [](const CoverNode& n) { return n.children == 0 && n.primitive >= 0; });
  }
  // Lever arms (in each body's frame, from the zero pose: joint c's axis and
  // origin are fixed in body c's frame).
  {
    const ArmFrames a0 = fk(robot, Joints::Zero());
    for (int k = 1; k < 9; ++k) {
      const int c = k == kToolBody ? 7 : k;
      const Pose Fc = compose(a0.frames[c], s.model.bodies[k].offset);
      const Vec3 o = Fc.R.transpose() * (a0.frames[c - 1].p - Fc.p);
      const Vec3 z = Fc.R.transpose() * a0.frames[c - 1].R.col(2);
      const Vec3 centre = Fc.R.transpose() * (a0.frames[c].p - Fc.p);  // S (c = 1, 2), W (c = 5, 6): frame c's origin
      // S (frame 1's origin) is fixed in the frames of bodies 0..3, W (frame
      // 5's) in those of 5..7: joints 1..3 turn about axes through S, 5..7
      // about axes through W.
      const Vec3 S = Fc.R.transpose() * (a0.frames[1].p - Fc.p), W = Fc.R.transpose() * (a0.frames[5].p - Fc.p);
      ScenePart& part = s.parts[k];
      for (const CoverNode& node : part.cover) {
        const CoverSphere& sp = node.sphere;
        Vec3 d = sp.centre - o;
        d -= z * z.dot(d);
        part.axis_lever.push_back(d.norm() + sp.radius);
        part.s_lever.push_back((sp.centre - S).norm() + sp.radius);
        part.w_lever.push_back((sp.centre - W).norm() + sp.radius);
      }
      for (const CollisionShape& sh : s.model.bodies[k].shapes) {
        double r;
        for (const Vec3& x : hull_points(sh, r)) {
          Vec3 d = x - o;
          s.joint_origin_lever[k] = std::max(s.joint_origin_lever[k], d.norm() + r);
          d -= z * z.dot(d);
          s.axis_lever[k] = std::max(s.axis_lever[k], d.norm() + r);
          s.centre_lever[k] = std::max(s.centre_lever[k], (x - centre).norm() + r);
        }
      }
    }
  }
  // Link pairs: not adjacent, not touching at q = 0, not allowed.
  const PartPoses zero = part_poses(s, Joints::Zero());
  if (s.env.self_collision) {
    for (int a = 0; a < 9; ++a)
      for (int b = a + 1; b < 9; ++b) {
        if (s.parts[a].shapes.empty() || s.parts[b].shapes.empty()) continue;
        const bool adjacent = b == a + 1;  // 0-1 … 6-7, and 7-tool (index 8)
        if (adjacent) {
          s.excluded.push_back({a, b, "adjacent"});
          continue;
        }
        if (s.env.allowed(s.parts[a].name, s.parts[b].name)) {
          s.excluded.push_back({a, b, "allowed_contacts"});
          continue;
        }
        // FCL's distance of a primitive overlapping a mesh is a tiny positive
        // number (GJK per triangle stops at ~1e-322), not ≤ 0: its collision
        // test decides contact, the distance only the padding.
        if (pair_collides(s, {a, b}, zero) || pair_distance(s, {a, b}, zero) <= s.env.padding_m) {
          s.excluded.push_back({a, b, "touching at q = 0"});
          continue;
        }
        s.pairs.push_back({a, b});
      }
  }
  // Environment: links 1..7 and the tool, never link 0.
  for (int e = 9; e < static_cast<int>(s.parts.size()); ++e)
    for (int a = 1; a < 9; ++a) {
      if (s.parts[a].shapes.empty()) continue;
      if (s.env.allowed(s.parts[a].name, s.parts[e].name)) {
        s.excluded.push_back({a, e, "allowed_contacts"});
        continue;
      }
      s.pairs.push_back({a, e});
    }
  return s;
}

}  // namespace swivel

#include "render/scene/environment_overlay.hpp"

#include <algorithm>

#include "meshes/primitives.hpp"

namespace swivel {

EnvironmentOverlay environment_overlay(const Environment& env) {
  EnvironmentOverlay e;
  e.floor_z_m = env.floor_z_m;
  for (const Obstacle& o : env.obstacles) {
    TriangleMesh m;
    switch (o.shape) {
      case Obstacle::Shape::Box: m = box(Pose{}, 0.5 * o.size_m); break;
      case Obstacle::Shape::Cylinder:
        m = cylinder(Vec3(0, 0, -0.5 * o.length_m), Vec3(0, 0, 0.5 * o.length_m), o.radius_m, 48, true);
        break;
      case Obstacle::Shape::Sphere: m = sphere(Vec3::Zero(), o.radius_m, 48, 24); break;
      case Obstacle::Shape::Mesh: break;
    }
    MeshPtr mesh = o.shape == Obstacle::Shape::Mesh ? o.mesh : std::make_shared<const TriangleMesh>(std::move(m));
    if (mesh && !mesh->empty()) e.obstacles.push_back({o.name, mesh, o.pose});
  }
  return e;
}

std::vector<std::string> colliding_obstacles(const CollisionScene& scene, const Joints& q) {
  std::vector<std::string> out;
  const PartPoses poses = part_poses(scene, q);
  const double padding = scene.env.padding_m;
  for (const CheckedPair& p : scene.pairs) {
    const int env_part = scene.parts[p.b].body < 0 ? p.b : scene.parts[p.a].body < 0 ? p.a : -1;
    if (env_part < 0) continue;
    const std::string& name = scene.name(env_part);
    if (std::find(out.begin(), out.end(), name) != out.end()) continue;
    const bool hit = padding > 0 ? pair_distance(scene, p, poses) <= padding : pair_collides(scene, p, poses);
    if (hit) out.push_back(name);
  }
  return out;
}

IntervalSet collided_psi(const CollisionArcs& arcs) {
  // Closed sets: where a free arc ends at a joint limit the difference keeps
  // the single point; only arcs of some width are blocked.
  IntervalSet out;
  for (const Interval& i : normalized(intersect(normalized(arcs.limits), complement(normalized(arcs.free)))))
    if (i.width() > 1e-9) out.push_back(i);
  return out;
}

std::vector<std::vector<BlockedArc>> mark_arc_collisions(std::vector<ArcBand>& bands, const CollisionScene& scene,
                                                         const SwivelForms& forms) {
  std::vector<std::vector<BlockedArc>> blocked;
  for (ArcBand& band : bands) {
    const CollisionArcs c = configuration_free_arcs(scene, forms, band.feasible, band.gc);
    band.collided = collided_psi(c);
    blocked.push_back(c.collisions);
  }
  return blocked;
}

void mark_path_collisions(PathArcsOverlay& arcs, const CollisionScene& scene, const std::vector<Pose>& poses,
                          PsiReference ref) {
  for (PathCircle& pc : arcs.circles) {
    if (pc.point < 0 || pc.point >= static_cast<int>(poses.size())) continue;
    const SwivelForms forms = swivel_forms(scene.robot, poses[pc.point], ref);
    if (forms.reach != Reach::Ok) continue;
    pc.collided = collided_psi(configuration_free_arcs(scene, forms, pc.feasible, pc.gc));
  }
}

}  // namespace swivel

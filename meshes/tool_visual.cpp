#include "meshes/tool_visual.hpp"

#include "meshes/mesh_import.hpp"
#include "meshes/primitives.hpp"

namespace swivel {

void add_tool_visual(RobotVisual& visual, const Robot& robot) {
  for (const ShapeSpec& s : robot.tool_shapes) {
    TriangleMesh m;
    switch (s.kind) {
      case ShapeSpec::Kind::Box: m = box(Pose{}, 0.5 * s.size_m); break;
      case ShapeSpec::Kind::Cylinder:  // along local z, centred (as the collision shape)
        m = cylinder(Vec3(0, 0, -0.5 * s.length_m), Vec3(0, 0, 0.5 * s.length_m), s.radius_m, 48, true);
        break;
      case ShapeSpec::Kind::Sphere: m = sphere(Vec3::Zero(), s.radius_m, 48, 24); break;
      case ShapeSpec::Kind::Mesh:
        m = import_shape_mesh(s);
        break;
    }
    if (s.kind != ShapeSpec::Kind::Mesh) mark_closed(m);
    VisualPart p;
    p.body = 7;
    p.offset = s.pose;
    p.mesh = std::make_shared<const TriangleMesh>(std::move(m));
    p.material.color = palette::kuka_grey;
    p.material.specular = 0.35f;
    p.material.shininess = 60.0f;
    p.name = "tool";
    p.bounds = p.mesh->bounds();
    visual.parts.push_back(std::move(p));
  }
}

}  // namespace swivel

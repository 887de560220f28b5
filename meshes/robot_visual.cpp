#include "meshes/robot_visual.hpp"
#include "meshes/tool_visual.hpp"

#include <map>
#include <random>

#include "analysis/core/input_error.hpp"
#include "meshes/mesh_import.hpp"
#include "meshes/primitives.hpp"

namespace swivel {
namespace {

double pose_error(const Pose& a, const Pose& b) {
  return std::max((a.p - b.p).cwiseAbs().maxCoeff(), (a.R - b.R).cwiseAbs().maxCoeff());
}

MeshPtr closed_mesh(TriangleMesh m) {
  mark_closed(m);
  return std::make_shared<const TriangleMesh>(std::move(m));
}

}  // namespace

size_t RobotVisual::triangle_count() const {
  size_t n = 0;
  for (const auto& p : parts) n += p.mesh->triangle_count();
  return n;
}

double urdf_chain_mismatch(const UrdfModel& urdf, const RobotVisual& visual, const Robot& robot, const Joints& q) {
  const ArmFrames a = fk(robot, q);
  double worst = 0;
  for (const auto& l : visual.links) {
    const int i = urdf.link_index(l.name);
    if (i < 0) continue;
    worst = std::max(worst, pose_error(compose(a.frames[l.body], l.offset), urdf.link_pose(i, q)));
  }
  return worst;
}

RobotVisual load_urdf_visual(const std::string& urdf_path, const Robot& robot, const UrdfVisualOptions& options) {
  const UrdfModel urdf = read_urdf(urdf_path, options.urdf);
  RobotVisual out;
  out.source = urdf_path;
  int max_depth = 0;
  for (int d : urdf.depth) max_depth = std::max(max_depth, d);
  if (max_depth < 7)
    throw InputError(urdf_path + ":1: joint: the URDF has " + std::to_string(max_depth) +
                     " revolute joints in a row; swivel draws 7-joint SRS arms");

  // Link offsets on their bodies from the zero pose: frames_k(0)⁻¹ · T_link(0).
  const Joints zero = Joints::Zero();
  const ArmFrames a0 = fk(robot, zero);
  for (size_t i = 0; i < urdf.links.size(); ++i) {
    VisualLink l;
    l.name = urdf.links[i].name;
    l.body = std::min(urdf.depth[i], 7);
    l.offset = compose(inverse(a0.frames[l.body]), urdf.link_pose(static_cast<int>(i), zero));
    out.links.push_back(l);
  }

  // The chain check: the same link poses as fk() for a few q.
  std::mt19937_64 rng(20240605);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int trial = 0; trial < 4; ++trial) {
    Joints q;
    for (int k = 0; k < 7; ++k) q[k] = u(rng);
    const ArmFrames a = fk(robot, q);
    for (size_t i = 0; i < urdf.links.size(); ++i) {
      const VisualLink& l = out.links[i];
      const double err = pose_error(compose(a.frames[l.body], l.offset), urdf.link_pose(static_cast<int>(i), q));
      if (err > options.chain_tolerance) {
        // Name the first moving joint above this link: where the chains part.
        int j = urdf.parent_joint[i], line = urdf.links[i].line;
        std::string joint = "?";
        while (j >= 0) {
          joint = urdf.joints[j].name;
          line = urdf.joints[j].line;
          if (urdf.joints[j].moving()) break;
          j = urdf.parent_joint[urdf.link_index(urdf.joints[j].parent)];
        }
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3g", err);
        throw InputError(urdf_path + ":" + std::to_string(line) + ": joint " + joint + ": the URDF chain does not match robot " +
                         robot.name + "'s kinematics (link " + urdf.links[i].name + " off by " + buf +
                         "; is --robot right for this URDF?)");
      }
    }
  }

  std::map<std::pair<std::string, std::array<double, 3>>, std::pair<MeshPtr, std::optional<Vec3f>>> cache;
  for (size_t i = 0; i < urdf.links.size(); ++i) {
    for (const UrdfVisual& v : urdf.links[i].visuals) {
      VisualPart part;
      part.body = out.links[i].body;
      part.offset = compose(out.links[i].offset, v.origin);
      part.name = urdf.links[i].name;
      std::optional<Vec3f> file_color;
      switch (v.shape) {
        case UrdfVisual::Shape::Mesh: {
          const auto key = std::make_pair(v.mesh_file, std::array<double, 3>{v.scale.x(), v.scale.y(), v.scale.z()});
          auto it = cache.find(key);
          if (it == cache.end()) {
            try {
              ImportedMesh im = import_mesh(v.mesh_file, v.scale.cast<float>(), options.crease_deg);
              it = cache.emplace(key, std::make_pair(std::make_shared<const TriangleMesh>(std::move(im.mesh)), im.diffuse))
                       .first;
            } catch (const std::runtime_error& e) {
              if (dynamic_cast<const InputError*>(&e)) throw;
              throw InputError(urdf_path + ":" + std::to_string(v.line) + ": filename: cannot read mesh '" + v.mesh_file +
                               "' (" + e.what() + ")");
            }
          }
          part.mesh = it->second.first;
          file_color = it->second.second;
          break;
        }
        case UrdfVisual::Shape::Box:
          part.mesh = closed_mesh(box(Pose{}, 0.5 * v.size));
          break;
        case UrdfVisual::Shape::Cylinder:  // URDF cylinders lie along z, centred
          part.mesh = closed_mesh(cylinder(Vec3(0, 0, -0.5 * v.length), Vec3(0, 0, 0.5 * v.length), v.radius, 48, true));
          break;
        case UrdfVisual::Shape::Sphere:
          part.mesh = closed_mesh(sphere(Vec3::Zero(), v.radius, 48, 24));
          break;
      }
      part.material.color = v.color ? *v.color : (file_color ? *file_color : palette::kuka_grey);
      part.material.opacity = v.opacity;
      part.bounds = part.mesh->bounds();
      part.material.specular = 0.35f;
      part.material.shininess = 60.0f;
      out.parts.push_back(std::move(part));
    }
  }
  add_tool_visual(out, robot);  // the robot file's tool shapes, if any (meshes/tool_visual.hpp)
  return out;
}

}  // namespace swivel

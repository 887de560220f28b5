#include "meshes/collision/collision_model.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <map>
#include <random>

#include "analysis/core/input_error.hpp"
#include "analysis/core/one_line.hpp"
#include "analysis/kinematics/kinematics.hpp"
#include "meshes/builtin_iiwa.hpp"
#include "meshes/mesh_import.hpp"
#include "meshes/robot_visual.hpp"

namespace swivel {

size_t CollisionModel::triangle_count() const {
  size_t n = 0;
  for (const auto& b : bodies)
    for (const auto& s : b.shapes) n += s.triangles.size();
  return n;
}

std::vector<Vec3> hull_points(const CollisionShape& s, double& support_radius) {
  std::vector<Vec3> pts;
  support_radius = 0;
  auto put = [&](const Vec3& local) { pts.push_back(s.offset.R * local + s.offset.p); };
  switch (s.kind) {
    case CollisionShape::Kind::Mesh:
      pts.reserve(s.vertices.size());
      for (const auto& v : s.vertices) put(v);
      break;
    case CollisionShape::Kind::Box:
      for (int k = 0; k < 8; ++k)
        put(0.5 * Vec3((k & 1) ? s.size.x() : -s.size.x(), (k & 2) ? s.size.y() : -s.size.y(), (k & 4) ? s.size.z() : -s.size.z()));
      break;
    case CollisionShape::Kind::Cylinder:  // the axis segment, widened by the radius (contains the cylinder)
      put(Vec3(0, 0, -0.5 * s.length));
      put(Vec3(0, 0, 0.5 * s.length));
      support_radius = s.radius;
      break;
    case CollisionShape::Kind::Sphere:
      put(Vec3::Zero());
      support_radius = s.radius;
      break;
  }
  return pts;
}

void finish_plain_shape(CollisionShape& s);

namespace {

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh(const std::vector<Vec3>& vertices, const std::vector<std::array<uint32_t, 3>>& tris) {
  auto m = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> v(vertices.begin(), vertices.end());
  std::vector<fcl::Triangle> t;
  t.reserve(tris.size());
  for (const auto& tri : tris) t.emplace_back(tri[0], tri[1], tri[2]);
  m->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  m->addSubModel(v, t);
  m->endModel();
  return m;
}

// A prism over `n` points of the circle of radius r / cos(π/n): its sides
// touch the cylinder, so it contains it.
void prism(double r, double length, int n, std::vector<Vec3>& v, std::vector<std::array<uint32_t, 3>>& t) {
  const double R = r / std::cos(kPi / n);
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < n; ++k) {
      const double a = 2 * kPi * k / n;
      v.emplace_back(R * std::cos(a), R * std::sin(a), side ? 0.5 * length : -0.5 * length);
    }
  v.emplace_back(0, 0, -0.5 * length);
  v.emplace_back(0, 0, 0.5 * length);
  const uint32_t bc = 2 * n, tc = 2 * n + 1;
  for (uint32_t k = 0; k < uint32_t(n); ++k) {
    const uint32_t k1 = (k + 1) % n;
    t.push_back({k, k1, n + k1});
    t.push_back({k, n + k1, n + k});
    t.push_back({bc, k1, k});
    t.push_back({tc, n + k, n + k1});
  }
}

}  // namespace

bool inside_primitive(const CollisionShape& s, const Vec3& x) {
  if (s.kind == CollisionShape::Kind::Box) return (x.cwiseAbs() - 0.5 * s.size).maxCoeff() <= 0;
  if (s.kind == CollisionShape::Kind::Cylinder) return std::hypot(x.x(), x.y()) <= s.radius && std::abs(x.z()) <= 0.5 * s.length;
  return false;
}

void finish_shape(CollisionShape& s, bool mesh_primitives) {
  // Cylinders stay FCL primitives: a containing prism would be exact only to
  // its excess radius, and a near-tangential graze turns micrometres into
  // ~1e-3 rad of ψ (the dense sampling test found one).
  if (mesh_primitives && s.kind == CollisionShape::Kind::Box) {
    std::vector<Vec3> v;
    std::vector<std::array<uint32_t, 3>> t;
    if (s.kind == CollisionShape::Kind::Box) {
      for (int k = 0; k < 8; ++k)
        v.emplace_back(0.5 * ((k & 1) ? s.size.x() : -s.size.x()), 0.5 * ((k & 2) ? s.size.y() : -s.size.y()),
                       0.5 * ((k & 4) ? s.size.z() : -s.size.z()));
      t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
      s.primitive = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    } else {
      prism(s.radius, s.length, 256, v, t);
      s.primitive = std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    }
    s.primitive->computeLocalAABB();
    s.geometry = bvh(v, t);
    s.geometry->computeLocalAABB();
  } else {
    finish_plain_shape(s);
    return;
  }
  double r0;
  const auto pts = hull_points(s, r0);
  Eigen::AlignedBox3d box;
  for (const auto& p : pts) box.extend(p);
  s.centre = box.center();
  double r = 0;
  for (const auto& p : pts) r = std::max(r, (p - s.centre).norm());
  s.bound_radius = r + r0 + (s.kind == CollisionShape::Kind::Cylinder ? 1e-4 * s.radius : 0.0);
}

void finish_plain_shape(CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::Mesh: {
      auto m = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Vector3d> v(s.vertices.begin(), s.vertices.end());
      std::vector<fcl::Triangle> t;
      t.reserve(s.triangles.size());
      for (const auto& tri : s.triangles) t.emplace_back(tri[0], tri[1], tri[2]);
      m->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
      m->addSubModel(v, t);
      m->endModel();
      m->computeLocalAABB();
      s.geometry = m;
      break;
    }
    case CollisionShape::Kind::Box:
      s.geometry = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
      break;
    case CollisionShape::Kind::Cylinder:
      s.geometry = std::make_shared<fcl::Cylinderd>(s.radius, s.length);
      break;
    case CollisionShape::Kind::Sphere:
      s.geometry = std::make_shared<fcl::Sphered>(s.radius);
      break;
  }
  s.geometry->computeLocalAABB();
  // Bounding sphere: centre of the hull points' box, radius to the farthest.
  double r0;
  const auto pts = hull_points(s, r0);
  Eigen::AlignedBox3d box;
  for (const auto& p : pts) box.extend(p);
  s.centre = box.center();
  double r = 0;
  for (const auto& p : pts) r = std::max(r, (p - s.centre).norm());
  s.bound_radius = r + r0;
}

void set_tool(CollisionModel& model, CollisionShape shape) {
  CollisionBody& t = model.bodies[kToolBody];
  t.name = "tool";
  t.body = 7;
  finish_shape(shape);
  t.shapes.push_back(std::move(shape));
}

namespace {

void name_bodies(CollisionModel& m) {
  for (int k = 0; k < 8; ++k) {
    m.bodies[k].name = "link_" + std::to_string(k);
    m.bodies[k].body = k;
  }
  m.bodies[kToolBody].name = "tool";
  m.bodies[kToolBody].body = 7;
}

// Appends mesh `m` (coordinates: frame F) to the body's mesh shape, moved
// into the body frame by `F_in_body`: one BVH per body.
void append_mesh(CollisionBody& b, const TriangleMesh& m, const Pose& F_in_body) {
  if (b.shapes.empty() || b.shapes.front().kind != CollisionShape::Kind::Mesh)
    b.shapes.insert(b.shapes.begin(), CollisionShape{});
  CollisionShape& s = b.shapes.front();
  const uint32_t base = static_cast<uint32_t>(s.vertices.size());
  for (const auto& p : m.positions) s.vertices.push_back(F_in_body.R * p.cast<double>() + F_in_body.p);
  for (const auto& t : m.triangles) s.triangles.push_back({base + t[0], base + t[1], base + t[2]});
}

}  // namespace

CollisionModel builtin_collision_model(const Robot& robot, double resolution_m) {
  BuiltinModelOptions opt;
  opt.resolution_m = resolution_m;
  const RobotVisual v = builtin_iiwa_visual(robot, opt);
  CollisionModel m;
  name_bodies(m);
  char buf[64];
  std::snprintf(buf, sizeof buf, " (%.0f mm)", resolution_m * 1000);
  m.source = v.source + buf;
  for (const auto& p : v.parts) {
    if (p.name.rfind("band_", 0) == 0 || p.name == "flange_mark") continue;  // decoration, not bodies
    if (p.name == "tool") continue;  // the tool's shapes: body 8, from collision_model_for()
    append_mesh(m.bodies[p.body], *p.mesh, p.offset);  // x_body = offset · x_mesh
    m.bodies[p.body].sources.push_back(p.name);
  }
  for (auto& b : m.bodies)
    for (auto& s : b.shapes) finish_shape(s);
  return m;
}

CollisionModel urdf_collision_model(const std::string& urdf_path, const Robot& robot, const UrdfOptions& options) {
  const UrdfModel urdf = read_urdf(urdf_path, options);
  int max_depth = 0;
  for (int d : urdf.depth) max_depth = std::max(max_depth, d);
  if (max_depth < 7)
    throw InputError(urdf_path + ":1: joint: the URDF has " + std::to_string(max_depth) +
                     " revolute joints in a row; swivel checks collisions of 7-joint SRS arms");
  // Link offsets on their bodies from the zero pose (as load_urdf_visual).
  RobotVisual frames;
  const ArmFrames a0 = fk(robot, Joints::Zero());
  for (size_t i = 0; i < urdf.links.size(); ++i) {
    VisualLink l;
    l.name = urdf.links[i].name;
    l.body = std::min(urdf.depth[i], 7);
    l.offset = compose(inverse(a0.frames[l.body]), urdf.link_pose(static_cast<int>(i), Joints::Zero()));
    frames.links.push_back(l);
  }
  std::mt19937_64 rng(20240605);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int trial = 0; trial < 4; ++trial) {
    Joints q;
    for (int k = 0; k < 7; ++k) q[k] = u(rng);
    const double err = urdf_chain_mismatch(urdf, frames, robot, q);
    if (!(err <= 1e-6)) {
      char b[64];
      std::snprintf(b, sizeof b, "%.3g", err);
      throw InputError(urdf_path + ":1: joint: the URDF chain does not match robot " + robot.name + "'s kinematics (off by " + b +
                       "; is --robot right for this URDF?)");
    }
  }
  CollisionModel m;
  name_bodies(m);
  m.source = urdf_path;
  std::map<std::pair<std::string, std::array<double, 3>>, TriangleMesh> cache;
  for (size_t i = 0; i < urdf.links.size(); ++i) {
    CollisionBody& body = m.bodies[frames.links[i].body];
    if (!urdf.links[i].collisions.empty()) body.sources.push_back(urdf.links[i].name);
    for (const UrdfVisual& c : urdf.links[i].collisions) {
      const Pose in_body = compose(frames.links[i].offset, c.origin);
      if (c.shape == UrdfVisual::Shape::Mesh) {
        if (!c.problem.empty()) throw InputError(c.problem);
        const auto key = std::make_pair(c.mesh_file, std::array<double, 3>{c.scale.x(), c.scale.y(), c.scale.z()});
        auto it = cache.find(key);
        if (it == cache.end()) {
          try {
            it = cache.emplace(key, import_mesh(c.mesh_file, c.scale.cast<float>()).mesh).first;
          } catch (const std::runtime_error& e) {
            if (dynamic_cast<const InputError*>(&e)) throw;
            throw InputError(urdf_path + ":" + std::to_string(c.line) + ": filename: cannot read collision mesh '" + c.mesh_file +
                             "' (" + e.what() + ")");
          }
        }
        append_mesh(body, it->second, in_body);
        continue;
      }
      CollisionShape s;
      s.offset = in_body;
      if (c.shape == UrdfVisual::Shape::Box) {
        s.kind = CollisionShape::Kind::Box;
        s.size = c.size;
      } else if (c.shape == UrdfVisual::Shape::Cylinder) {
        s.kind = CollisionShape::Kind::Cylinder;
        s.radius = c.radius;
        s.length = c.length;
      } else {
        s.kind = CollisionShape::Kind::Sphere;
        s.radius = c.radius;
      }
      if (!(s.size.minCoeff() >= 0 && s.radius >= 0 && s.length >= 0 && (s.size.maxCoeff() > 0 || s.radius > 0)))
        throw InputError(urdf_path + ":" + std::to_string(c.line) + ": geometry: a collision shape must have positive size");
      body.shapes.push_back(s);
    }
  }
  for (auto& b : m.bodies)
    for (auto& s : b.shapes) finish_shape(s);
  return m;
}

CollisionShape collision_shape(const ShapeSpec& spec) {
  CollisionShape s;
  s.offset = spec.pose;
  switch (spec.kind) {
    case ShapeSpec::Kind::Box:
      s.kind = CollisionShape::Kind::Box;
      s.size = spec.size_m;
      break;
    case ShapeSpec::Kind::Cylinder:
      s.kind = CollisionShape::Kind::Cylinder;
      s.radius = spec.radius_m;
      s.length = spec.length_m;
      break;
    case ShapeSpec::Kind::Sphere:
      s.kind = CollisionShape::Kind::Sphere;
      s.radius = spec.radius_m;
      break;
    case ShapeSpec::Kind::Mesh: {
      s.kind = CollisionShape::Kind::Mesh;
      const TriangleMesh m = import_shape_mesh(spec);
      for (const auto& v : m.positions) s.vertices.push_back(v.cast<double>());
      s.triangles = m.triangles;
      break;
    }
  }
  return s;
}

CollisionModel collision_model_for(const Robot& robot, const std::string& urdf, const std::string& mesh_root) {
  CollisionModel model;
  if (!urdf.empty()) {
    UrdfOptions o;
    o.mesh_root = mesh_root;
    model = urdf_collision_model(urdf, robot, o);
  } else {
    if (!mesh_root.empty()) throw InputError("--mesh-root: only with --urdf");
    model = builtin_collision_model(robot);
  }
  for (const ShapeSpec& spec : robot.tool_shapes) set_tool(model, collision_shape(spec));
  if (!robot.tool_shapes.empty()) model.bodies[kToolBody].sources.push_back("robot file tool");
  return model;
}

}  // namespace swivel

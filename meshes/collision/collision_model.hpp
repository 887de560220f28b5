// The arm's collision model (issue 15): per body of the analytic chain
// (0 = base … 7 = flange, 8 = the tool) the shapes that collide, in that
// body's DH frame, so that a body's pose is fk(robot, q).frames[body] — the
// same kinematics as every number swivel prints (meshes/robot_visual.hpp).
//  - With a URDF: its <collision> geometry exactly (meshes, boxes,
//    cylinders, spheres), each link on the body its depth in the chain gives.
//  - Without: the built-in model's link bodies (meshes/builtin_iiwa.hpp),
//    meshed at 10 mm, without the decorative split bands.
// FCL stays inside the .cpp files: geometries are held by type-erased pointers.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/model/robot.hpp"
#include "analysis/model/shape_spec.hpp"
#include "meshes/mesh.hpp"
#include "meshes/urdf.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace swivel {

using FclGeometry = std::shared_ptr<fcl::CollisionGeometry<double>>;

// One primitive or mesh, described as a value (for distances to the floor
// and for the speed bounds) and as the FCL geometry built from it.
struct CollisionShape {
  enum class Kind { Mesh, Box, Cylinder, Sphere };
  Kind kind = Kind::Mesh;
  Pose offset;                 // body frame → shape frame
  Vec3 size = Vec3::Zero();    // box: full edge lengths
  double radius = 0, length = 0;  // cylinder (along local z, centred), sphere
  std::vector<Vec3> vertices;  // mesh: in the shape frame
  std::vector<std::array<uint32_t, 3>> triangles;
  FclGeometry geometry;        // built by finish_shape(): what distances use
  // Boxes: FCL's own primitive, for collision tests (the sampling
  // reference); `geometry` is then the box as 12 triangles (exact), because
  // FCL's mesh–primitive distance runs GJK per triangle, several times
  // slower than its mesh–mesh one. (A cylinder as a containing prism would
  // be exact only to its excess radius: a near-tangential graze turns
  // micrometres into ~1e-3 rad of ψ. Cylinders stay primitives.)
  FclGeometry primitive;
  // Bounding sphere in the body frame.
  Vec3 centre = Vec3::Zero();
  double bound_radius = 0;
};

// Builds shape.geometry (BVH of OBBRSS for meshes) and the bounding sphere;
// with `mesh_primitives`, boxes get the triangle mesh above.
void finish_shape(CollisionShape& shape, bool mesh_primitives = false);
// True when the point (in the shape's frame) lies inside a box or cylinder
// (false for other kinds): a body wholly inside a solid obstacle has no
// surface contact with its mesh.
bool inside_primitive(const CollisionShape& shape, const Vec3& local_point);
// Points whose convex hull contains the shape, in the body frame: mesh
// vertices, box corners; for spheres and cylinders the centre / axis ends,
// to be widened by `support_radius` (the shape's radius; 0 otherwise).
std::vector<Vec3> hull_points(const CollisionShape& shape, double& support_radius);

struct CollisionBody {
  std::string name;  // "link_0".."link_7", "tool"
  int body = 0;      // the DH frame it rides on (the tool: 7)
  Pose offset;       // DH frame `body` → this body's frame (identity for links)
  std::vector<CollisionShape> shapes;
  std::vector<std::string> sources;  // URDF links (or built-in parts) it was made of
  bool empty() const { return shapes.empty(); }
};

struct CollisionModel {
  std::string source;  // "built-in iiwa7 model (10 mm)" or the URDF path
  // Index 0..7: the links; 8: the tool (empty when the robot file gives none).
  std::array<CollisionBody, 9> bodies;
  size_t triangle_count() const;
};

constexpr int kToolBody = 8;

CollisionModel builtin_collision_model(const Robot& robot, double resolution_m = 0.01);
// InputError "FILE:LINE: KEY: problem" for a URDF whose chain is not the
// robot's, or whose collision meshes cannot be read.
CollisionModel urdf_collision_model(const std::string& urdf_path, const Robot& robot, const UrdfOptions& options = {});

// A tool shape in the flange frame (body 7) as the collision model's body 8.
void set_tool(CollisionModel& model, CollisionShape shape);

// A shape written in a file (analysis/model/shape_spec.hpp) as a collision
// shape, not yet finished (finish_shape): a mesh file is read here (assimp),
// InputError "FILE:LINE: KEY: cannot read mesh ..." when it cannot be.
CollisionShape collision_shape(const ShapeSpec& spec);

// The robot's collision model as every command builds it: with `urdf`
// non-empty that URDF's <collision> geometry (package:// and relative mesh
// paths under `mesh_root`), else the built-in model's link shapes; then the
// robot file's tool shapes (Robot::tool_shapes) as body 8, "tool".
// InputError "--mesh-root: only with --urdf" for a mesh root without a URDF.
CollisionModel collision_model_for(const Robot& robot, const std::string& urdf = "", const std::string& mesh_root = "");

}  // namespace swivel

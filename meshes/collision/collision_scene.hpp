// The arm's collision model together with an environment, and which pairs
// are checked (issue 15). The rules, as MoveIt's setup assistant applies
// them to self-collision:
//  - link pairs (self_collision: true): every pair of bodies 0..7 and the
//    tool, unless adjacent in the chain (k, k+1; the tool is adjacent to 7)
//    or already within padding (touching) at q = 0, or listed in
//    allowed_contacts;
//  - the floor and each obstacle against links 1..7 and the tool — never
//    link 0, which stands on the table — unless listed in allowed_contacts.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis/model/robot.hpp"
#include "meshes/collision/collision_model.hpp"
#include "meshes/collision/environment.hpp"
#include "meshes/collision/sphere_cover.hpp"

namespace swivel {

// Parts of a scene: the robot's bodies 0..8 (8 = tool), then the floor,
// then the obstacles in file order.
struct ScenePart {
  std::string name;
  int body = -1;                      // 0..8 for robot parts, -1 for the environment
  bool floor = false;
  std::vector<CollisionShape> shapes;  // robot parts: in the body's frame; obstacles: in the base frame
  // Bounding spheres covering the shapes as a tree (sphere_cover.hpp), same frame.
  std::vector<CoverNode> cover;
  std::vector<Triangle3> cover_triangles;  // the mesh triangles of the cover's leaves
  bool meshes_only = false;                 // every leaf of the cover holds mesh triangles (no primitive)
  // Robot parts, per node of the cover: the largest distance of its
  // points from the axis of the part's own joint (joint c of chain body c,
  // the tool's c = 7), from the shoulder S (bodies 0..3, where S is fixed)
  // and from the wrist W (bodies 5..8, where W is fixed); body-frame constants.
  std::vector<double> axis_lever, s_lever, w_lever;
};

struct CheckedPair {
  int a = 0, b = 0;  // part indices, a a robot part
};

struct ExcludedPair {
  int a = 0, b = 0;
  std::string reason;  // "adjacent", "touching at q = 0", "allowed_contacts"
};

struct CollisionScene {
  Robot robot;
  CollisionModel model;
  Environment env;
  std::vector<ScenePart> parts;
  std::vector<CheckedPair> pairs;
  std::vector<ExcludedPair> excluded;
  int floor_part = -1;  // index in parts, -1 without a floor
  // Lever arms of the robot parts 0..8 (motion_bound.hpp), robot constants:
  // largest distance of the part's geometry from the axis of its own joint
  // (joint c of chain body c; the tool's c = 7), from that joint's origin
  // o_{c-1}, and from the point its body turns about (S for 1, 2; W for 5, 6).
  std::array<double, 9> axis_lever{}, joint_origin_lever{}, centre_lever{};
  const std::string& name(int part) const { return parts[part].name; }
};

// Builds the parts and applies the pair rules (the q = 0 distances are FCL's).
// `cover_cell_m`: the grid of the bounding-sphere cover of the meshes.
CollisionScene make_scene(const Robot& robot, CollisionModel model, Environment env, double cover_cell_m = 0.04);

}  // namespace swivel

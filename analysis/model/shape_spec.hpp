// A collision shape written in a file, as a plain value (issue 15): a box,
// cylinder, sphere or mesh file, and its pose in the frame it rides on.
// analysis/ only describes it (the robot file's tool, read by
// analysis/io/shape_reader.hpp); meshes/collision turns it into the FCL
// geometry it collides with (collision_shape() in collision_model.hpp).
#pragma once

#include <string>

#include "analysis/core/types.hpp"

namespace swivel {

struct ShapeSpec {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  Vec3 size_m = Vec3::Zero();  // box: full edge lengths
  double radius_m = 0;         // cylinder, sphere
  double length_m = 0;         // cylinder: along local z, centred on the origin
  std::string mesh_file;       // mesh: the path, resolved relative to the file that names it
  double mesh_scale = 1;       // mesh: uniform scale of its coordinates (0.001 for millimetres)
  Pose pose;                   // shape frame → the frame it rides on
  // Where it was written, for a mesh that turns out unreadable when it is
  // loaded: "FILE:LINE: KEY: ..." (KEY the mesh's `file` key).
  std::string source_file, key;
  int line = 0;
};

}  // namespace swivel

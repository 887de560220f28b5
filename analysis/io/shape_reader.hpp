// Reading one collision shape from YAML, the syntax the environment file's
// obstacles and the robot file's tool share (docs/collision.md):
//   box: {size_m: [x, y, z]} | cylinder: {radius_m: r, length_m: l} |
//   sphere: {radius_m: r} | mesh: {file: F, scale: s}
//   position_m: [x, y, z]    # optional: the shape frame's origin
//   rpy_deg: [r, p, y]       # optional: fixed-axis X-Y-Z, as swivel's --rpy
// Every problem is one InputError "FILE:LINE: KEY: problem (allowed: ...)".
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "analysis/io/yaml_reader.hpp"
#include "analysis/model/shape_spec.hpp"

namespace swivel {

// The keys read_shape() reads: box, cylinder, sphere, mesh, position_m, rpy_deg.
std::set<std::string> shape_keys();

// The shape of mapping `n`, named `where` in messages (the caller checks
// which keys `n` may have, shape_keys() among them). A mesh file name is
// resolved relative to the folder `dir` and must name a file (`relative_to`
// says of what in the message, e.g. "the environment file"); it is not
// loaded here. Lengths are in (0, 100] m, positions within ±100 m, angles
// within ±3600°.
ShapeSpec read_shape(const YamlReader& r, const YAML::Node& n, const std::string& where, const std::string& dir,
                     const std::string& relative_to);

}  // namespace swivel

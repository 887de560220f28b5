// The environment file (YAML), every key checked:
//   floor_z_m: 0.0          # optional: the half-space below this height
//   padding_m: 0.0          # optional: a distance below this counts as a collision
//   self_collision: true    # optional, default true
//   allowed_contacts: [[tool, wall]]
//   obstacles:
//     - {name: wall, box: {size_m: [0.03, 1.2, 1.0]}, position_m: [0.6, 0, 0.55], rpy_deg: [0, 0, 0]}
//     - {name: post, cylinder: {radius_m: 0.06, length_m: 1.4}, position_m: [0.15, 0.4, 0.7]}
//     - {name: lamp, sphere: {radius_m: 0.08}, position_m: [0, 0, 1.35]}
//     - {name: fixture, mesh: {file: fixture.stl, scale: 0.001}, position_m: [...], rpy_deg: [...]}
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>
#include <set>

#include "analysis/core/input_error.hpp"
#include "analysis/core/one_line.hpp"
#include "analysis/io/shape_reader.hpp"
#include "analysis/io/yaml_reader.hpp"
#include "meshes/collision/environment.hpp"
#include "meshes/mesh_import.hpp"

namespace swivel {
namespace {

namespace fs = std::filesystem;

bool plain_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

bool boolean(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) r.fail(n, key, "must be true or false", "true, false");
  return v;
}

Obstacle read_obstacle(const YamlReader& r, const YAML::Node& n, const std::string& where, const fs::path& dir) {
  std::set<std::string> keys = shape_keys();
  keys.insert("name");
  r.only_keys(n, where, keys);
  Obstacle o;
  o.line = n.Mark().line + 1;
  o.name = r.text(r.need(n, where, "name"), where + ".name");
  if (!plain_name(o.name)) r.fail(n["name"], where + ".name", "'" + one_line(o.name, 80) + "' is not a plain name", "letters, digits, _ and -, at most 64");
  if (is_robot_part_name(o.name))
    r.fail(n["name"], where + ".name", "'" + o.name + "' names a part of the robot", "any other name");
  // The shape syntax the robot file's tool shares (analysis/io/shape_reader.hpp).
  const ShapeSpec s = read_shape(r, n, where, dir.string(), "the environment file");
  o.pose = s.pose;
  switch (s.kind) {
    case ShapeSpec::Kind::Box:
      o.shape = Obstacle::Shape::Box;
      o.size_m = s.size_m;
      break;
    case ShapeSpec::Kind::Cylinder:
      o.shape = Obstacle::Shape::Cylinder;
      o.radius_m = s.radius_m;
      o.length_m = s.length_m;
      break;
    case ShapeSpec::Kind::Sphere:
      o.shape = Obstacle::Shape::Sphere;
      o.radius_m = s.radius_m;
      break;
    case ShapeSpec::Kind::Mesh: {
      o.shape = Obstacle::Shape::Mesh;
      o.mesh_file = s.mesh_file;
      const YAML::Node f = n["mesh"]["file"];
      try {
        ImportedMesh im = import_mesh(o.mesh_file, Vec3f::Constant(static_cast<float>(s.mesh_scale)));
        o.mesh = std::make_shared<const TriangleMesh>(std::move(im.mesh));
      } catch (const std::exception& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        r.fail(f, where + ".mesh.file", "cannot read mesh '" + one_line(o.mesh_file, 200) + "' (" + one_line(e.what(), 200) + ")",
               "STL, OBJ, DAE, PLY, ... (assimp)");
      }
      break;
    }
  }
  return o;
}

}  // namespace

Environment parse_environment(const std::string& yaml_text, const std::string& file) {
  YamlReader r{file};
  const YAML::Node root = load_yaml(yaml_text, file);
  if (!root || root.IsNull()) throw InputError(one_line(file) + ":1: (file): empty environment file");
  r.only_keys(root, "", {"floor_z_m", "padding_m", "self_collision", "allowed_contacts", "obstacles"});
  Environment env;
  env.file = file;
  if (const YAML::Node f = root["floor_z_m"]) env.floor_z_m = r.in_range(f, "floor_z_m", -10, 10, "-10..10 m");
  if (const YAML::Node p = root["padding_m"]) env.padding_m = r.in_range(p, "padding_m", 0, 1, "0..1 m");
  if (const YAML::Node s = root["self_collision"]) env.self_collision = boolean(r, s, "self_collision");

  const fs::path dir = fs::path(file).parent_path();
  if (const YAML::Node obs = root["obstacles"]) {
    if (!obs.IsSequence()) r.fail(obs, "obstacles", "must be a list of obstacles");
    if (obs.size() > 10000) r.fail(obs, "obstacles", "more than 10000 obstacles", "at most 10000");
    std::set<std::string> names;
    for (size_t i = 0; i < obs.size(); ++i) {
      Obstacle o = read_obstacle(r, obs[i], "obstacles[" + std::to_string(i) + "]", dir);
      if (!names.insert(o.name).second)
        r.fail(obs[i]["name"], "obstacles[" + std::to_string(i) + "].name", "'" + o.name + "' is used twice", "unique names");
      env.obstacles.push_back(std::move(o));
    }
  }
  if (const YAML::Node ac = root["allowed_contacts"]) {
    if (!ac.IsSequence()) r.fail(ac, "allowed_contacts", "must be a list of pairs [a, b]");
    for (size_t i = 0; i < ac.size(); ++i) {
      const std::string key = "allowed_contacts[" + std::to_string(i) + "]";
      const YAML::Node p = ac[i];
      if (!p.IsSequence() || p.size() != 2) r.fail(p, key, "must be a pair [a, b]");
      std::string ab[2];
      for (int k = 0; k < 2; ++k) {
        const std::string kk = key + "[" + std::to_string(k) + "]";
        ab[k] = r.text(p[k], kk);
        if (!is_robot_part_name(ab[k]) && !env.find(ab[k])) {
          std::string allowed = "floor, tool, link_0..link_7";
          for (const auto& o : env.obstacles) allowed += ", " + o.name;
          r.fail(p[k], kk, "'" + one_line(ab[k], 80) + "' names nothing", one_line(allowed, 400));
        }
      }
      if (ab[0] == ab[1]) r.fail(p, key, "a pair of '" + ab[0] + "' with itself", "two different names");
      env.allowed_contacts.emplace_back(ab[0], ab[1]);
    }
  }
  return env;
}

Environment read_environment(const std::string& path) {
  const auto text = read_input_file(path, "environment file");
  if (!text) throw InputError("--environment: cannot read '" + one_line(path) + "' (no such file)");
  return parse_environment(*text, path);
}

}  // namespace swivel

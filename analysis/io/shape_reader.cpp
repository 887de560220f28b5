#include "analysis/io/shape_reader.hpp"

#include <filesystem>

#include "analysis/core/one_line.hpp"
#include "analysis/linalg/rotation.hpp"

namespace swivel {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = kPi / 180.0;

// A length in (0, 100] m.
double length(const YamlReader& r, const YAML::Node& map, const std::string& where, const char* key) {
  const std::string k = where + "." + key;
  const YAML::Node n = r.need(map, where, key);
  r.positive(n, k);
  return r.in_range(n, k, 0, 100.0, "0 < value <= 100 m");
}

}  // namespace

std::set<std::string> shape_keys() { return {"box", "cylinder", "sphere", "mesh", "position_m", "rpy_deg"}; }

ShapeSpec read_shape(const YamlReader& r, const YAML::Node& n, const std::string& where, const std::string& dir,
                     const std::string& relative_to) {
  if (!n.IsMap()) r.fail(n, where, "must be a mapping");
  ShapeSpec s;
  int shapes = 0;
  for (const char* k : {"box", "cylinder", "sphere", "mesh"}) shapes += n[k] ? 1 : 0;
  if (shapes != 1)
    r.fail(n, where, shapes == 0 ? "no shape given" : "more than one shape given", "exactly one of box, cylinder, sphere, mesh");
  if (const YAML::Node b = n["box"]) {
    s.kind = ShapeSpec::Kind::Box;
    r.only_keys(b, where + ".box", {"size_m"});
    s.size_m = r.vector<3>(r.need(b, where + ".box", "size_m"), where + ".box.size_m");
    for (int i = 0; i < 3; ++i)
      if (!(s.size_m[i] > 0 && s.size_m[i] <= 100))
        r.fail(b["size_m"][i], where + ".box.size_m[" + std::to_string(i) + "]", "out of range, got " + b["size_m"][i].Scalar(),
               "0 < value <= 100 m");
  } else if (const YAML::Node c = n["cylinder"]) {
    s.kind = ShapeSpec::Kind::Cylinder;
    r.only_keys(c, where + ".cylinder", {"radius_m", "length_m"});
    s.radius_m = length(r, c, where + ".cylinder", "radius_m");
    s.length_m = length(r, c, where + ".cylinder", "length_m");
  } else if (const YAML::Node sp = n["sphere"]) {
    s.kind = ShapeSpec::Kind::Sphere;
    r.only_keys(sp, where + ".sphere", {"radius_m"});
    s.radius_m = length(r, sp, where + ".sphere", "radius_m");
  } else {
    const YAML::Node m = n["mesh"];
    s.kind = ShapeSpec::Kind::Mesh;
    r.only_keys(m, where + ".mesh", {"file", "scale"});
    const YAML::Node f = r.need(m, where + ".mesh", "file");
    const std::string name = r.text(f, where + ".mesh.file");
    if (name.empty()) r.fail(f, where + ".mesh.file", "empty file name", "a mesh file assimp reads (STL, OBJ, DAE, ...)");
    if (const YAML::Node sc = m["scale"]) {
      r.positive(sc, where + ".mesh.scale");
      s.mesh_scale = r.in_range(sc, where + ".mesh.scale", 1e-6, 1e3, "1e-6..1000");
    }
    fs::path p(name);
    if (p.is_relative()) p = fs::path(dir) / p;
    s.mesh_file = p.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(s.mesh_file, ec))
      r.fail(f, where + ".mesh.file", "cannot read '" + one_line(s.mesh_file, 200) + "' (no such file)",
             "a mesh file, relative to " + relative_to);
    s.source_file = r.file;
    s.key = where + ".mesh.file";
    s.line = f.Mark().line + 1;
  }
  if (const YAML::Node p = n["position_m"]) {
    s.pose.p = r.vector<3>(p, where + ".position_m");
    for (int i = 0; i < 3; ++i)
      if (std::abs(s.pose.p[i]) > 100)
        r.fail(p[i], where + ".position_m[" + std::to_string(i) + "]", "out of range, got " + p[i].Scalar(), "-100..100 m");
  }
  if (const YAML::Node a = n["rpy_deg"]) {
    const Vec3 rpy = r.vector<3>(a, where + ".rpy_deg");
    for (int i = 0; i < 3; ++i)
      if (std::abs(rpy[i]) > 3600)
        r.fail(a[i], where + ".rpy_deg[" + std::to_string(i) + "]", "out of range, got " + a[i].Scalar(), "-3600..3600 deg");
    s.pose.R = rotation_from_rpy(rpy * kDeg);
  }
  return s;
}

}  // namespace swivel

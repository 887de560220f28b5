#include "app/cli/collision_args.hpp"

#include "analysis/core/input_error.hpp"
#include "meshes/collision/collision_model.hpp"
#include "meshes/collision/environment.hpp"

namespace swivel::cli {

void CollisionArgs::add_to(CLI::App& cmd) {
  cmd.add_option("--environment", environment, "environment file (YAML: floor_z_m, padding_m, self_collision, allowed_contacts, obstacles)");
  cmd.add_option("--urdf", urdf, "collide with this URDF's <collision> geometry (default: the built-in model's link shapes)");
  cmd.add_option("--mesh-root", mesh_root, "folder for package:// and relative mesh paths of --urdf");
}

std::optional<CollisionScene> CollisionArgs::scene(const Robot& robot) const {
  if (environment.empty()) {
    if (!urdf.empty()) throw InputError("--urdf: only with --environment (allowed: --environment FILE --urdf FILE)");
    if (!mesh_root.empty()) throw InputError("--mesh-root: only with --urdf");
    return std::nullopt;
  }
  Environment env = read_environment(environment);
  CollisionModel model = collision_model_for(robot, urdf, mesh_root);
  return make_scene(robot, std::move(model), std::move(env));
}

}  // namespace swivel::cli

// Mesh files (STL, COLLADA, OBJ, and whatever else assimp reads) as one
// triangle mesh in the file's own frame and units.
#pragma once

#include <optional>
#include <string>

#include "analysis/model/shape_spec.hpp"
#include "meshes/mesh.hpp"

namespace swivel {

struct ImportedMesh {
  TriangleMesh mesh;
  // The first material's diffuse colour (sRGB), when the file has one that
  // is not assimp's default.
  std::optional<Vec3f> diffuse;
};

// Reads every mesh of the file, node transforms applied, triangulated,
// scaled per axis (URDF's <mesh scale>), normals rebuilt with a crease angle
// (smooth_normals). Throws std::runtime_error with assimp's reason (callers
// add FILE:LINE).
ImportedMesh import_mesh(const std::string& path, const Vec3f& scale = Vec3f::Ones(), double crease_deg = 40.0);

// The mesh of a mesh shape from a robot, study or environment file
// (spec.mesh_file at spec.mesh_scale); an unreadable file is InputError
// "FILE:LINE: KEY: cannot read mesh '…' (…) (allowed: …)".
TriangleMesh import_shape_mesh(const ShapeSpec& spec);

}  // namespace swivel

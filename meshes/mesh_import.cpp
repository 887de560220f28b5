#include "meshes/mesh_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

#include "analysis/core/input_error.hpp"
#include "analysis/core/one_line.hpp"

namespace swivel {
namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out,
             std::optional<Vec3f>& diffuse) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  Eigen::Matrix4f M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = T[r][c];
  const Eigen::Affine3f A(M);
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const uint32_t base = static_cast<uint32_t>(out.positions.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.positions.push_back(A * Vec3f(p.x, p.y, p.z));
      out.normals.push_back(Vec3f::UnitZ());  // rebuilt below
    }
    const bool mirrored = A.linear().determinant() < 0;  // keep counter-clockwise outside
    for (unsigned fi = 0; fi < mesh->mNumFaces; ++fi) {
      const aiFace& face = mesh->mFaces[fi];
      if (face.mNumIndices != 3) continue;
      const uint32_t a = base + face.mIndices[0], b = base + face.mIndices[1], c = base + face.mIndices[2];
      out.triangles.push_back(mirrored ? std::array<uint32_t, 3>{a, c, b} : std::array<uint32_t, 3>{a, b, c});
    }
    if (!diffuse && mesh->mMaterialIndex < scene->mNumMaterials) {
      aiColor4D c;
      const aiMaterial* mat = scene->mMaterials[mesh->mMaterialIndex];
      aiString name;
      mat->Get(AI_MATKEY_NAME, name);
      if (std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME &&
          aiGetMaterialColor(mat, AI_MATKEY_COLOR_DIFFUSE, &c) == AI_SUCCESS)
        diffuse = Vec3f(c.r, c.g, c.b);
    }
  }
  for (unsigned k = 0; k < node->mNumChildren; ++k) collect(scene, node->mChildren[k], T, out, diffuse);
}

}  // namespace

ImportedMesh import_mesh(const std::string& path, const Vec3f& scale, double crease_deg) {
  Assimp::Importer importer;
  // Points and lines are dropped; normals are rebuilt by smooth_normals.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_FindDegenerates | aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw std::runtime_error(importer.GetErrorString());
  ImportedMesh out;
  TriangleMesh raw;
  collect(scene, scene->mRootNode, aiMatrix4x4(), raw, out.diffuse);
  if (raw.triangles.empty()) throw std::runtime_error("no triangles in the file");
  for (const auto& p : raw.positions)
    if (!p.allFinite()) throw std::runtime_error("a vertex is not finite (NaN or Inf)");
  for (auto& p : raw.positions) p = p.cwiseProduct(scale);
  if (scale.x() * scale.y() * scale.z() < 0)
    for (auto& t : raw.triangles) std::swap(t[1], t[2]);
  out.mesh = smooth_normals(raw, crease_deg);
  mark_closed(out.mesh);
  return out;
}

TriangleMesh import_shape_mesh(const ShapeSpec& spec) {
  try {
    return import_mesh(spec.mesh_file, Vec3f::Constant(static_cast<float>(spec.mesh_scale))).mesh;
  } catch (const std::exception& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(one_line(spec.source_file + ":" + std::to_string(spec.line) + ": " + spec.key + ": cannot read mesh '" +
                                  one_line(spec.mesh_file, 200) + "' (" + one_line(e.what(), 200) + ") (allowed: STL, OBJ, DAE, PLY, ... (assimp))",
                              2000));
  }
}

}  // namespace swivel

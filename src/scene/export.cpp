#include "bhadyn/scene/export.hpp"

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <cctype>
#include <memory>
#include <system_error>

#include "bhadyn/model/error.hpp"

namespace bhadyn::scene {

const char* export_format_name(ExportFormat f) {
  switch (f) {
    case ExportFormat::kGlb:
      return "glb";
    case ExportFormat::kObj:
      return "obj";
    case ExportFormat::kStl:
      return "stl";
    case ExportFormat::kPly:
      return "ply";
  }
  return "?";
}

std::optional<ExportFormat> export_format_from_name(std::string_view name) {
  for (ExportFormat f :
       {ExportFormat::kGlb, ExportFormat::kObj, ExportFormat::kStl, ExportFormat::kPly}) {
    if (name == export_format_name(f)) return f;
  }
  return std::nullopt;
}

ExportFormat export_format_from_path(const std::filesystem::path& path, const std::string& field) {
  std::string ext = path.extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (const auto f = export_format_from_name(ext)) return *f;
  throw InputError(field, "cannot tell the 3D format from '" + path.string() +
                              "': expected a file name ending in .glb, .obj, .stl or .ply, or "
                              "--format glb|obj|stl|ply");
}

namespace {

const char* assimp_format_id(ExportFormat f) {
  switch (f) {
    case ExportFormat::kGlb:
      return "glb2";
    case ExportFormat::kObj:
      return "obj";
    case ExportFormat::kStl:
      return "stlb";
    case ExportFormat::kPly:
      return "ply";
  }
  return "";
}

aiVector3D to_ai(const Eigen::Vector3d& v, const Eigen::Vector3d& origin) {
  const Eigen::Vector3d d = v - origin;
  return aiVector3D(static_cast<ai_real>(d.x()), static_cast<ai_real>(d.y()),
                    static_cast<ai_real>(d.z()));
}

aiMaterial* make_material(MaterialKind kind, ExportFormat format) {
  auto* m = new aiMaterial;
  const aiString name(material_name(kind));
  m->AddProperty(&name, AI_MATKEY_NAME);
  // The colour of OBJ / MTL (which has no vertex colours); glTF multiplies COLOR_0 by the base
  // colour, so that one is white.
  const aiColor4D diffuse = kind == MaterialKind::kHole      ? aiColor4D(0.55f, 0.75f, 0.95f, 0.25f)
                            : kind == MaterialKind::kContact ? aiColor4D(0.9f, 0.1f, 0.1f, 1.0f)
                                                             : aiColor4D(0.62f, 0.64f, 0.68f, 1.0f);
  m->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
  const aiColor4D white(1.0f, 1.0f, 1.0f, 1.0f);
  m->AddProperty(&white, 1, AI_MATKEY_BASE_COLOR);
  // glTF multiplies the vertex alpha (0.25 on the wellbore) by the material's: keep that at 1.
  const float opacity = kind == MaterialKind::kHole && format != ExportFormat::kGlb ? 0.25f : 1.0f;
  m->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
  if (kind == MaterialKind::kHole) {
    const aiString blend("BLEND");
    m->AddProperty(&blend, AI_MATKEY_GLTF_ALPHAMODE);
  }
  return m;
}

aiMesh* make_mesh(const TriangleMesh& t, const Eigen::Vector3d& origin, bool with_frames) {
  auto* m = new aiMesh;
  m->mName = aiString(t.name);
  m->mMaterialIndex = static_cast<unsigned>(t.material);
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  const unsigned n = static_cast<unsigned>(t.vertices.size());
  m->mNumVertices = n;
  m->mVertices = new aiVector3D[n];
  m->mColors[0] = new aiColor4D[n];
  for (unsigned i = 0; i < n; ++i) {
    m->mVertices[i] = to_ai(t.vertices[i], origin);
    const Rgba& c = t.colours[i];
    m->mColors[0][i] = aiColor4D(c.r, c.g, c.b, c.a);
  }
  m->mNumFaces = static_cast<unsigned>(t.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k)
      m->mFaces[f].mIndices[k] = static_cast<unsigned>(t.triangles[f][k]);
  }
  if (with_frames && !t.frames.empty()) {
    m->mNumAnimMeshes = static_cast<unsigned>(t.frames.size());
    m->mAnimMeshes = new aiAnimMesh*[m->mNumAnimMeshes];
    for (unsigned k = 0; k < m->mNumAnimMeshes; ++k) {
      auto* a = new aiAnimMesh;
      a->mName = aiString("frame " + std::to_string(k));
      a->mNumVertices = n;
      a->mVertices = new aiVector3D[n];
      for (unsigned i = 0; i < n; ++i)
        a->mVertices[i] = to_ai(t.frames[k][i], origin);
      a->mWeight = k == 0 ? 1.0f : 0.0f;
      m->mAnimMeshes[k] = a;
    }
  }
  return m;
}

std::unique_ptr<aiScene> to_assimp(const Scene& scene, ExportFormat format) {
  auto s = std::make_unique<aiScene>();
  s->mNumMaterials = 3;
  s->mMaterials = new aiMaterial*[3];
  for (MaterialKind k : {MaterialKind::kString, MaterialKind::kHole, MaterialKind::kContact})
    s->mMaterials[static_cast<int>(k)] = make_material(k, format);
  s->mNumMeshes = static_cast<unsigned>(scene.meshes.size());
  s->mMeshes = new aiMesh*[s->mNumMeshes];
  for (unsigned i = 0; i < s->mNumMeshes; ++i)
    s->mMeshes[i] = make_mesh(scene.meshes[i], scene.origin, format == ExportFormat::kGlb);
  auto* root = new aiNode(scene.title());
  if (format == ExportFormat::kGlb) {
    // glTF is y-up: x = east, y = -down, z = -north (right-handed).
    root->mTransformation = aiMatrix4x4(0, 1, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0, 1);
  }
  root->mNumChildren = static_cast<unsigned>(scene.nodes.size());
  root->mChildren = new aiNode*[root->mNumChildren];
  for (unsigned i = 0; i < root->mNumChildren; ++i) {
    const SceneNode& n = scene.nodes[i];
    auto* child = new aiNode(n.name);
    child->mParent = root;
    child->mNumMeshes = static_cast<unsigned>(n.meshes.size());
    child->mMeshes = new unsigned[child->mNumMeshes];
    for (unsigned k = 0; k < child->mNumMeshes; ++k)
      child->mMeshes[k] = static_cast<unsigned>(n.meshes[k]);
    root->mChildren[i] = child;
  }
  s->mRootNode = root;
  return s;
}

// A temporary folder next to `target`, removed with everything in it when destroyed.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::filesystem::path& target) {
    std::string pattern =
        (target.parent_path() / ("." + target.filename().string() + ".XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw InputError("-o", "cannot write in the folder of '" + target.string() + "'");
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

std::vector<std::filesystem::path> export_scene(const Scene& scene,
                                                const std::filesystem::path& path,
                                                ExportFormat format) {
  std::filesystem::path target = path;
  if (target.parent_path().empty()) target = std::filesystem::path(".") / target;
  if (!std::filesystem::is_directory(target.parent_path()))
    throw InputError("-o", "the folder '" + target.parent_path().string() + "' does not exist");
  const std::unique_ptr<aiScene> ai = to_assimp(scene, format);
  const TemporaryFolder folder(target);
  Assimp::Exporter exporter;
  const std::filesystem::path written = folder.path() / target.filename();
  if (exporter.Export(ai.get(), assimp_format_id(format), written.string()) != aiReturn_SUCCESS)
    throw InputError("-o", std::string("assimp could not write ") + export_format_name(format) +
                               ": " + exporter.GetErrorString());
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(folder.path())) {
    const std::filesystem::path final_path = target.parent_path() / entry.path().filename();
    std::error_code ec;
    std::filesystem::rename(entry.path(), final_path, ec);
    if (ec)
      throw InputError("-o", "cannot rename onto '" + final_path.string() + "': " + ec.message());
    out.push_back(final_path);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace bhadyn::scene

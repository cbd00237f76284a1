// Every exported format re-imported with assimp (docs/validation.md, "3D scene"): counts,
// closed solids, the stored coordinates (float32 of the scene's, relative to the origin), the
// glb's node names and morph targets, and a save that never damages an existing file.

#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include <unistd.h>  // getpid

#include "bhadyn/model/error.hpp"
#include "bhadyn/scene/export.hpp"
#include "mesh_checks.hpp"
#include "scene_fixtures.hpp"

using namespace bhadyn;

namespace {

using Point = std::tuple<float, float, float>;

const scene::Scene& statics_scene() {
  static const scene::Scene s = [] {
    const model::Study study = test_scene::build_well_study();
    pro::StaticsOptions o = pro::StaticsOptions::from_study(study);
    o.model_length = -1.0;
    const pro::StaticsResult r = pro::analyse_statics(study, o);
    EXPECT_TRUE(r.report.ok()) << r.report.message;
    return scene::statics_scene(r, study, {});
  }();
  return s;
}

Point stored(const Eigen::Vector3d& v, const Eigen::Vector3d& origin) {
  const Eigen::Vector3d d = v - origin;
  return {static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())};
}

// One folder per process (ctest -j and other checkouts on the machine run these at once),
// removed when the tests end.
const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("bhadyn_scene_tests_" + std::to_string(::getpid()));
  return path;
}

class RemoveScratchFolder : public testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(scratch_folder(), ec);
  }
};
[[maybe_unused]] testing::Environment* const remove_scratch_folder =
    testing::AddGlobalTestEnvironment(new RemoveScratchFolder);

std::filesystem::path scratch(const std::string& name) {
  std::filesystem::create_directories(scratch_folder());
  return scratch_folder() / name;
}

struct Imported {
  long vertices = 0;
  long triangles = 0;
  int meshes = 0;
  int open_edges = 0;         // over all meshes, vertices welded by exact position
  int unbalanced_edges = 0;   // the same, mesh_checks.hpp
  std::vector<Point> points;  // every distinct position
  std::vector<std::string> node_names;
  std::vector<unsigned> morph_targets;  // per mesh
};

Imported import(const std::filesystem::path& path) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(path.string(), 0);
  EXPECT_NE(s, nullptr) << importer.GetErrorString();
  Imported out;
  if (s == nullptr) return out;
  std::map<Point, int> all;
  for (unsigned i = 0; i < s->mNumMeshes; ++i) {
    const aiMesh* m = s->mMeshes[i];
    out.vertices += m->mNumVertices;
    out.morph_targets.push_back(m->mNumAnimMeshes);
    std::map<Point, int> weld;
    std::vector<int> index(m->mNumVertices);
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const Point p{m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z};
      index[v] = weld.emplace(p, static_cast<int>(weld.size())).first->second;
      all.emplace(p, 0);
    }
    std::vector<std::array<int, 3>> tris;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      EXPECT_EQ(face.mNumIndices, 3u);
      tris.push_back({index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]]});
    }
    out.triangles += m->mNumFaces;
    out.open_edges += test_scene::open_edges(tris);
    out.unbalanced_edges += test_scene::unbalanced_edges(tris);
    ++out.meshes;
  }
  for (const auto& [p, unused] : all)
    out.points.push_back(p);
  if (s->mRootNode != nullptr) {
    out.node_names.push_back(s->mRootNode->mName.C_Str());
    for (unsigned c = 0; c < s->mRootNode->mNumChildren; ++c)
      out.node_names.push_back(s->mRootNode->mChildren[c]->mName.C_Str());
  }
  return out;
}

long total_vertices(const scene::Scene& s) {
  long n = 0;
  for (const auto& m : s.meshes)
    n += m.vertex_count();
  return n;
}
long total_triangles(const scene::Scene& s) {
  long n = 0;
  for (const auto& m : s.meshes)
    n += m.triangle_count();
  return n;
}

class SceneExport : public testing::TestWithParam<scene::ExportFormat> {};

}  // namespace

TEST_P(SceneExport, ReimportKeepsCountsClosedSolidsAndCoordinates) {
  const scene::ExportFormat format = GetParam();
  const scene::Scene& s = statics_scene();
  const auto path = scratch(std::string("statics.") + scene::export_format_name(format));
  const auto files = scene::export_scene(s, path, format);
  ASSERT_EQ(files.size(), format == scene::ExportFormat::kObj ? 2u : 1u);
  const Imported in = import(path);
  EXPECT_EQ(in.triangles, total_triangles(s));
  // glb and ply keep the shared vertices; obj and stl store corners per face (assimp's importers)
  if (format == scene::ExportFormat::kGlb || format == scene::ExportFormat::kPly)
    EXPECT_EQ(in.vertices, total_vertices(s));
  else
    EXPECT_EQ(in.vertices, 3 * total_triangles(s));
  // Closed solids: glb and obj keep one mesh per solid part, and every edge of every re-imported
  // mesh is in exactly two triangles. STL and PLY hold all parts in one mesh, where touching
  // components share their end rings: every directed edge is then matched by its reverse.
  if (format == scene::ExportFormat::kGlb || format == scene::ExportFormat::kObj) {
    EXPECT_EQ(in.meshes, static_cast<int>(s.meshes.size()));
    EXPECT_EQ(in.open_edges, 0);
  } else {
    EXPECT_EQ(in.meshes, 1);
  }
  EXPECT_EQ(in.unbalanced_edges, 0);
  // The stored positions are the float32 of the scene's (relative to the origin): exactly in the
  // binary formats (glb, stl); the text formats (obj, ply) print 9 digits, which assimp's fast
  // text reader brings back within one float step (not always correctly rounded).
  std::vector<Point> expected;
  for (const auto& m : s.meshes)
    for (const auto& v : m.vertices)
      expected.push_back(stored(v, s.origin));
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  ASSERT_EQ(in.points.size(), expected.size());
  if (format == scene::ExportFormat::kGlb || format == scene::ExportFormat::kStl) {
    EXPECT_TRUE(in.points == expected);
  } else {
    double worst = 0.0;  // [float steps]
    const auto steps = [](float a, float b) {
      const float step = std::nextafter(std::abs(b), INFINITY) - std::abs(b);
      return std::abs(a - b) / step;
    };
    for (std::size_t i = 0; i < expected.size(); ++i) {
      worst = std::max(
          worst, static_cast<double>(steps(std::get<0>(in.points[i]), std::get<0>(expected[i]))));
      worst = std::max(
          worst, static_cast<double>(steps(std::get<1>(in.points[i]), std::get<1>(expected[i]))));
      worst = std::max(
          worst, static_cast<double>(steps(std::get<2>(in.points[i]), std::get<2>(expected[i]))));
    }
    EXPECT_LE(worst, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, SceneExport,
                         testing::Values(scene::ExportFormat::kGlb, scene::ExportFormat::kObj,
                                         scene::ExportFormat::kStl, scene::ExportFormat::kPly),
                         [](const auto& p) { return scene::export_format_name(p.param); });

TEST(SceneExportGlb, ReimportedWellboreBoundingBoxIsTheClosedForm) {
  // The same closed form as SceneValidation.HoleBoundingBox..., read back from the file: float32
  // coordinates relative to the origin (the bit, about 350 m north and 500 m down the axis)
  // hold to half a float step there (3e-5 m), so that is the tolerance here; the scene itself
  // holds 1e-6 m (scene_validation.cpp).
  const scene::Scene& s = statics_scene();
  const auto path = scratch("hole.glb");
  scene::export_scene(s, path, scene::ExportFormat::kGlb);
  Assimp::Importer importer;
  const aiScene* in = importer.ReadFile(path.string(), 0);
  ASSERT_NE(in, nullptr) << importer.GetErrorString();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  int found = 0;
  for (unsigned i = 0; i < in->mNumMeshes; ++i) {
    const aiMesh* m = in->mMeshes[i];
    if (std::string(m->mName.C_Str()).rfind("wellbore: ", 0) != 0) continue;
    ++found;
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const Eigen::Vector3d p =
          s.origin + Eigen::Vector3d(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  ASSERT_EQ(found, 1);
  const double rh = 0.5 * test_scene::kHoleDiameter, R = test_scene::kBuildRadius;
  const Eigen::Vector3d expected_lo(-rh, -rh, 0.0);
  const Eigen::Vector3d expected_hi(R + test_scene::kLateral, rh, test_scene::kKickOff + R + rh);
  EXPECT_LT((lo - expected_lo).cwiseAbs().maxCoeff(), 3e-5) << lo.transpose();
  EXPECT_LT((hi - expected_hi).cwiseAbs().maxCoeff(), 3e-5) << hi.transpose();
}

TEST(SceneExportGlb, NodesAreNamedPerComponentUnderTheTitledRoot) {
  const scene::Scene& s = statics_scene();
  const auto path = scratch("names.glb");
  scene::export_scene(s, path, scene::ExportFormat::kGlb);
  const Imported in = import(path);
  ASSERT_EQ(in.node_names.size(), s.nodes.size() + 1);
  EXPECT_EQ(in.node_names.front(), s.title());
  EXPECT_NE(in.node_names.front().find("radial exaggeration: 1 x"), std::string::npos);
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    EXPECT_EQ(in.node_names[i + 1], s.nodes[i].name);
  EXPECT_EQ(in.node_names[1], "01 bit: 8 1/2 in PDC");
}

TEST(SceneExportGlb, AnimationFramesAreMorphTargets) {
  scene::Scene s = statics_scene();
  // Two frames: the static shape and the string moved 1 m north.
  for (auto& m : s.meshes) {
    if (m.material != scene::MaterialKind::kString) continue;
    m.frames = {m.vertices, m.vertices};
    for (auto& v : m.frames[1])
      v.x() += 1.0;
  }
  const auto path = scratch("frames.glb");
  scene::export_scene(s, path, scene::ExportFormat::kGlb);
  Assimp::Importer importer;
  const aiScene* in = importer.ReadFile(path.string(), 0);
  ASSERT_NE(in, nullptr) << importer.GetErrorString();
  int animated = 0;
  for (unsigned i = 0; i < in->mNumMeshes; ++i) {
    const aiMesh* m = in->mMeshes[i];
    if (m->mNumAnimMeshes == 0) continue;
    ++animated;
    ASSERT_EQ(m->mNumAnimMeshes, 2u);
    const aiAnimMesh* a = m->mAnimMeshes[1];
    ASSERT_EQ(a->mNumVertices, m->mNumVertices);
    for (unsigned v = 0; v < m->mNumVertices; v += 97)  // the target is the moved frame
      EXPECT_NEAR(a->mVertices[v].x - m->mVertices[v].x, 1.0f, 1e-4f);
  }
  int string_meshes = 0;
  for (const auto& m : s.meshes)
    string_meshes += m.material == scene::MaterialKind::kString;
  EXPECT_EQ(animated, string_meshes);
}

TEST(SceneExportFile, FormatFromTheExtension) {
  EXPECT_EQ(scene::export_format_from_path("a/b.GLB", "-o"), scene::ExportFormat::kGlb);
  EXPECT_EQ(scene::export_format_from_path("b.ply", "-o"), scene::ExportFormat::kPly);
  EXPECT_THROW(scene::export_format_from_path("b.gltf", "-o"), InputError);
  EXPECT_THROW(scene::export_format_from_path("b", "-o"), InputError);
}

TEST(SceneExportFile, AFailedSaveLeavesTheOldFileAndNoTemporary) {
  const scene::Scene& s = statics_scene();
  const auto dir = scratch("atomic");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // A missing folder: nothing written.
  EXPECT_THROW(scene::export_scene(s, dir / "missing" / "x.glb", scene::ExportFormat::kGlb),
               InputError);
  // The target is a (non-empty) folder: the rename fails, the folder and its file stay.
  std::filesystem::create_directories(dir / "busy.glb");
  { std::ofstream(dir / "busy.glb" / "keep.txt") << "old"; }
  EXPECT_THROW(scene::export_scene(s, dir / "busy.glb", scene::ExportFormat::kGlb), InputError);
  EXPECT_TRUE(std::filesystem::exists(dir / "busy.glb" / "keep.txt"));
  // A good save replaces an existing file whole.
  { std::ofstream(dir / "old.stl") << "old content"; }
  scene::export_scene(s, dir / "old.stl", scene::ExportFormat::kStl);
  EXPECT_EQ(std::filesystem::file_size(dir / "old.stl"), 84u + 50u * total_triangles(s));
  // Only the targets are left in the folder (no temporary folder).
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename().string().front() == '.', false) << e.path();
  }
  EXPECT_EQ(entries, 2);
}

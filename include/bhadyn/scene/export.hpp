#pragma once
// Export of a scene through assimp's Exporter (docs/file-format.md, "3D export"):
//   glb  glTF 2.0 binary: per-vertex colours (COLOR_0), one named node per component (children
//        of the root, whose name is Scene::title()), animation frames as morph targets named
//        "frame k" on every string mesh (no animation channel: assimp 5.2 writes none for
//        morph weights; a viewer steps the weights). The root node turns north-east-down into
//        glTF's y-up frame (x east, y up, z south);
//   obj  Wavefront OBJ + MTL (one group per mesh named like the glb node and part, the vertex
//        colours as the common "v x y z r g b" extension, materials with the fixed colours;
//        frame 0);
//   stl  binary STL (all meshes, no colours, frame 0);
//   ply  ASCII PLY (all meshes in one, vertex colours, frame 0; assimp 5.2's binary PLY writer
//        writes more bytes per vertex than its header declares when there are colours).
// Vertex coordinates are metres relative to Scene::origin (float32 in every format), north,
// east, down. A save never damages an existing file: the files are written into a temporary
// folder next to the target and renamed over it.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/scene/scene.hpp"

namespace bhadyn::scene {

enum class ExportFormat { kGlb, kObj, kStl, kPly };
const char* export_format_name(ExportFormat f);  // "glb", "obj", "stl", "ply"
std::optional<ExportFormat> export_format_from_name(std::string_view name);
// The format of a file name's extension; InputError(field, ...) naming the accepted ones.
ExportFormat export_format_from_path(const std::filesystem::path& path, const std::string& field);

// Writes `scene` to `path` (and, for obj, the .mtl beside it). Returns the files written.
// InputError("-o", ...) when the folder is missing or not writable or assimp fails.
std::vector<std::filesystem::path> export_scene(const Scene& scene,
                                                const std::filesystem::path& path,
                                                ExportFormat format);

}  // namespace bhadyn::scene

// bhadyn export-3d CASE --state statics|undeformed|mode N|forced RPM -o FILE: the BHA in the hole
// as a 3D scene (scene/scene.hpp), written through assimp (glb, obj, stl, ply).

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/modal.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/scene/export.hpp"
#include "bhadyn/scene/scene.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct Export3dCli {
  CommonOptions common;
  std::vector<std::string> state;
  std::string format;
  std::string colour = "moment";
  std::string output;
  double exaggeration = 1.0;
  int frames = 12;
  bool to_surface = false;
};

double number_of(const std::string& text, const std::string& what) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError("--state", "expected " + what + ", got '" + text + "'");
}

scene::ColourField colour_field(const std::string& name) {
  if (name == "moment") return scene::ColourField::kBendingMoment;
  if (name == "side-force") return scene::ColourField::kSideForce;
  if (name == "stress") return scene::ColourField::kStress;
  throw InputError("--colour", "expected moment, side-force or stress, got '" + name + "'");
}

// The scene of the requested state; a failed analysis leaves `failure` set and an empty scene.
scene::Scene build(const Export3dCli& cli, const model::Study& study, const scene::SceneOptions& so,
                   SolveReport& failure) {
  const std::string& state = cli.state.at(0);
  const std::size_t want = state == "mode" || state == "forced" ? 2 : 1;
  if (cli.state.size() != want)
    throw InputError("--state", "'" + state + "' takes " + std::to_string(want - 1) +
                                    " value(s): statics | undeformed | mode N | forced RPM");
  pro::StaticsOptions statics = pro::StaticsOptions::from_study(study);
  if (cli.to_surface) statics.model_length = -1.0;
  if (state == "undeformed") {
    statics.validate();
    return scene::undeformed_scene(pro::StaticModel(study, statics), study, so);
  }
  if (state == "statics") {
    const study::Result r = study::run("statics", study, statics);
    const auto& s = r.get<pro::StaticsResult>();
    if (!s.report.ok()) failure = s.report;
    return s.report.ok() ? scene::statics_scene(s, study, so) : scene::Scene{};
  }
  if (state == "mode") {
    const double n = number_of(cli.state[1], "a mode number (1, 2, ...)");
    if (n < 1 || n != static_cast<int>(n))
      throw InputError("--state", "mode number must be a whole number from 1, got " + cli.state[1]);
    pro::ModalOptions mo = pro::ModalOptions::from_study(study);
    mo.statics = statics;
    const study::Result r = study::run("modal", study, mo);
    const auto& m = r.get<pro::ModalResult>();
    if (!m.report.ok()) failure = m.report;
    return m.report.ok() ? scene::mode_scene(m, static_cast<int>(n), study, so) : scene::Scene{};
  }
  if (state == "forced") {
    const double rpm = number_of(cli.state[1], "a string speed in rpm");
    if (!(rpm > 0.0))
      throw InputError("--state", "forced needs an rpm above 0, got " + cli.state[1]);
    pro::ForcedOptions fo = pro::ForcedOptions::from_study(study);
    fo.rpm = model::Range{rpm * units::kRpm, rpm * units::kRpm, 0};
    fo.keep_profiles = true;
    if (cli.to_surface) fo.statics.model_length = -1.0;
    if (pro::forced_excitations(study, fo).empty())
      throw InputError("--state", std::string("forced: ") + pro::kNothingExcites);
    const study::Result r = study::run("forced", study, fo);
    const auto& f = r.get<pro::ForcedResult>();
    if (!f.report.ok() || f.points.empty() || !f.points.front().ok()) {
      failure = f.report;
      if (failure.ok()) {
        failure.status = SolveStatus::kNotConverged;
        failure.message = f.points.empty() ? "no sweep point" : f.points.front().message;
      }
      return scene::Scene{};
    }
    return scene::forced_scene(f, study, so);
  }
  throw InputError("--state",
                   "expected statics, undeformed, mode N or forced RPM, got '" + state + "'");
}

int run_export3d(const Export3dCli& cli) {
  const std::filesystem::path output = cli.output;
  const scene::ExportFormat format =
      cli.format.empty()
          ? scene::export_format_from_path(output, "-o")
          : scene::export_format_from_name(cli.format).value_or(scene::ExportFormat::kGlb);
  if (!cli.format.empty() && !scene::export_format_from_name(cli.format))
    throw InputError("--format", "expected glb, obj, stl or ply, got '" + cli.format + "'");
  scene::SceneOptions so;
  so.exaggeration = cli.exaggeration;
  so.colour = colour_field(cli.colour);
  so.frame_count = cli.frames;
  so.validate();
  const model::Study study = load_case(cli.common);
  SolveReport failure;
  const scene::Scene s = build(cli, study, so, failure);
  if (!failure.ok()) {
    std::cerr << "export-3d: " << status_name(failure.status) << ": " << failure.message << "\n";
    return kExitNumerical;
  }
  const auto files = scene::export_scene(s, output, format);
  long vertices = 0, triangles = 0;
  for (const auto& m : s.meshes) {
    vertices += m.vertex_count();
    triangles += m.triangle_count();
  }
  nlohmann::json j;
  j["format"] = scene::export_format_name(format);
  for (const auto& f : files)
    j["files"].push_back(f.string());
  j["meshes"] = s.meshes.size();
  j["nodes"] = s.nodes.size();
  j["vertices"] = vertices;
  j["triangles"] = triangles;
  j["frames"] = s.frame_count();
  for (const auto& [key, value] : s.metadata)
    j["metadata"][key] = value;
  if (cli.common.json_path != "-") {
    for (const auto& f : files)
      std::cout << "export-3d: wrote " << f.string() << "\n";
    std::cout << "export-3d: " << s.meshes.size() << " meshes, " << vertices << " vertices, "
              << triangles << " triangles, " << s.frame_count() << " frame(s)\n"
              << s.title() << "\n";
  }
  write_json_output(cli.common, j.dump(2));
  return kExitOk;
}

const Registrar registrar{Command{
    "export-3d",
    "The BHA in the hole as a 3D scene (undeformed, statics, a mode, forced): glb, obj, stl, ply",
    90, [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<Export3dCli>();
      add_common_options(cmd, cli->common, false);
      cmd.add_option("--state", cli->state, "statics | undeformed | mode N | forced RPM")
          ->required()
          ->expected(1, 2);
      cmd.add_option("-o,--output", cli->output, "File to write (.glb, .obj, .stl, .ply)")
          ->required();
      cmd.add_option("--format", cli->format, "glb | obj | stl | ply (default: from -o)");
      cmd.add_option("--exaggeration", cli->exaggeration,
                     "Radial exaggeration: lateral displacement from the hole axis x this");
      cmd.add_option("--colour", cli->colour, "moment | side-force | stress (statics, forced)");
      cmd.add_option("--frames", cli->frames, "Frames over one period (mode, forced)");
      cmd.add_flag("--to-surface", cli->to_surface, "Model the whole string up to surface");
      return [cli] { return run_export3d(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app

// The analyses behind a 3D view state (scene_view.hpp, solve_scene_view): statics, modal, or the
// forced response at one string speed, each with the case file's options through the study layer.
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/modal.hpp"
#include "bhadyn/render/scene_view.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::render {

namespace {

std::string failure(const char* what, const SolveReport& report) {
  return std::string(what) + ": " + status_name(report.status) + ": " + report.message;
}

}  // namespace

std::unique_ptr<SceneView> solve_scene_view(const model::Study& study, const SceneState& state,
                                            std::string& error) {
  const pro::StaticsOptions statics = pro::StaticsOptions::from_study(study);
  if (state.kind == SceneState::Kind::kStatics) {
    const study::Result r = study::run("statics", study, statics);
    auto s = std::make_shared<pro::StaticsResult>(r.get<pro::StaticsResult>());
    if (!s->report.ok()) {
      error = failure("statics", s->report);
      return nullptr;
    }
    return std::make_unique<SceneView>(s, study);
  }
  if (state.kind == SceneState::Kind::kMode) {
    pro::ModalOptions mo = pro::ModalOptions::from_study(study);
    mo.statics = statics;
    const study::Result r = study::run("modal", study, mo);
    auto m = std::make_shared<pro::ModalResult>(r.get<pro::ModalResult>());
    if (!m->report.ok()) {
      error = failure("modal", m->report);
      return nullptr;
    }
    const int count = static_cast<int>(m->modes.size());
    if (state.mode < 1 || state.mode > count)
      throw InputError(
          "mode", "expected 1 to " + std::to_string(count) + ", got " + std::to_string(state.mode));
    const std::shared_ptr<const pro::StaticsResult> s(m, &m->statics);
    const int n = state.mode;
    return std::make_unique<SceneView>(s, study, [m, n, study](const scene::SceneOptions& o) {
      return scene::mode_scene(*m, n, study, o);
    });
  }
  if (!(state.rpm > 0.0)) throw InputError("rpm", "forced needs a string speed above 0 rpm");
  pro::ForcedOptions fo = pro::ForcedOptions::from_study(study);
  fo.rpm = model::Range{state.rpm * units::kRpm, state.rpm * units::kRpm, 0};
  fo.keep_profiles = true;
  if (pro::forced_excitations(study, fo).empty())
    throw InputError("rpm", std::string("forced: ") + pro::kNothingExcites);
  const study::Result r = study::run("forced", study, fo);
  auto f = std::make_shared<pro::ForcedResult>(r.get<pro::ForcedResult>());
  if (!f->report.ok() || f->points.empty() || !f->points.front().ok()) {
    error = !f->report.ok()     ? failure("forced", f->report)
            : f->points.empty() ? std::string("forced: no sweep point")
                                : "forced: " + f->points.front().message;
    return nullptr;
  }
  const std::shared_ptr<const pro::StaticsResult> s(f, &f->statics);
  return std::make_unique<SceneView>(s, study, [f, study](const scene::SceneOptions& o) {
    return scene::forced_scene(*f, study, o);
  });
}

}  // namespace bhadyn::render

#pragma once
// 3D view: the 3D static solution of the open study as the BHA in the hole (render::SceneView):
// orbit (left drag), pan (right drag), zoom (wheel), preset views, the radial exaggeration, and
// the cross-section at a chosen depth (docs/gui.md, "3D view").

#include "bhadyn/gui/app.hpp"

namespace bhadyn::gui {

void draw_3d_view_panel(App& app);

}  // namespace bhadyn::gui

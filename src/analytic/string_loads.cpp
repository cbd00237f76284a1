#include "bhadyn/analytic/string_loads.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/trajectory.hpp"

namespace bhadyn::analytic {

std::vector<SectionLoads> string_loads(const model::Study& study, double spacing) {
  BHADYN_ASSERT(spacing > 0.0, "sample spacing " << spacing);
  const double bit_md = model::bit_depth(study);
  const model::StringLayout layout = model::layout_string(study.bha, study.drill_string, bit_md);
  const model::Trajectory trajectory(study.wellbore.survey);
  const auto tvd = [&](double md) { return trajectory.at(md).position.z(); };
  std::vector<SectionLoads> out;
  double weight_below_section = 0.0;  // [N] W at the section's lower end
  for (const model::PlacedComponent& p : layout.placed) {
    const model::Component& c = *p.component;
    SectionLoads s;
    s.name = c.name;
    s.component_index = p.index;
    s.bottom = p.bottom;
    s.top = p.top;
    s.properties = model::section_properties(c, study.fluid.density);
    if (c.tool_joint && c.tool_joint->od > 0.0) s.tool_joint_od = c.tool_joint->od;
    s.contact_radius = model::contact_radius(c);
    const int n = std::max(1, static_cast<int>(std::ceil((p.top - p.bottom) / spacing)));
    const double md_bottom = bit_md - p.bottom;
    const double tvd_bottom = tvd(md_bottom);
    for (int i = 0; i <= n; ++i) {
      const double x = p.bottom + (p.top - p.bottom) * i / n;
      LoadSample ls;
      ls.distance_from_bit = x;
      ls.md = bit_md - x;
      const model::TrajectoryPoint tp = trajectory.at(ls.md);
      ls.inclination = tp.inclination;
      const model::HoleSection* h = model::hole_section_at(study.wellbore, ls.md);
      ls.hole_diameter = h ? h->diameter : 0.0;
      ls.weight_below =
          weight_below_section + s.properties.buoyed_weight * (tvd_bottom - tp.position.z());
      s.samples.push_back(ls);
    }
    weight_below_section = s.samples.back().weight_below;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace bhadyn::analytic

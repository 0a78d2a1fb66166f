#pragma once
// The `highlight` parameter render.stick and render.four_pane share: model links named by
// their two landmarks (`[[left_hip, left_knee], [left_knee, left_ankle]]`), checked against
// the body model (did-you-mean for a landmark or a link), and marked in a picture's link
// list so they are drawn thicker in the highlight colour with a legend entry.
#include <string>
#include <utility>
#include <vector>

#include <kinelab/data/body_model.hpp>
#include <kinelab/data/points3d.hpp>
#include <kinelab/params.hpp>

#include "body_lines.hpp"

namespace kinelab_draw {

/// A highlighted link: its two landmarks as written.
using LinkName = std::pair<std::string, std::string>;

/// The declaration of `highlight` (default: none).
kinelab::ParamSpec highlight_param_spec();

/// The checked `highlight` list: every entry a pair of landmarks of `model` joined by one of
/// its links (either order). Throws kinelab::ParamError at `highlight` with a did-you-mean.
std::vector<LinkName> parse_highlight(const kinelab::Params& params, const kinelab::BodyModel& model);

/// Marks the links of `links` that `highlight` names (ColumnLink::highlighted).
void mark_highlighted(const kinelab::Points3D& points, const std::vector<LinkName>& highlight,
                      std::vector<ColumnLink>& links);

/// The legend's names of the links: "left_hip–left_knee", one a link.
std::vector<std::string> highlight_names(const std::vector<LinkName>& highlight);

}  // namespace kinelab_draw

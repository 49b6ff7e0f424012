// render/detail/figure — what the 2D figures share: the scale of a figure against the 1000 × 750
// design size, the standard axes box and printf-style number text.
#pragma once

#include <string>

#include "render/detail/canvas.hpp"
#include "render/render.hpp"

namespace uavplan::render::detail {

/// True for the paper's radio (free space, isotropic stations): coverage is eq. 1's disc per
/// station and the coverage map shows the SNR. Otherwise coverage is a probability (SPEC "Radio
/// models") or a sector pattern, with no closed-form range: the coverage map shows the best
/// station's p and the 3D views outline the covered raster instead of drawing eq. 1 rings.
bool paper_radio(const mission::Mission& m);

/// Scale of the figure's fonts and margins: 1 at 1000 × 750 px.
double fig_scale(const FigureOptions& o);

/// Standard axes box: room for tick labels and axis labels left/bottom, title on top.
Axes standard_axes(const FigureOptions& o, double right_extra = 0.0);

/// printf(f, v) as a string (up to 95 characters).
std::string fmt(const char* f, double v);

}  // namespace uavplan::render::detail

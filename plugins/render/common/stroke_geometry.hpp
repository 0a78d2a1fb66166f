#pragma once
// The outlines the CPU rasteriser fills for Context2D's strokes and round shapes: a line of
// width w as its butt-capped rectangle (as VTK's OpenGL device draws wide lines: one quad a
// segment, no caps beyond the ends, no joins), and ellipses and arcs as polygons whose
// chords stay within 0.01 px of the curve.
#include <vector>

#include "coverage_raster.hpp"

namespace kinelab_draw {

/// Adds the rectangle of the segment a-b, `width_px` wide, centred on it, ends cut square
/// at a and b. A segment of zero length adds nothing.
void add_segment(CoverageRaster& raster, double ax, double ay, double bx, double by, double width_px);

/// Points (x, y pairs appended to `xy`) on the ellipse of centre (cx, cy) and radii rx, ry
/// from `start_deg` to `stop_deg` (counter-clockwise, y up), both ends included.
void arc_points(double cx, double cy, double rx, double ry, double start_deg, double stop_deg, std::vector<double>& xy);

}  // namespace kinelab_draw

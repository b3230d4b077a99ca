#pragma once
// The 3-D trajectory view of the HTML report (internal to ocpaudit_reports): a
// Vega specification (Vega-Lite draws no 3-D scene) of a rotatable orthographic
// projection that Vega computes itself. Two signals, azimuth and elevation (deg),
// are bound to sliders and driven by dragging the view; formula transforms
// project every data row's x, y, z (DU, ecliptic frame) on the screen:
//   h = x cos A - y sin A,  y' = x sin A + y cos A,
//   v = z cos E + y' sin E,  depth (toward the viewer) = z sin E - y' cos E,
// so elevation 90 is the x-y ecliptic view and azimuth 0, elevation 0 the x-z
// side view. Drawn: each interpolant's propagation (lines, coloured as in the
// planar views), the nodes (points, fainter the farther), the knots (orange
// diamonds, swingby bodies in their tooltips), the bodies' orbits (grey dashed,
// named), the Sun and an x, y, z tripod; one scale per DU on both screen axes,
// wide enough for every row at any rotation.

#include "html_page.hpp"

#include "ocpaudit/audit/plot_data.hpp"

namespace ocpaudit::detail {

/// The 3-D view of @p plots (whose positions are filled: plot_section::geometry),
/// id "trajectory-3d"; expected is the rows of every data set it draws (path
/// samples, nodes, knots, orbit samples, one label per body, the Sun, the
/// tripod's three rules and three labels).
[[nodiscard]] html_chart orbit_view_chart(const plot_section& plots);

} // namespace ocpaudit::detail

#pragma once
/// @file
/// Internal to the optimizer library: one barycentric Lagrange interpolant through a
/// segment's states and costates (columns 0 .. nx - 1 the states, nx .. 2 nx - 1 the
/// costates), as the knot placement (switch_knots.cpp) and the warm starts on a new
/// mesh (mesh_tools.cpp) sample them. The caller checks that the costates are there.

#include "ocpaudit/optimizer/pseudospectral.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <utility>

namespace ocpaudit::optimizer {

inline barycentric_lagrange states_and_costates(const ps_phase_result& segment)
{
    Eigen::MatrixXd values(segment.time.size(), segment.states.cols() + segment.costates.cols());
    values << segment.states, segment.costates;
    return {segment.time, std::move(values)};
}

} // namespace ocpaudit::optimizer

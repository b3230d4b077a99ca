#pragma once
// Test solutions with exactly known properties.

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <cmath>
#include <string>

namespace ocpaudit::testing {

/// The minimum-time Earth-Mars flyby extremal, beta = 0.17 (thesis III.D.1.a),
/// sampled at n = 16 or 40 LGL nodes: the committed reference file
/// cases/earth_mars_flyby/flyby_<n>.h5 that producers/generator reproduces (states,
/// steering-law controls, costates with H = 1 + lambda.f = 0 to 1e-13).
inline solution flyby_extremal(int n)
{
    return read_solution_in_process(std::string(OCPAUDIT_SOURCE_DIR) + "/cases/earth_mars_flyby/flyby_"
                                    + std::to_string(n) + ".h5");
}

/// A circular Keplerian orbit (beta = 0: the sail is off) of radius a over
/// [0, tf] at n LGL nodes, with no costates. Its node states are exact.
inline solution kepler_circular(int n, double a, double tf)
{
    solution sol;
    sol.source = "kepler_circular";
    sol.model = sail2d_polar::model_id;
    sol.cost = cost_kind::mayer;
    sol.parameters = {{"beta", 0.0}, {"mu", 1.0}};
    phase ph;
    ph.time = lgl_times(n, 0.0, tf);
    ph.states.resize(n, 4);
    const double v = 1.0 / std::sqrt(a), w = v / a;
    for (int i = 0; i < n; ++i) ph.states.row(i) << a, w * ph.time(i), 0.0, v;
    ph.controls = Eigen::MatrixXd::Constant(n, 1, 0.3);
    sol.phases.push_back(std::move(ph));
    return sol;
}

} // namespace ocpaudit::testing

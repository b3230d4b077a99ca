#pragma once
// Hand-built cases and solutions for the case-definition tests.

#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/solution.hpp"

#include <string>

namespace ocpaudit::test {

/// A three-node sail2d-polar solution; every number is exact in binary.
inline solution three_node_solution()
{
    solution sol;
    sol.source = "hand.h5";
    sol.model = "sail2d-polar";
    sol.cost = cost_kind::minimum_time;
    sol.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    phase ph;
    ph.time = Eigen::Vector3d(0.25, 1.0, 2.5);
    ph.states.resize(3, 4);
    ph.states << 1.0, 0.0, 0.0, 1.0,     //
        1.25, 0.5, 0.125, 0.875,         //
        1.5, 2.0, -0.0625, 0.75;
    ph.controls = Eigen::MatrixXd::Zero(3, 1);
    sol.phases.push_back(ph);
    return sol;
}

/// The JSON of a minimal valid case, with @p constraints spliced into /events/constraints.
inline std::string case_json(const std::string& constraints, const std::string& extra = "")
{
    return R"({
  "name": "hand",
  "description": "hand-built",
  "model": {"id": "sail2d-polar", "parameters": {"beta": 0.17, "mu": 1.0}},
  "cost": "minimum-time",
  "bodies": [{"name": "earth", "a": 1.0}, {"name": "mars", "a": 1.5}],
  "constants": {"k": 0.5},
  "events": {"tolerance": 0.25, "propagated_tolerance": 0.125, "constraints": [)" +
           constraints + R"(]},)" + extra + R"(
  "solutions": [{"file": "x.h5", "expected": {"verdict": "pass"}}]
})";
}

inline case_definition hand_case(const std::string& constraints, const std::string& extra = "")
{
    return parse_case(case_json(constraints, extra), "hand.json", "/cases/hand");
}

} // namespace ocpaudit::test

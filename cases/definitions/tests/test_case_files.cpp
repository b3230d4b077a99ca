// The repository's case files (cases/<case>/case.json) state the boundary
// conditions of Stevens 2002: Table 2 (Earth-Mars flyby and rendezvous) and
// Table 3 (Mars-Earth rendezvous), circular coplanar orbits of radius
// a_earth = 1 DU and a_mars = 1.524 DU, circular speed sqrt(mu / a), beta = 0.17.
// Oracle: a solution whose endpoints are those circular states passes every
// event exactly; moving one endpoint component by twice the tolerance fails it.

#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/cases/load_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace ocpaudit {
namespace {

struct case_file {
    std::string folder;
    double a_departure;
    double a_arrival;
    bool rendezvous;
};

void PrintTo(const case_file& f, std::ostream* os) { *os << f.folder; }

class repository_case : public ::testing::TestWithParam<case_file> {
protected:
    case_definition load() const
    {
        return load_case(std::filesystem::path(OCPAUDIT_CASES_DIR) / GetParam().folder / "case.json");
    }

    /// Two nodes: departure circular state at t = 0, arrival circular state at t = 3.
    solution endpoints() const
    {
        const auto& f = GetParam();
        solution sol;
        sol.source = "endpoints.h5";
        sol.model = "sail2d-polar";
        sol.parameters = {{"beta", 0.17}, {"mu", 1.0}};
        phase ph;
        ph.time = Eigen::Vector2d(0.0, 3.0);
        ph.states.resize(2, 4);
        ph.states << f.a_departure, 0.0, 0.0, std::sqrt(1.0 / f.a_departure), //
            f.a_arrival, 2.5, 0.0, std::sqrt(1.0 / f.a_arrival);
        ph.controls = Eigen::MatrixXd::Zero(2, 1);
        sol.phases.push_back(ph);
        return sol;
    }
};

TEST_P(repository_case, declares_the_thesis_problem)
{
    const auto c = load();
    EXPECT_EQ(c.name, GetParam().folder);
    EXPECT_EQ(c.model, "sail2d-polar");
    EXPECT_EQ(c.parameters.at("beta"), 0.17) << "thesis: characteristic acceleration ~1 mm/s^2";
    EXPECT_EQ(c.parameters.at("mu"), 1.0) << "canonical units";
    EXPECT_EQ(c.cost, cost_kind::minimum_time);
    std::vector<std::string> names;
    for (const auto& e : c.events) names.push_back(e.name);
    std::vector<std::string> expected{"r_0", "theta_0", "u_0", "v_0", "r_f"};
    if (GetParam().rendezvous) expected.insert(expected.end(), {"u_f", "v_f"});
    EXPECT_EQ(names, expected) << "flyby: final theta, u, v free; rendezvous: final theta free";
    EXPECT_EQ(c.events[4].lower, GetParam().a_arrival);
    EXPECT_EQ(c.events[4].upper, GetParam().a_arrival);
    EXPECT_FALSE(c.solutions.empty());
    EXPECT_FALSE(c.event_note.empty()) << "every tolerance states its reason";
}

TEST_P(repository_case, circular_endpoints_meet_every_event)
{
    const auto c = load();
    const auto sol = endpoints();
    const Eigen::VectorXd final_state = sol.phases[0].states.row(1).transpose();
    for (const auto& r : check_case(c, sol, final_state)) {
        EXPECT_EQ(r.status, check_status::pass) << r.name << ": " << r.detail;
        EXPECT_EQ(r.value, 0.0) << r.name;
    }
}

TEST_P(repository_case, each_endpoint_component_off_by_twice_the_tolerance_fails)
{
    const auto c = load();
    for (Eigen::Index node : {0, 1}) {
        for (Eigen::Index j = 0; j < 4; ++j) {
            auto sol = endpoints();
            sol.phases[0].states(node, j) += 2.0 * c.event_tolerance;
            const std::string name = std::vector<std::string>{"r", "theta", "u", "v"}[j] + (node == 0 ? "_0" : "_f");
            const bool constrained = std::any_of(c.events.begin(), c.events.end(), [&](const auto& e) { return e.name == name; });
            bool failed = false;
            for (const auto& r : check_event_constraints(c, sol, std::nullopt))
                failed = failed || (r.name == "event:" + name && r.status == check_status::fail);
            EXPECT_EQ(failed, constrained) << name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(thesis, repository_case,
                         ::testing::Values(case_file{"earth_mars_flyby", 1.0, 1.524, false},
                                           case_file{"earth_mars_rendezvous", 1.0, 1.524, true},
                                           case_file{"mars_earth_rendezvous", 1.524, 1.0, true}),
                         [](const auto& info) { return info.param.folder; });

} // namespace
} // namespace ocpaudit

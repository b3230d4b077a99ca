#include "ocpaudit/checks/check_registry.hpp"

#include "ocpaudit/checks/checks.hpp"

#include <utility>

namespace ocpaudit {

// NOTE: the registration list, one line per node check, in the order run_audit
// runs them and the reports list them. CHECK(x) calls `check_definition
// x_check()`, defined in the check's own file.
#define OCPAUDIT_NODE_CHECKS(CHECK)                                                                                    \
    CHECK(feasibility)                                                                                                 \
    CHECK(control_bounds)                                                                                              \
    CHECK(costate_reconstruction)                                                                                      \
    CHECK(hamiltonian_spread)                                                                                          \
    CHECK(hamiltonian_zero)                                                                                            \
    CHECK(hamiltonian_file)                                                                                            \
    CHECK(second_order)                                                                                                \
    CHECK(steering_law)                                                                                                \
    CHECK(adjoint)

#define OCPAUDIT_DECLARE_CHECK(x) check_definition x##_check();
OCPAUDIT_NODE_CHECKS(OCPAUDIT_DECLARE_CHECK)
#undef OCPAUDIT_DECLARE_CHECK

const std::vector<check_definition>& node_checks()
{
#define OCPAUDIT_MAKE_CHECK(x) x##_check(),
    static const std::vector<check_definition> checks{OCPAUDIT_NODE_CHECKS(OCPAUDIT_MAKE_CHECK)};
#undef OCPAUDIT_MAKE_CHECK
    return checks;
}

const std::vector<threshold_definition>& registered_thresholds()
{
    static const std::vector<threshold_definition> all = [] {
        std::vector<threshold_definition> out;
        for (const auto& c : node_checks())
            for (const auto& t : c.thresholds) out.push_back(t);
        return out;
    }();
    return all;
}

const threshold_definition* find_threshold_definition(const std::string& name)
{
    for (const auto& t : registered_thresholds())
        if (t.name == name) return &t;
    return nullptr;
}

double node_check_context::threshold(const std::string& name) const { return get_threshold(settings.thresholds, name); }

} // namespace ocpaudit

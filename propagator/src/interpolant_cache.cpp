#include "ocpaudit/propagator/interpolant_cache.hpp"

#include <algorithm>

namespace ocpaudit {

const control_interpolant& interpolant_cache::get(const phase& ph, interpolant_kind kind)
{
    // NOTE: a linear search: an audit holds a few kinds per phase, and a get
    // happens per phase and check, not per right-hand side.
    const auto found = std::find_if(m_entries.begin(), m_entries.end(),
                                    [&](const entry& e) { return e.ph == &ph && e.kind == kind; });
    if (found != m_entries.end()) return *found->controls;
    m_entries.push_back({&ph, kind, make_control_interpolant(kind, ph, *m_model)});
    return *m_entries.back().controls;
}

} // namespace ocpaudit

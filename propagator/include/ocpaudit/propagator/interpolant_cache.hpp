#pragma once
/// @file
/// The control interpolants of one audit, each made once: an audit flies the
/// same phase with the same reconstruction in several places (every integrator,
/// the feasibility witnesses, control_bounds, adjoint), and making one costs
/// more than a propagation for the steering law (its flat-Hamiltonian edges).

#include "ocpaudit/propagator/interpolant.hpp"

#include <memory>
#include <vector>

namespace ocpaudit {

class interpolant_cache {
public:
    /// @p m must outlive the cache (the steering interpolant keeps a reference).
    explicit interpolant_cache(const model& m) : m_model(&m) {}

    /// make_control_interpolant(kind, ph, model) on the first call for this
    /// phase object and kind; the same object on every later one. The phase is
    /// keyed by its address: it must outlive the cache and not change.
    /// @throws as make_control_interpolant (nothing is kept then).
    /// NOTE: the interpolants keep a memo (interpolant.hpp), so a cache, like
    /// its interpolants, must not be used from two threads at once.
    [[nodiscard]] const control_interpolant& get(const phase& ph, interpolant_kind kind);

private:
    struct entry {
        const phase* ph;
        interpolant_kind kind;
        std::unique_ptr<control_interpolant> controls;
    };
    const model* m_model;
    std::vector<entry> m_entries;
};

} // namespace ocpaudit

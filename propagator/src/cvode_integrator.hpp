#pragma once
// Internal: built by make_integrator (integrator_factory.cpp).

#include "ocpaudit/propagator/integrator.hpp"
#include "small_nvector.hpp"

namespace ocpaudit::detail {

class cvode_integrator final : public integrator {
public:
    /// @p vectors: the N_Vector the solver works on and, for BDF, its dense
    /// linear solver: small_nvector and small_dense_solver, or nvector_serial and
    /// SUNLinSol_Dense (only in the tests that compare the two).
    explicit cvode_integrator(const integrator_settings& settings, nvector_kind vectors = nvector_kind::small)
        : m_settings(settings), m_vectors(vectors)
    {
    }
    [[nodiscard]] const integrator_settings& settings() const override { return m_settings; }
    [[nodiscard]] integration_result integrate(const rhs_function& rhs, std::span<const double> y0,
                                               std::span<const double> times) const override;

private:
    integrator_settings m_settings;
    nvector_kind m_vectors;
};

} // namespace ocpaudit::detail

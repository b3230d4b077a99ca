#pragma once
// Internal: built by make_integrator (integrator_factory.cpp).

#include "ocpaudit/propagator/integrator.hpp"

namespace ocpaudit::detail {

class arkode_integrator final : public integrator {
public:
    explicit arkode_integrator(const integrator_settings& settings) : m_settings(settings) {}
    [[nodiscard]] const integrator_settings& settings() const override { return m_settings; }
    [[nodiscard]] integration_result integrate(const rhs_function& rhs, std::span<const double> y0,
                                               std::span<const double> times) const override;

private:
    integrator_settings m_settings;
};

} // namespace ocpaudit::detail

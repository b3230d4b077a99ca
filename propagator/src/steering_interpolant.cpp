#include "control_interpolants.hpp"

#include <array>

namespace ocpaudit::detail {

namespace {

class steering_interpolant final : public control_interpolant {
public:
    steering_interpolant(const phase& ph, const model& m)
        : m_costates(ph.time, *ph.costates), m_model(&m), m_t0(ph.t0()), m_tf(ph.tf()),
          m_nx(static_cast<std::size_t>(m.nx()))
    {
    }
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::steering; }
    void evaluate(double t, std::span<const double> x, std::span<double> u) const override
    {
        std::array<double, max_stack_components> lambda; // the first nx entries are written below
        const std::span<double> lambda_view(lambda.data(), m_nx);
        m_costates.evaluate(clamp_time(t, m_t0, m_tf), lambda_view);
        m_model->optimal_control(x, lambda_view, u);
    }

private:
    barycentric_lagrange m_costates;
    const model* m_model;
    double m_t0;
    double m_tf;
    std::size_t m_nx;
};

} // namespace

std::unique_ptr<control_interpolant> make_steering_interpolant(const phase& ph, const model& m)
{
    return std::make_unique<steering_interpolant>(ph, m);
}

} // namespace ocpaudit::detail

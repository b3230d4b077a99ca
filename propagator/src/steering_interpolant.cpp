#include "control_interpolants.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ocpaudit::detail {

namespace {

/// NOTE: where |d2H/du2| falls below this fraction of its largest node value,
/// H barely depends on the control and the law is undefined (a flyby's
/// transversality gives lambda_u(tf) = lambda_v(tf) = 0: the law's root there
/// is the ratio of two rounding errors). There the file's controls,
/// Lagrange-interpolated, are used. At 1e-6, interpolation noise of the costates
/// of ~1e-10 relative turns into at most ~1e-4 rad of steering error outside the window.
constexpr double flat_hamiltonian_fraction = 1e-6;

/// Frobenius norm of d2H/du2 at (x, u, lambda).
double curvature(const model& m, std::span<const double> x, std::span<const double> u,
                 std::span<const double> lambda)
{
    std::array<double, max_stack_components> hess{};
    const auto nu = static_cast<std::size_t>(m.nu());
    const std::span<double> h(hess.data(), nu * nu);
    m.hamiltonian_hessian_u(x, u, lambda, h);
    double sum = 0.0;
    for (double v : h) sum += v * v;
    return std::sqrt(sum);
}

class steering_interpolant final : public control_interpolant {
public:
    steering_interpolant(const phase& ph, const model& m)
        : m_costates(ph.time, *ph.costates), m_controls(ph.time, ph.controls), m_model(&m), m_t0(ph.t0()),
          m_tf(ph.tf()), m_nx(static_cast<std::size_t>(m.nx())), m_nu(static_cast<std::size_t>(m.nu()))
    {
        std::array<double, max_stack_components> x{}, u{}, l{};
        double largest = 0.0;
        for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
            for (std::size_t k = 0; k < m_nx; ++k) {
                x[k] = ph.states(i, static_cast<Eigen::Index>(k));
                l[k] = (*ph.costates)(i, static_cast<Eigen::Index>(k));
            }
            for (std::size_t k = 0; k < m_nu; ++k) u[k] = ph.controls(i, static_cast<Eigen::Index>(k));
            largest = std::max(largest, curvature(m, {x.data(), m_nx}, {u.data(), m_nu}, {l.data(), m_nx}));
        }
        m_flat = flat_hamiltonian_fraction * largest;
    }
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::steering; }
    void evaluate(double t, std::span<const double> x, std::span<double> u) const override
    {
        std::array<double, max_stack_components> lambda; // the first nx entries are written below
        const std::span<double> lambda_view(lambda.data(), m_nx);
        m_costates.evaluate(clamp_time(t, m_t0, m_tf), lambda_view);
        m_model->optimal_control(x, lambda_view, u);
        if (curvature(*m_model, x, u, lambda_view) < m_flat) m_controls.evaluate(clamp_time(t, m_t0, m_tf), u);
    }

private:
    barycentric_lagrange m_costates;
    barycentric_lagrange m_controls;
    const model* m_model;
    double m_t0;
    double m_tf;
    std::size_t m_nx;
    std::size_t m_nu;
    double m_flat = 0.0;
};

} // namespace

std::unique_ptr<control_interpolant> make_steering_interpolant(const phase& ph, const model& m)
{
    return std::make_unique<steering_interpolant>(ph, m);
}

} // namespace ocpaudit::detail

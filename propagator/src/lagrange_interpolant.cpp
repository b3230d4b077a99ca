#include "control_interpolants.hpp"

namespace ocpaudit::detail {

namespace {

class lagrange_interpolant final : public control_interpolant {
public:
    explicit lagrange_interpolant(const phase& ph) : m_lagrange(ph, ph.controls), m_t0(ph.t0()), m_tf(ph.tf()) {}
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::lagrange; }
    void evaluate(double t, std::span<const double> /*x*/, std::span<double> u) const override
    {
        m_lagrange.evaluate(clamp_time(t, m_t0, m_tf), u);
    }

private:
    phase_polynomial m_lagrange; ///< per interval of the phase's representation
    double m_t0;
    double m_tf;
};

} // namespace

std::unique_ptr<control_interpolant> make_lagrange_interpolant(const phase& ph)
{
    return std::make_unique<lagrange_interpolant>(ph);
}

} // namespace ocpaudit::detail

#include "control_interpolants.hpp"
#include "time_memo.hpp"

namespace ocpaudit::detail {

namespace {

class lagrange_interpolant final : public control_interpolant {
public:
    explicit lagrange_interpolant(const phase& ph)
        : m_lagrange(ph, ph.controls), m_t0(ph.t0()), m_tf(ph.tf()),
          m_memo(static_cast<std::size_t>(ph.controls.cols()))
    {
    }
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::lagrange; }
    void evaluate(double t, std::span<const double> /*x*/, std::span<double> u) const override
    {
        t = clamp_time(t, m_t0, m_tf);
        if (m_memo.recall(t, u)) return;
        m_lagrange.evaluate(t, u);
        m_memo.store(t, u);
    }

private:
    phase_polynomial m_lagrange; ///< per interval of the phase's representation
    double m_t0;
    double m_tf;
    mutable time_memo m_memo; ///< the controls at the last times asked
};

} // namespace

std::unique_ptr<control_interpolant> make_lagrange_interpolant(const phase& ph)
{
    return std::make_unique<lagrange_interpolant>(ph);
}

} // namespace ocpaudit::detail

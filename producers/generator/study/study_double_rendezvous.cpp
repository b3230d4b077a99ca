// ocpaudit_generator_study_double_rendezvous [phasing N|jacobian|oracle]
// The measurements behind producers/generator/README.md ("3-D double
// rendezvous"). A study, not a test: it prints, it asserts nothing.
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/generator/double_rendezvous.hpp"

#include <Eigen/SVD>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace gen = ocpaudit::generator;
using namespace ocpaudit;

namespace {

Eigen::MatrixXd jacobian(const sail3d_spherical& model, const gen::orbit_pair& orbits, const std::vector<double>& z,
                         const gen::double_rendezvous_options& o)
{
    const gen::integration_settings st;
    const auto n = static_cast<Eigen::Index>(z.size());
    Eigen::MatrixXd j(n, n);
    for (Eigen::Index c = 0; c < n; ++c) {
        auto zp = z, zm = z;
        const double h = 1e-5 * std::max(1.0, std::abs(z[static_cast<std::size_t>(c)]));
        zp[static_cast<std::size_t>(c)] += h;
        zm[static_cast<std::size_t>(c)] -= h;
        const auto rp = gen::evaluate_double_rendezvous(model, orbits, zp, o, st).residual;
        const auto rm = gen::evaluate_double_rendezvous(model, orbits, zm, o, st).residual;
        for (Eigen::Index r = 0; r < n; ++r)
            j(r, c) = (rp[static_cast<std::size_t>(r)] - rm[static_cast<std::size_t>(r)]) / (2 * h);
    }
    return j;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "phasing";
    const int steps = argc > 2 ? std::stoi(argv[2]) : 8;
    const sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const auto seed = gen::planar_double_rendezvous_seed();
    gen::double_rendezvous_options o;
    o.return_offset = seed.return_offset;
    const auto orbits0 = gen::double_rendezvous_orbits(0.0);
    const auto e0 = gen::evaluate_double_rendezvous(model, orbits0, seed.z, o, {});
    fmt::print("seed residual at c = 0: [{:.2e}]\n", fmt::join(e0.residual, ", "));
    gen::shooting_settings st;
    st.line_search = std::getenv("NO_LINE_SEARCH") == nullptr;
    if (const char* h = std::getenv("JACOBIAN_STEP")) st.jacobian_step = std::stod(h);
    if (mode == "jacobian") {
        for (double c : {0.0, 0.5, 1.0}) {
            o.return_offset = seed.return_offset * (1 - c);
            const auto j = jacobian(model, orbits0, seed.z, o);
            Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
            fmt::print("c = {}: singular values [{:.3e}]\n", c, fmt::join(svd.singularValues(), ", "));
            Eigen::JacobiSVD<Eigen::MatrixXd> full(j, Eigen::ComputeFullU | Eigen::ComputeFullV);
            for (Eigen::Index k = j.cols() - 2; k < j.cols(); ++k) {
                const Eigen::VectorXd v = full.matrixV().col(k), u = full.matrixU().col(k);
                fmt::print("  sv {:.3e} unknowns [{:.3f}]\n  residuals [{:.3f}]\n", full.singularValues()(k),
                           fmt::join(v, ", "), fmt::join(u, ", "));
            }
        }
        return 0;
    }
    std::vector<double> z = seed.z, previous;
    for (int k = 0; k <= steps; ++k) {
        o.return_offset = seed.return_offset * (1.0 - static_cast<double>(k) / steps);
        std::vector<double> guess = z;
        if (mode == "secant" && !previous.empty())
            for (std::size_t i = 0; i < z.size(); ++i) guess[i] = 2 * z[i] - previous[i];
        const auto r = gen::solve_double_rendezvous_at(model, 0.0, guess, o, true, st);
        previous = z;
        fmt::print("delta = {:.4f}: {} [{}] it {} res {:.2e} T1 {:.10f} T2 {:.10f} tf {:.10f} ({:.6f} yr) nu_m {:.6f}\n",
                   o.return_offset, r.converged ? "ok" : "FAIL", r.message, r.iterations, r.residual_norm, r.z[gen::dr::t1],
                   r.z[gen::dr::t2], r.z[gen::dr::t1] + r.z[gen::dr::t2],
                   units::tu_to_years(r.z[gen::dr::t1] + r.z[gen::dr::t2]), r.z[gen::dr::nu_mars]);
        if (!r.converged) {
            fmt::print("residual [{:.2e}]\n", fmt::join(r.residual, ", "));
            return 1;
        }
        z = r.z;
    }
    fmt::print("z: [{:.12f}]\n", fmt::join(z, ", "));
    return 0;
}

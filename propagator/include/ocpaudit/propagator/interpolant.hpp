#pragma once
/// @file
/// Control reconstruction between the nodes of one phase. Chosen at run time by
/// interpolant_kind and built by make_control_interpolant.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/node_sets.hpp"
#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

enum class interpolant_kind {
    lagrange,     ///< barycentric Lagrange per interval of the phase's representation (phase_polynomial)
    linear,       ///< piecewise linear
    pchip,        ///< Boost.Math pchip (monotone piecewise cubic Hermite)
    cubic_spline, ///< C2 cubic spline: slopes from the continuity system, evaluated by Boost.Math cubic_hermite
    steering      ///< costates interpolated as lagrange does, fed to the model's optimal_control(x, lambda)
};

[[nodiscard]] const char* to_string(interpolant_kind kind);
[[nodiscard]] std::optional<interpolant_kind> interpolant_kind_from_string(const std::string& text);
[[nodiscard]] std::vector<interpolant_kind> all_interpolant_kinds();

/// u(t, x): controls at time t, given the (propagated) state x. Only the
/// steering interpolant uses x.
class control_interpolant {
public:
    virtual ~control_interpolant() = default;
    [[nodiscard]] virtual interpolant_kind kind() const = 0;
    /// Hot path: must not allocate. The lagrange and steering interpolants keep
    /// what they computed at their last few times (a Runge-Kutta step's stages
    /// repeat times) and answer a repeated time with it, bit for bit: evaluate()
    /// writes that memo, so one object must not be evaluated from two threads
    /// at once (build one per thread).
    virtual void evaluate(double t, std::span<const double> x, std::span<double> u) const = 0;
    /// dx/dt under this control at (t, x): m.dynamics at evaluate()'s control
    /// (the default). The steering interpolant's is model::dynamics_under_law
    /// (equal within rounding). The right-hand side of a propagation of the
    /// states alone calls this. Hot path, as evaluate().
    /// @pre @p m is the model the interpolant was made with.
    virtual void dynamics(const model& m, double t, std::span<const double> x, std::span<double> dxdt) const;
};

/// The result keeps a reference to @p m (steering): @p m must outlive it.
/// @throws input_error when the phase breaks a rule of validate_phase
///         (validate_solution.hpp: times, shapes against @p m, finite values),
///         when @p kind is steering and the phase has no costates, or when
///         pchip is asked for fewer than 4 nodes.
[[nodiscard]] std::unique_ptr<control_interpolant>
make_control_interpolant(interpolant_kind kind, const phase& ph, const model& m);

/// Barycentric Lagrange interpolation (second form) of node values over nodes t_j.
class barycentric_lagrange {
public:
    barycentric_lagrange(Eigen::VectorXd nodes, Eigen::MatrixXd values); ///< values: N x m
    /// Row vector of the m interpolated components at t; exact at nodes.
    void evaluate(double t, std::span<double> out) const;
    /// Vectorised: one row per entry of @p times (an M x N weight matrix times the values).
    [[nodiscard]] Eigen::MatrixXd evaluate_many(const Eigen::VectorXd& times) const;
    [[nodiscard]] const Eigen::VectorXd& nodes() const { return m_nodes; }

private:
    Eigen::VectorXd m_nodes;
    Eigen::MatrixXd m_values;
    Eigen::VectorXd m_weights;
};

/// Node values of one phase through the polynomials its representation names
/// (core/node_sets.hpp): one barycentric polynomial over the phase, one per
/// interval of its declared or detected hp mesh (an interval's boundary nodes
/// belong to it, so it is exact at every node and continuous at the
/// boundaries), or, for nodes that are no known set, a cubic through the four
/// nearest nodes on each node interval. Outside [t0, tf] the end pieces extend.
class phase_polynomial {
public:
    phase_polynomial(const Eigen::VectorXd& time, const Eigen::MatrixXd& values, const phase_representation& r);
    /// With represent(@p ph).
    phase_polynomial(const phase& ph, const Eigen::MatrixXd& values);
    /// Hot path: no allocation.
    void evaluate(double t, std::span<double> out) const;
    [[nodiscard]] Eigen::MatrixXd evaluate_many(const Eigen::VectorXd& times) const;
    [[nodiscard]] std::size_t pieces() const { return m_pieces.size(); }
    /// The degree of the piece that evaluate(@p t) uses (its node count less one).
    [[nodiscard]] Eigen::Index degree_at(double t) const;

private:
    [[nodiscard]] std::size_t piece_at(double t) const;
    std::vector<double> m_ends;                ///< the last time of each piece
    std::vector<barycentric_lagrange> m_pieces;
};

} // namespace ocpaudit

#pragma once
/// @file
/// A dynamics model of an optimal-control problem: f(x, u), the Hamiltonian
/// H = F + lambda . f, its control derivatives, the costate dynamics and the
/// control law that minimises H (Pontryagin), and what the model declares about
/// itself (model_capabilities): its geometry, its control metric, its periodic
/// controls, whether the control enters H linearly, its units. Models are looked
/// up by the id a solution file names (see model_registry.hpp); nothing outside a
/// model's own files names one of its states: the mission checks, the chained
/// propagation and the steering-law check go through geometry() and
/// control_distance().

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

/// Largest state and control dimensions a model may have. NOTE: the hot paths
/// (right-hand sides, check scratch rows) use stack buffers of these sizes; a
/// propagation with the adjoint carries 2 nx components. make_model refuses a
/// model that exceeds them (a programming error of the model, caught by the
/// conformance suite), so no caller can overflow.
inline constexpr int max_model_states = 16;
inline constexpr int max_model_controls = 16;

/// Inertial Cartesian position and velocity, canonical units (DU, DU/TU), the
/// ecliptic frame: x towards the reference direction, z normal to the ecliptic.
struct cartesian_state {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/// Why a state is outside a model's domain (a singularity of its coordinates),
/// in the words of input_error: what was found and what was expected.
struct state_domain_violation {
    std::string found;    ///< e.g. "phi = 1.5707963 (cos phi = 6e-17)"
    std::string expected; ///< e.g. "|phi| < pi/2: sail3d-spherical is singular at the poles"
};

/// What a model declares about itself, so callers query rather than probe.
struct model_capabilities {
    /// to_cartesian() and from_cartesian() are defined: the state holds a
    /// heliocentric position and velocity (a planar model with z = 0). Without
    /// it, the mission checks and the physical jumps say "not applicable".
    bool geometry = false;
    /// Per control: its period (the bounds span one period and the two bounds
    /// are the same control, e.g. the sail edge-on at -pi/2 and +pi/2), or 0
    /// when the control is not periodic. nu entries.
    std::vector<double> control_periods;
    /// H is affine in the control (d2H/du2 = 0 everywhere): the minimum is
    /// bang-bang or singular, and Legendre-Clebsch does not apply.
    bool control_enters_linearly = false;
    /// Units of each state component for reports, nx entries (e.g. "DU", "rad", "VU").
    std::vector<std::string> state_units;
    /// Units of each control for reports, nu entries.
    std::vector<std::string> control_units;
    /// What control_distance() measures, for reports (e.g. "angle between the sail normals").
    std::string control_metric;
    /// optimal_control() reads the state (the default, and always safe). A model
    /// whose law is a function of the costates alone declares false; a caller
    /// that would evaluate a state only to feed the law may then pass NaN
    /// instead (the conformance suite holds such a law to one control for every
    /// state, NaN included).
    bool control_law_reads_state = true;
};

class model {
public:
    virtual ~model() = default;

    /// What the model declares; the same value on every call.
    [[nodiscard]] virtual const model_capabilities& capabilities() const = 0;

    [[nodiscard]] virtual const std::string& id() const = 0;
    [[nodiscard]] virtual int nx() const = 0;
    [[nodiscard]] virtual int nu() const = 0;
    /// Component names in file order (the names a solution file's @names must hold).
    [[nodiscard]] virtual const std::vector<std::string>& state_names() const = 0;
    [[nodiscard]] virtual const std::vector<std::string>& control_names() const = 0;
    [[nodiscard]] virtual const std::vector<std::string>& costate_names() const = 0;

    /// dx/dt = f(x, u). Hot path: no allocation.
    virtual void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const = 0;
    /// df/dx at (x, u), nx x nx entries, row-major (jac[i * nx + j] = df_i/dx_j). Hot path: no allocation.
    /// @return false, leaving @p jac untouched, when the model has no analytic
    ///         Jacobian (the default); callers then difference dynamics().
    virtual bool dynamics_jacobian(std::span<const double> /*x*/, std::span<const double> /*u*/,
                                   std::span<double> /*jac*/) const
    {
        return false;
    }
    /// H = F + lambda . f(x, u).
    [[nodiscard]] virtual double hamiltonian(std::span<const double> x, std::span<const double> u,
                                             std::span<const double> lambda, double running_cost) const = 0;
    /// dlambda/dt = -dH/dx.
    virtual void costate_dynamics(std::span<const double> x, std::span<const double> u,
                                  std::span<const double> lambda, std::span<double> dlambda) const = 0;
    /// dH/du, nu entries.
    virtual void hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u,
                                        std::span<const double> lambda, std::span<double> grad) const = 0;
    /// d2H/du2, nu x nu entries, row-major.
    virtual void hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u,
                                       std::span<const double> lambda, std::span<double> hess) const = 0;
    /// The control minimising H over the admissible set (the steering law).
    virtual void optimal_control(std::span<const double> x, std::span<const double> lambda,
                                 std::span<double> u) const = 0;
    /// dx/dt under the steering law: dynamics(x, u) at u = optimal_control(x,
    /// lambda) (the default computes exactly that). Hot path of a propagation
    /// under the law: no allocation. A model whose law has what the dynamics
    /// needs before it has the control (the planar sail's cos and sin before its
    /// angle) may compute it directly; it then equals the default within
    /// rounding (a few ulp of the terms of dxdt).
    virtual void dynamics_under_law(std::span<const double> x, std::span<const double> lambda,
                                    std::span<double> dxdt) const;
    /// Box bounds of the controls, nu entries each.
    virtual void control_bounds(std::span<double> lower, std::span<double> upper) const = 0;

    /// The distance between two controls at state @p x, rad: by default the
    /// largest component difference, a periodic control's taken on its circle.
    /// A model whose controls are directions overrides it with the angle between
    /// the directions they give (the sail: between its normals), so a clock angle
    /// undefined at a zero cone angle never reads as a difference.
    [[nodiscard]] virtual double control_distance(std::span<const double> x, std::span<const double> u1,
                                                  std::span<const double> u2) const;

    /// Position and velocity of state @p x. Only when capabilities().geometry;
    /// @throws std::logic_error otherwise (a caller that did not ask).
    [[nodiscard]] virtual cartesian_state to_cartesian(std::span<const double> x) const;
    /// The state at position and velocity @p c, written to @p x (nx entries).
    /// Components the geometry does not fix, and the branch of angle-like
    /// components (theta and theta + 2 pi are one place), come from
    /// @p reference: of the states at @p c, the one nearest it. Only when
    /// capabilities().geometry; @throws std::logic_error otherwise.
    virtual void from_cartesian(const cartesian_state& c, std::span<const double> reference,
                                std::span<double> x) const;

    /// Whether the model is defined at state @p x (nx entries): std::nullopt
    /// when it is, else what is wrong. validate_phase calls it on every node
    /// state, so a file with a state at a singularity of the coordinates is an
    /// input error, never a NaN in a check. The default: every finite state is
    /// in the domain.
    [[nodiscard]] virtual std::optional<state_domain_violation> outside_domain(std::span<const double> /*x*/) const
    {
        return std::nullopt;
    }

    /// A box of states where the model is regular (away from its singularities)
    /// and of the size its problems visit: where the conformance suite samples.
    virtual void typical_states(std::span<double> lower, std::span<double> upper) const = 0;
};

/// m.to_cartesian(x) for a state held as an Eigen vector (nx entries).
[[nodiscard]] inline cartesian_state cartesian_of(const model& m, const Eigen::VectorXd& x)
{
    return m.to_cartesian(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())));
}

} // namespace ocpaudit

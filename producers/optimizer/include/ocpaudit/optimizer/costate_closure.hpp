#pragma once
/// @file
/// Costates of an LGL pseudospectral solution from its NLP multipliers, with the
/// closure conditions.
///
/// The covector mapping lambda_k = -nu_k / w_k (nu: multipliers of the defects
/// D X - (Delta/2) f, w: LGL weights) turns the KKT conditions of the NLP into the
/// costate equation D lambda = -(Delta/2) (df/dx)^T lambda at the interior nodes and
/// the stationarity dH/du = 0 at every node, but at the two ends of a phase the KKT
/// condition in x only fixes the sum w_end (costate-equation residual) +/-
/// (transversality residual). The alternating polynomial P_{N-1}(tau) nearly cancels
/// in that sum (P'_{N-1} vanishes at the interior nodes and w_end P'_{N-1}(+/-1) =
/// +/-1), so the multipliers carry it almost freely (Fahroo and Ross 2001; Gong,
/// Ross and Fahroo). The closure conditions are the costate equation collocated at the
/// phase ends as well; with them the transversality conditions hold separately.
///
/// close_costates solves, in least squares, every KKT condition of the NLP (the rows
/// of the free primal variables, in the unknowns lambda of every phase and the event
/// multipliers mu) together with the closure conditions. The multiplier estimate
/// satisfies the KKT rows exactly, so the solution differs from it only along
/// directions the KKT rows barely see.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace ocpaudit::optimizer {

struct closure_phase {
    int nodes = 0;
    int defect_row = 0;               ///< first NLP row of the phase's defects (row j M + k)
    /// M: the nodes with defect rows, the first M of the N (0: all). A node without one
    /// has no multiplier (its raw costate is 0).
    int collocated = 0;
    double duration = 0.0;            ///< tf - t0
    Eigen::VectorXd weights;          ///< LGL weights
    Eigen::MatrixXd differentiation;  ///< LGL D
    Eigen::MatrixXd dfdx_first, dfdx_last; ///< nx x nx at the two end nodes
};

/// A phase `through` left out of the closure (a steering-line phase, pseudospectral.cpp)
/// between phases `from` and `to`: the costate equation carries lambda through it,
/// lambda(through, node k) = transitions[k] lambda(from, last node). Its costates are
/// not unknowns: where they enter the KKT rows kept (those of its t0 and tf, which
/// carry the Hamiltonian's scale from phase to phase), they are that product; and
/// lambda(to, first node) = transitions.back() lambda(from, last node) is a closure row
/// per component (weighted by from's last LGL weight, like its closure rows).
/// The KKT rows of `through`'s t0 and tf are kept with their costate terms replaced by
/// -H and +H at its first and last node (H = lambda . f, the carried lambda; why:
/// NOTES.md, "Primer brackets").
struct closure_link {
    int from = 0, through = 0, to = 0;
    std::vector<Eigen::MatrixXd> transitions;  ///< per node of `through`, nx x nx
    int t0_variable = -1, tf_variable = -1;    ///< `through`'s t0 and tf among the NLP variables
    Eigen::VectorXd f_first, f_last;           ///< f at `through`'s first and last node
};

struct closure_system {
    int nx = 0;
    Eigen::SparseMatrix<double> jacobian;  ///< m x n, every NLP constraint
    Eigen::VectorXd objective_gradient;    ///< n
    std::vector<bool> free_variable;       ///< n: false at an active bound (its row is dropped)
    std::vector<closure_phase> phases;
    std::vector<int> event_rows;           ///< NLP rows that are not defects
    Eigen::VectorXd multipliers;           ///< m, IPOPT's (Lagrangian objective + nu^T g)
    std::vector<closure_link> links;
};

struct closure_result {
    std::vector<Eigen::MatrixXd> raw_costates;  ///< per phase N x nx, -nu_k / w_k
    std::vector<Eigen::MatrixXd> costates;      ///< per phase N x nx, with closure
    double raw_closure_residual = 0.0;  ///< largest closure residual of the raw estimate
    double closure_residual = 0.0;      ///< the same for the closed estimate
    double kkt_residual = 0.0;          ///< largest KKT-row residual of the closed estimate
};

[[nodiscard]] closure_result close_costates(const closure_system& system);

} // namespace ocpaudit::optimizer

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
    int defect_row = 0;               ///< first NLP row of the phase's defects (row j N + k)
    double duration = 0.0;            ///< tf - t0
    Eigen::VectorXd weights;          ///< LGL weights
    Eigen::MatrixXd differentiation;  ///< LGL D
    Eigen::MatrixXd dfdx_first, dfdx_last; ///< nx x nx at the two end nodes
};

struct closure_system {
    int nx = 0;
    Eigen::SparseMatrix<double> jacobian;  ///< m x n, every NLP constraint
    Eigen::VectorXd objective_gradient;    ///< n
    std::vector<bool> free_variable;       ///< n: false at an active bound (its row is dropped)
    std::vector<closure_phase> phases;
    std::vector<int> event_rows;           ///< NLP rows that are not defects
    Eigen::VectorXd multipliers;           ///< m, IPOPT's (Lagrangian objective + nu^T g)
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

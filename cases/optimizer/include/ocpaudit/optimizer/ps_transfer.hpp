#pragma once
/// @file
/// The single-phase minimum-time transfers the pseudospectral optimizer solves
/// (Stevens 2002, Table 2): model, fixed initial state, fixed final components
/// and an initial guess.

#include <Eigen/Core>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ocpaudit::optimizer {

struct ps_transfer {
    std::string name;                          ///< e.g. "earth-mars-flyby"
    std::string model;                         ///< model id for make_model
    std::map<std::string, double> parameters;  ///< e.g. beta, mu
    Eigen::VectorXd x0;                        ///< initial state, all components fixed
    std::vector<std::pair<int, double>> final_fixed; ///< (state index, value) at tf
    /// Guess: states linear in time from x0 to guess_xf, constant control, tf.
    Eigen::VectorXd guess_xf;
    Eigen::VectorXd guess_control;
    double guess_tf = 1.0;
};

/// Earth-Mars flyby: x0 = (1, 0, 0, 1), r(tf) = 1.524; guess tf = 3, alpha = 0.5.
[[nodiscard]] ps_transfer earth_mars_flyby();
/// Earth-Mars rendezvous: also u(tf) = 0, v(tf) = 1/sqrt(1.524); guess tf = 7, alpha = 0.5.
[[nodiscard]] ps_transfer earth_mars_rendezvous();
/// By name ("earth-mars-flyby", "earth-mars-rendezvous").
/// @throws input_error for an unknown name, listing the known ones.
[[nodiscard]] ps_transfer transfer_by_name(const std::string& name);
[[nodiscard]] std::vector<std::string> transfer_names();

} // namespace ocpaudit::optimizer

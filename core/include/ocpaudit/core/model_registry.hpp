#pragma once
/// @file
/// Models by id. Adding a model is adding its file and one line in
/// model_registry.cpp; nothing in the checks names a model.

#include "ocpaudit/core/model.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ocpaudit {

/// Builds the model @p id with @p parameters (e.g. beta, mu).
/// @throws input_error naming the unknown id (with the known ones) or the
///         missing, extra or non-finite parameter; std::logic_error when the
///         model exceeds max_model_states or max_model_controls (model.hpp).
[[nodiscard]] std::unique_ptr<model> make_model(const std::string& id,
                                                const std::map<std::string, double>& parameters);

/// Ids make_model accepts.
[[nodiscard]] std::vector<std::string> model_ids();

/// What a registration declares besides the constructor: for the conformance
/// suite (tests/models), which runs one test body over every registered model.
struct model_description {
    std::string id;
    std::vector<std::string> parameters;       ///< names make_model requires
    std::map<std::string, double> example;     ///< a typical problem's parameters
    /// Parameters with the thrust off: the Kepler problem (energy and angular
    /// momentum are invariants); empty when the model has no such setting.
    std::map<std::string, double> unpowered;
};

/// Every registered model, in registration order.
[[nodiscard]] std::vector<model_description> registered_models();

} // namespace ocpaudit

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
///         missing, extra or non-finite parameter.
[[nodiscard]] std::unique_ptr<model> make_model(const std::string& id,
                                                const std::map<std::string, double>& parameters);

/// Ids make_model accepts.
[[nodiscard]] std::vector<std::string> model_ids();

} // namespace ocpaudit

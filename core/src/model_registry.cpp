#include "ocpaudit/core/model_registry.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <functional>

namespace ocpaudit {

namespace {

struct model_entry {
    std::string id;
    std::vector<std::string> parameters;
    std::function<std::unique_ptr<model>(const std::map<std::string, double>&)> make;
};

const std::vector<model_entry>& registry()
{
    static const std::vector<model_entry> entries{
        {sail2d_polar::model_id,
         {"beta", "mu"},
         [](const std::map<std::string, double>& p) {
             return std::make_unique<sail2d_polar>(p.at("beta"), p.at("mu"));
         }},
    };
    return entries;
}

} // namespace

std::unique_ptr<model> make_model(const std::string& id, const std::map<std::string, double>& parameters)
{
    for (const auto& entry : registry()) {
        if (entry.id != id) continue;
        for (const auto& name : entry.parameters) {
            const auto it = parameters.find(name);
            if (it == parameters.end())
                throw_input_error(fmt::format("/parameters/@{}", name), "no such attribute",
                                  fmt::format("parameters {} of model '{}'", entry.parameters, id));
            if (!std::isfinite(it->second))
                throw_input_error(fmt::format("/parameters/@{}", name), fmt::format("{}", it->second),
                                  "a finite number");
        }
        for (const auto& [name, value] : parameters) {
            if (std::find(entry.parameters.begin(), entry.parameters.end(), name) == entry.parameters.end())
                throw_input_error(fmt::format("/parameters/@{}", name), "an unknown parameter",
                                  fmt::format("only {} for model '{}'", entry.parameters, id));
        }
        return entry.make(parameters);
    }
    throw_input_error("/@model", fmt::format("'{}'", id), fmt::format("one of {}", model_ids()));
}

std::vector<std::string> model_ids()
{
    std::vector<std::string> ids;
    for (const auto& entry : registry()) ids.push_back(entry.id);
    return ids;
}

} // namespace ocpaudit

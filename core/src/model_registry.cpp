#include "ocpaudit/core/model_registry.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/sail2d_rate.hpp"
#include "ocpaudit/core/sail3d_spherical.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace ocpaudit {

namespace {

struct model_entry {
    model_description description;
    std::function<std::unique_ptr<model>(const std::map<std::string, double>&)> make;
};

// NOTE: one entry per model: its id, parameter names, a typical problem's
// parameters and the thrust-off ones (see model_description), and its constructor.
const std::vector<model_entry>& registry()
{
    static const std::vector<model_entry> entries{
        {{sail2d_polar::model_id, {"beta", "mu"}, {{"beta", 0.17}, {"mu", 1.0}}, {{"beta", 0.0}, {"mu", 1.0}}},
         [](const std::map<std::string, double>& p) {
             return std::make_unique<sail2d_polar>(p.at("beta"), p.at("mu"));
         }},
        {{sail3d_spherical::model_id, {"beta", "mu"}, {{"beta", 0.17}, {"mu", 1.0}}, {{"beta", 0.0}, {"mu", 1.0}}},
         [](const std::map<std::string, double>& p) {
             return std::make_unique<sail3d_spherical>(p.at("beta"), p.at("mu"));
         }},
        // NOTE: alpha_dot_max = 1 rad/TU (57 deg in 58 days) is an illustrative bound, not a thesis figure.
        {{sail2d_rate::model_id, {"beta", "mu", "alpha_dot_max"}, {{"beta", 0.17}, {"mu", 1.0}, {"alpha_dot_max", 1.0}},
          {{"beta", 0.0}, {"mu", 1.0}, {"alpha_dot_max", 1.0}}},
         [](const std::map<std::string, double>& p) {
             return std::make_unique<sail2d_rate>(p.at("beta"), p.at("mu"), p.at("alpha_dot_max"));
         }},
    };
    return entries;
}

} // namespace

std::unique_ptr<model> make_model(const std::string& id, const std::map<std::string, double>& parameters)
{
    for (const auto& e : registry()) {
        const auto& entry = e.description;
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
        auto made = e.make(parameters);
        if (made->nx() < 1 || made->nx() > max_model_states || made->nu() < 1 || made->nu() > max_model_controls)
            throw std::logic_error(fmt::format("model '{}': {} states and {} controls, at most {} and {} supported",
                                               id, made->nx(), made->nu(), max_model_states, max_model_controls));
        return made;
    }
    throw_input_error("/@model", fmt::format("'{}'", id), fmt::format("one of {}", model_ids()));
}

std::vector<std::string> model_ids()
{
    std::vector<std::string> ids;
    for (const auto& entry : registry()) ids.push_back(entry.description.id);
    return ids;
}

std::vector<model_description> registered_models()
{
    std::vector<model_description> out;
    for (const auto& entry : registry()) out.push_back(entry.description);
    return out;
}

} // namespace ocpaudit

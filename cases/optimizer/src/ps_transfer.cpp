#include "ocpaudit/optimizer/ps_transfer.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

namespace ocpaudit::optimizer {

namespace {
constexpr double beta_thesis = 0.17;
constexpr double a_earth = 1.0;
constexpr double a_mars = 1.524;
// NOTE: an honest guess, not the answer: theta grows at the mean of the two
// circular mean motions (1 and 1.524^-1.5 = 0.53), alpha = 0.5 rad throughout.
constexpr double guess_alpha = 0.5;

ps_transfer earth_mars(std::string name, double tf_guess)
{
    ps_transfer t;
    t.name = std::move(name);
    t.model = sail2d_polar::model_id;
    t.parameters = {{"beta", beta_thesis}, {"mu", 1.0}};
    t.x0 = Eigen::Vector4d(a_earth, 0.0, 0.0, 1.0 / std::sqrt(a_earth));
    const double mean_motion = 0.5 * (1.0 + std::pow(a_mars, -1.5));
    t.guess_xf = Eigen::Vector4d(a_mars, mean_motion * tf_guess, 0.0, 1.0 / std::sqrt(a_mars));
    t.guess_control = Eigen::VectorXd::Constant(1, guess_alpha);
    t.guess_tf = tf_guess;
    t.final_fixed = {{0, a_mars}};
    return t;
}
} // namespace

ps_transfer earth_mars_flyby() { return earth_mars("earth-mars-flyby", 3.0); }

ps_transfer earth_mars_rendezvous()
{
    auto t = earth_mars("earth-mars-rendezvous", 7.0);
    t.final_fixed.emplace_back(2, 0.0);
    t.final_fixed.emplace_back(3, 1.0 / std::sqrt(a_mars));
    return t;
}

std::vector<std::string> transfer_names() { return {"earth-mars-flyby", "earth-mars-rendezvous"}; }

ps_transfer transfer_by_name(const std::string& name)
{
    if (name == "earth-mars-flyby") return earth_mars_flyby();
    if (name == "earth-mars-rendezvous") return earth_mars_rendezvous();
    throw_input_error("problem", fmt::format("'{}'", name), fmt::format("one of {}", fmt::join(transfer_names(), ", ")));
}

} // namespace ocpaudit::optimizer

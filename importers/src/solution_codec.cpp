#include "solution_codec.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <climits>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace ocpaudit::detail {

namespace {

using json = nlohmann::json;
using bytes = std::vector<std::uint8_t>;

json encode_doubles(const double* data, Eigen::Index count)
{
    bytes raw(static_cast<std::size_t>(count) * sizeof(double));
    if (!raw.empty()) std::memcpy(raw.data(), data, raw.size());
    return json::binary(std::move(raw));
}

json encode_vector(const Eigen::VectorXd& v)
{
    return {{"size", v.size()}, {"data", encode_doubles(v.data(), v.size())}};
}

json encode_matrix(const Eigen::MatrixXd& m)
{
    return {{"rows", m.rows()}, {"cols", m.cols()}, {"data", encode_doubles(m.data(), m.size())}};
}

template <class T, class F>
json encode_optional(const std::optional<T>& value, F encode)
{
    return value ? encode(*value) : json(nullptr);
}

[[noreturn]] void malformed(const std::string& what)
{
    throw std::invalid_argument(what);
}

Eigen::Index checked_count(const json& j, const char* key, long limit)
{
    const auto& value = j.at(key);
    if (!value.is_number_unsigned()) malformed(fmt::format("'{}' is not a count", key));
    const auto n = value.get<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(limit)) malformed(fmt::format("'{}' = {} exceeds the limit {}", key, n, limit));
    return static_cast<Eigen::Index>(n);
}

/// An integer that fits an int. NOTE: json's get<int>() casts whatever number
/// it holds, and a float outside int's range (1e300) is undefined behaviour
/// (fuzz_reply_decoder; tests/importers/fuzz_regressions).
int checked_int(const json& j, const char* key)
{
    const auto& value = j.at(key);
    const bool fits = value.is_number_unsigned() ? value.get<std::uint64_t>() <= std::uint64_t{INT_MAX}
                      : value.is_number_integer()
                          ? value.get<std::int64_t>() >= INT_MIN && value.get<std::int64_t>() <= INT_MAX
                          : false;
    if (!fits) malformed(fmt::format("'{}' is not an integer of at most 32 bits", key));
    return static_cast<int>(value.get<std::int64_t>());
}

/// The bytes of @p count float64 values, checked before the caller allocates.
const json::binary_t& checked_doubles(const json& j, Eigen::Index count)
{
    if (!j.is_binary()) malformed("node data is not a byte string");
    const auto& raw = j.get_binary();
    const auto expected = static_cast<std::size_t>(count) * sizeof(double);
    if (raw.size() != expected) malformed(fmt::format("node data has {} bytes, expected {}", raw.size(), expected));
    return raw;
}

// NOTE: the sizes are only bounded, never compared with each other: the
// reader sends raw data, and a states matrix whose rows differ from the
// times is the file's defect, which validate_solution reports in the parent.
Eigen::VectorXd decode_vector(const json& j, long limit)
{
    const auto n = checked_count(j, "size", limit);
    const auto& raw = checked_doubles(j.at("data"), n);
    Eigen::VectorXd v(n);
    if (n != 0) std::memcpy(v.data(), raw.data(), raw.size());
    return v;
}

Eigen::MatrixXd decode_matrix(const json& j, const read_limits& limits)
{
    const auto r = checked_count(j, "rows", limits.max_nodes);
    const auto c = checked_count(j, "cols", limits.max_components);
    const auto& raw = checked_doubles(j.at("data"), r * c);
    Eigen::MatrixXd m(r, c);
    if (m.size() != 0) std::memcpy(m.data(), raw.data(), raw.size());
    return m;
}

template <class T, class F>
std::optional<T> decode_optional(const json& j, F decode)
{
    if (j.is_null()) return std::nullopt;
    return decode(j);
}

json encode_mesh(const phase_mesh& mesh)
{
    return {{"interval_start_nodes", mesh.interval_start_nodes}, {"points", to_string(mesh.points)}};
}

/// A mesh as the reader sent it: its count bounded, each entry an integer, its
/// points word known; the indices' rules are validate_solution's, in the parent.
phase_mesh decode_mesh(const json& j, long limit)
{
    const auto& starts = j.at("interval_start_nodes");
    if (!starts.is_array()) malformed("the mesh's interval starts are not a list");
    if (starts.size() > static_cast<std::size_t>(limit))
        malformed(fmt::format("the mesh has {} intervals, more than the limit {}", starts.size(), limit));
    phase_mesh mesh;
    for (const auto& s : starts) {
        if (!s.is_number_integer() || (s.is_number_unsigned() && s.get<std::uint64_t>() > std::uint64_t{INT64_MAX}))
            malformed("a mesh interval start is not a 64-bit integer");
        mesh.interval_start_nodes.push_back(s.get<Eigen::Index>());
    }
    const auto points = mesh_points_from_string(j.at("points").get<std::string>());
    if (!points) malformed("unknown mesh points");
    mesh.points = *points;
    return mesh;
}

json encode_names(const std::optional<std::vector<std::string>>& names)
{
    return names ? json(*names) : json(nullptr);
}

std::optional<std::vector<std::string>> decode_names(const json& j)
{
    if (j.is_null()) return std::nullopt;
    if (!j.is_array()) malformed("component names are not a list");
    return j.get<std::vector<std::string>>();
}

} // namespace

std::string encode_solution(const solution& sol)
{
    json phases = json::array();
    for (const auto& p : sol.phases) {
        phases.push_back({{"name", p.name},
                          {"time", encode_vector(p.time)},
                          {"states", encode_matrix(p.states)},
                          {"controls", encode_matrix(p.controls)},
                          {"costates", encode_optional(p.costates, encode_matrix)},
                          {"hamiltonian", encode_optional(p.hamiltonian, encode_vector)},
                          {"control_multipliers", encode_optional(p.control_multipliers, encode_matrix)},
                          {"state_names", encode_names(p.names.states)},
                          {"control_names", encode_names(p.names.controls)},
                          {"costate_names", encode_names(p.names.costates)},
                          {"control_multiplier_names", encode_names(p.names.control_multipliers)},
                          {"mesh", encode_optional(p.mesh, encode_mesh)}});
    }
    json knots = json::array();
    for (const auto& k : sol.knots) {
        knots.push_back({{"kind", to_string(k.kind)},
                         {"body", k.body},
                         {"delta_v", encode_optional(k.delta_v, encode_vector)}});
    }
    const json j{{"source", sol.source},   {"format_version", sol.format_version},
                 {"model", sol.model},     {"cost", to_string(sol.cost)},
                 {"producer", sol.producer}, {"parameters", sol.parameters},
                 {"static_parameters", sol.static_parameters},
                 {"phases", std::move(phases)}, {"knots", std::move(knots)}};
    const auto raw = json::to_cbor(j);
    return {raw.begin(), raw.end()};
}

solution decode_solution(const std::string& data, const read_limits& limits)
{
    try {
        const json j = json::from_cbor(data.begin(), data.end());
        solution sol;
        sol.source = j.at("source").get<std::string>();
        sol.format_version = checked_int(j, "format_version");
        sol.model = j.at("model").get<std::string>();
        const auto cost = cost_kind_from_string(j.at("cost").get<std::string>());
        if (!cost) malformed("unknown cost kind");
        sol.cost = *cost;
        sol.producer = j.at("producer").get<std::string>();
        sol.parameters = j.at("parameters").get<std::map<std::string, double>>();
        sol.static_parameters = j.at("static_parameters").get<std::map<std::string, double>>();

        const auto& phases = j.at("phases");
        if (!phases.is_array() || phases.size() > static_cast<std::size_t>(limits.max_phases))
            malformed("the phase list is not a list or longer than the limit");
        for (const auto& jp : phases) {
            phase p;
            p.name = jp.at("name").get<std::string>();
            const auto matrix = [&](const json& m) { return decode_matrix(m, limits); };
            const auto vector = [&](const json& v) { return decode_vector(v, limits.max_nodes); };
            p.time = vector(jp.at("time"));
            p.states = matrix(jp.at("states"));
            p.controls = matrix(jp.at("controls"));
            p.costates = decode_optional<Eigen::MatrixXd>(jp.at("costates"), matrix);
            p.hamiltonian = decode_optional<Eigen::VectorXd>(jp.at("hamiltonian"), vector);
            p.control_multipliers = decode_optional<Eigen::MatrixXd>(jp.at("control_multipliers"), matrix);
            p.names.states = decode_names(jp.at("state_names"));
            p.names.controls = decode_names(jp.at("control_names"));
            p.names.costates = decode_names(jp.at("costate_names"));
            p.names.control_multipliers = decode_names(jp.at("control_multiplier_names"));
            p.mesh = decode_optional<phase_mesh>(jp.at("mesh"), [&](const json& m) { return decode_mesh(m, limits.max_nodes); });
            sol.phases.push_back(std::move(p));
        }

        const auto& knots = j.at("knots");
        if (!knots.is_array() || knots.size() > static_cast<std::size_t>(limits.max_phases))
            malformed("the knot list is not a list or longer than the limit");
        for (const auto& jk : knots) {
            knot k;
            const auto kind = knot_kind_from_string(jk.at("kind").get<std::string>());
            if (!kind) malformed("unknown knot kind");
            k.kind = *kind;
            k.body = jk.at("body").get<std::string>();
            k.delta_v = decode_optional<Eigen::VectorXd>(
                jk.at("delta_v"), [&](const json& v) { return decode_vector(v, limits.max_components); });
            sol.knots.push_back(std::move(k));
        }
        return sol;
    } catch (const json::exception& e) {
        malformed(e.what());
    }
}

} // namespace ocpaudit::detail

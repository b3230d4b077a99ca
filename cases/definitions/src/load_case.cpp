#include "ocpaudit/cases/load_case.hpp"

#include "ocpaudit/checks/audit_settings.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/cases/event_functions.hpp"
#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <muParser.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace ocpaudit {

namespace {

using nlohmann::json;

/// Largest /phases a case may declare. NOTE: the solution reader's default
/// read_limits::max_phases; a solution with more cannot be read anyway.
constexpr long long max_case_phases = 10000;

/// Longest excerpt of an offending JSON value quoted in a message.
constexpr std::size_t max_excerpt = 60;

std::string excerpt(const json& j)
{
    auto text = j.dump();
    if (text.size() > max_excerpt) text = text.substr(0, max_excerpt - 3) + "...";
    return text;
}

std::string describe(const json& j) { return fmt::format("a {} ({})", j.type_name(), excerpt(j)); }

bool is_identifier(const std::string& s)
{
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(), [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; });
}

/// Walks one case document; every message names the file and the JSON pointer.
class case_reader {
public:
    explicit case_reader(std::string source) : m_source(std::move(source)) {}

    [[noreturn]] void fail(const std::string& pointer, const std::string& found, const std::string& expected) const
    {
        throw_input_error(fmt::format("{}: {}", m_source, pointer.empty() ? "/" : pointer), found, expected);
    }

    void keys(const json& obj, const std::string& pointer, const std::vector<std::string>& required,
              const std::vector<std::string>& optional) const
    {
        for (const auto& key : required)
            if (!obj.contains(key))
                fail(pointer + "/" + key, "no such key", fmt::format("key '{}' ({})", key, what_holds(pointer)));
        for (const auto& [key, value] : obj.items()) {
            if (std::find(required.begin(), required.end(), key) != required.end()) continue;
            if (std::find(optional.begin(), optional.end(), key) != optional.end()) continue;
            std::vector<std::string> all = required;
            all.insert(all.end(), optional.begin(), optional.end());
            fail(pointer + "/" + key, fmt::format("unknown key '{}'", key), fmt::format("one of {}", all));
        }
    }

    const json& object(const json& j, const std::string& pointer) const
    {
        if (!j.is_object()) fail(pointer, describe(j), "an object");
        return j;
    }
    const json& array(const json& j, const std::string& pointer) const
    {
        if (!j.is_array()) fail(pointer, describe(j), "an array");
        return j;
    }
    std::string string(const json& j, const std::string& pointer) const
    {
        if (!j.is_string()) fail(pointer, describe(j), "a string");
        return j.get<std::string>();
    }
    std::string identifier(const json& j, const std::string& pointer) const
    {
        auto s = string(j, pointer);
        if (!is_identifier(s)) fail(pointer, fmt::format("'{}'", s), "a name of letters, digits and _, not starting with a digit");
        return s;
    }
    double number(const json& j, const std::string& pointer) const
    {
        if (!j.is_number()) fail(pointer, describe(j), "a number");
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(pointer, excerpt(j), "a finite number");
        return v;
    }
    double positive(const json& j, const std::string& pointer) const
    {
        const double v = number(j, pointer);
        if (!(v > 0.0)) fail(pointer, excerpt(j), "a number > 0");
        return v;
    }
    std::vector<std::string> strings(const json& j, const std::string& pointer) const
    {
        array(j, pointer);
        std::vector<std::string> out;
        for (std::size_t i = 0; i < j.size(); ++i) out.push_back(string(j[i], fmt::format("{}/{}", pointer, i)));
        return out;
    }

    const std::string& source() const { return m_source; }

private:
    static std::string what_holds(const std::string& pointer)
    {
        return pointer.empty() ? "the case object" : fmt::format("in {}", pointer);
    }

    std::string m_source;
};

/// A bound is a number or an expression over the case's fixed values
/// (parameters, constants, body radii, pi), e.g. "sqrt(mu / a_mars)".
double bound(const case_reader& rd, const json& j, const std::string& pointer, const event_variables& vars,
             const event_functions& functions)
{
    if (j.is_number()) return rd.number(j, pointer);
    if (!j.is_string()) rd.fail(pointer, describe(j), "a number or an expression string over the case's constants");
    const auto text = j.get<std::string>();
    std::vector<std::string> fixed;
    mu::Parser parser;
    double value = 0.0;
    try {
        for (const auto& v : vars.variables()) {
            if (const auto* f = std::get_if<fixed_source>(&v.source)) {
                parser.DefineConst(v.name, f->value);
                fixed.push_back(v.name);
            }
        }
        functions.define_on(parser);
        parser.SetExpr(text);
        value = parser.Eval();
    } catch (const mu::Parser::exception_type& e) {
        rd.fail(pointer, fmt::format("'{}' (muparser: {})", text, e.GetMsg()),
                fmt::format("a number or an expression over {}", fmt::join(fixed, ", ")));
    }
    if (!std::isfinite(value)) rd.fail(pointer, fmt::format("'{}' = {}", text, value), "a finite value");
    return value;
}

/// A case body as the mission checks see it: the case's orbit (circular and
/// coplanar at a unless it declares "orbit": "elliptic"), and the built-in body
/// of that name (core/body.hpp) supplies the mu and R the case leaves out; a
/// body the table does not hold has NaN mu and R unless the case gives them.
/// A body's orbit: "orbit" ("circular", the default, or "elliptic") and, for an
/// elliptic one, its elements: the built-in body's (Table 9) unless the case
/// gives them; a body the table does not hold must give all four.
void read_orbit(const case_reader& rd, const json& j, const std::string& pointer, const std::optional<body>& builtin,
                case_body& out)
{
    static constexpr std::array<const char*, 4> elements{"e", "inclination_deg", "raan_deg", "arg_periapsis_deg"};
    const std::string orbit = j.contains("orbit") ? rd.string(j["orbit"], pointer + "/orbit") : "circular";
    if (orbit != "circular" && orbit != "elliptic")
        rd.fail(pointer + "/orbit", fmt::format("'{}'", orbit), "'circular' or 'elliptic'");
    out.elliptic = orbit == "elliptic";
    for (const char* member : elements) {
        if (!j.contains(member)) {
            if (out.elliptic && !builtin)
                rd.fail(pointer + "/" + member, "no such member",
                        fmt::format("the element {} of '{}', which is not a built-in body", member, out.name));
            continue;
        }
        if (!out.elliptic)
            rd.fail(pointer + "/" + member, "an orbital element of a circular orbit",
                    "\"orbit\": \"elliptic\" beside it, or no element");
    }
    if (!out.elliptic) return;
    constexpr double deg = units::pi / 180.0;
    if (builtin) {
        out.e = builtin->e;
        out.inclination = builtin->inclination;
        out.raan = builtin->raan;
        out.arg_periapsis = builtin->arg_periapsis;
    }
    if (j.contains("e")) {
        out.e = rd.number(j["e"], pointer + "/e");
        if (!(out.e >= 0.0 && out.e < 1.0)) rd.fail(pointer + "/e", excerpt(j["e"]), "an eccentricity in [0, 1)");
    }
    if (j.contains("inclination_deg")) {
        const double i = rd.number(j["inclination_deg"], pointer + "/inclination_deg");
        if (!(i >= 0.0 && i <= 180.0))
            rd.fail(pointer + "/inclination_deg", excerpt(j["inclination_deg"]), "an inclination in [0, 180] degrees");
        out.inclination = i * deg;
    }
    if (j.contains("raan_deg")) out.raan = rd.number(j["raan_deg"], pointer + "/raan_deg") * deg;
    if (j.contains("arg_periapsis_deg")) out.arg_periapsis = rd.number(j["arg_periapsis_deg"], pointer + "/arg_periapsis_deg") * deg;
}

body mission_body(const case_body& b)
{
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    body out;
    if (const auto builtin = builtin_body(b.name)) {
        out = *builtin;
    } else {
        out.name = b.name;
        out.mu_km3_s2 = nan;
        out.radius_km = nan;
    }
    out.a = b.a;
    out.e = b.e;
    out.inclination = b.inclination;
    out.raan = b.raan;
    out.arg_periapsis = b.arg_periapsis;
    if (b.mu_km3_s2) out.mu_km3_s2 = *b.mu_km3_s2;
    if (b.radius_km) out.radius_km = *b.radius_km;
    return out;
}

/// /mission: periapsis limits per body (body radii), the launch limit (km/s),
/// the knot tolerances and a note.
void read_mission(const case_reader& rd, const json& j, mission_settings& m)
{
    const std::string pointer = "/mission";
    rd.object(j, pointer);
    rd.keys(j, pointer, {}, {"periapsis", "launch_delta_v_max_km_s", "launch_body", "tolerances", "cyclic", "note"});
    std::vector<std::string> known;
    for (const auto& [name, b] : m.bodies) known.push_back(name);
    const auto body_name = [&](const std::string& name, const std::string& where) {
        if (!m.bodies.contains(name))
            rd.fail(where, fmt::format("the body '{}'", name), fmt::format("one of {} (built in or in /bodies)", known));
    };
    if (j.contains("periapsis")) {
        for (const auto& [name, lj] : rd.object(j["periapsis"], pointer + "/periapsis").items()) {
            const auto lp = pointer + "/periapsis/" + name;
            body_name(name, lp);
            rd.object(lj, lp);
            rd.keys(lj, lp, {}, {"rp_min", "rp_max"});
            periapsis_limits limits;
            if (lj.contains("rp_min")) limits.rp_min = rd.positive(lj["rp_min"], lp + "/rp_min");
            if (lj.contains("rp_max")) limits.rp_max = rd.positive(lj["rp_max"], lp + "/rp_max");
            if (limits.rp_min > limits.rp_max)
                rd.fail(lp, fmt::format("rp_min {} > rp_max {}", limits.rp_min, limits.rp_max), "rp_min <= rp_max");
            m.periapsis[name] = limits;
        }
    }
    if (j.contains("launch_delta_v_max_km_s"))
        m.launch_delta_v_max_km_s = rd.positive(j["launch_delta_v_max_km_s"], pointer + "/launch_delta_v_max_km_s");
    if (j.contains("launch_body")) {
        m.launch_body = rd.identifier(j["launch_body"], pointer + "/launch_body");
        body_name(m.launch_body, pointer + "/launch_body");
    }
    if (j.contains("tolerances")) {
        const auto tp = pointer + "/tolerances";
        const auto& tj = rd.object(j["tolerances"], tp);
        rd.keys(tj, tp, {}, {"position", "time", "state", "vinf"});
        if (tj.contains("position")) m.position_tolerance = rd.positive(tj["position"], tp + "/position");
        if (tj.contains("time")) m.time_tolerance = rd.positive(tj["time"], tp + "/time");
        if (tj.contains("state")) m.state_tolerance = rd.positive(tj["state"], tp + "/state");
        if (tj.contains("vinf")) m.vinf_tolerance = rd.positive(tj["vinf"], tp + "/vinf");
    }
    if (j.contains("cyclic")) {
        if (!j["cyclic"].is_boolean())
            rd.fail(pointer + "/cyclic", j["cyclic"].dump(), "true or false");
        m.cyclic = j["cyclic"].get<bool>();
    }
    if (j.contains("note")) m.note = rd.string(j["note"], pointer + "/note");
}

void check_expectation(const case_reader& rd, const case_expectation& e, const std::string& pointer)
{
    static const std::vector<std::string> verdicts{"pass", "fail", "inconclusive", "error"};
    if (std::find(verdicts.begin(), verdicts.end(), e.verdict) == verdicts.end())
        rd.fail(pointer + "/verdict", fmt::format("'{}'", e.verdict), fmt::format("one of {}", verdicts));
    const bool failing = !e.failing_checks.empty();
    const bool inconclusive = !e.inconclusive_checks.empty();
    // NOTE: the verdict follows from the statuses (overall_verdict), so an
    // expectation contradicting itself is a mistake in the case file.
    if ((e.verdict == "pass" || e.verdict == "error") && (failing || inconclusive))
        rd.fail(pointer, fmt::format("verdict '{}' with failing or inconclusive checks", e.verdict),
                "no failing_checks nor inconclusive_checks");
    if (e.verdict == "fail" && !failing)
        rd.fail(pointer + "/failing_checks", "an empty list for verdict 'fail'", "the checks that fail");
    if (e.verdict == "inconclusive" && (failing || !inconclusive))
        rd.fail(pointer, "verdict 'inconclusive' without inconclusive_checks or with failing_checks",
                "inconclusive_checks only");
}

} // namespace

const std::vector<std::string>& known_threshold_names()
{
    static const std::vector<std::string> names = threshold_names();
    return names;
}

case_definition parse_case(std::string_view text, const std::string& source, const std::filesystem::path& base_dir)
{
    const case_reader rd(source);
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw_input_error(fmt::format("{}: byte {}", source, e.byte), fmt::format("invalid JSON ({})", e.what()),
                          "a JSON case document");
    } catch (const json::exception& e) {
        // NOTE: a number beyond a double's range ("1e999") is json's out_of_range,
        // not a parse_error; it escaped as no input_error (fuzz_case_loader).
        throw_input_error(source, fmt::format("invalid JSON ({})", e.what()), "a JSON case document");
    }
    rd.object(doc, "");
    rd.keys(doc, "", {"name", "description", "model", "cost", "events", "solutions"},
            {"bodies", "constants", "thresholds", "phases", "legs", "mission", "static_parameters"});

    case_definition c;
    c.source = source;
    c.name = rd.identifier(doc["name"], "/name");
    c.description = rd.string(doc["description"], "/description");

    const auto& model_j = rd.object(doc["model"], "/model");
    rd.keys(model_j, "/model", {"id", "parameters"}, {});
    c.model = rd.string(model_j["id"], "/model/id");
    for (const auto& [key, value] : rd.object(model_j["parameters"], "/model/parameters").items())
        c.parameters[key] = rd.number(value, "/model/parameters/" + key);
    std::shared_ptr<const model> case_model;
    try {
        case_model = make_model(c.model, c.parameters);
    } catch (const input_error& e) {
        rd.fail("/model", fmt::format("a model make_model refuses ({})", e.what()), "a known model id and its parameters");
    }

    const auto cost_text = rd.string(doc["cost"], "/cost");
    const auto cost = cost_kind_from_string(cost_text);
    if (!cost) rd.fail("/cost", fmt::format("'{}'", cost_text), "'minimum-time' or 'mayer'");
    c.cost = *cost;

    if (doc.contains("phases")) {
        const auto& pj = doc["phases"];
        if (!pj.is_number_integer() || pj.get<long long>() < 1 || pj.get<long long>() > max_case_phases)
            rd.fail("/phases", describe(pj), fmt::format("an integer from 1 to {}", max_case_phases));
        c.phases = static_cast<int>(pj.get<long long>());
    }

    const std::vector<std::string>& state_names = case_model->state_names();
    auto vars = event_variables::endpoints(state_names);
    // NOTE: the per-phase names are defined before the parameters, constants and
    // bodies, so a constant cannot shadow one (define() refuses a taken name).
    vars.add_phase_endpoints(state_names, c.phases.value_or(1));
    if (doc.contains("legs")) {
        const auto& legs = rd.array(doc["legs"], "/legs");
        for (std::size_t i = 0; i < legs.size(); ++i) {
            const auto pointer = fmt::format("/legs/{}", i);
            const auto leg = rd.identifier(legs[i], pointer);
            if (!vars.add_leg_endpoints(state_names, leg))
                rd.fail(pointer, fmt::format("leg '{}', whose end names (e.g. '{}_f_{}') are already variables", leg,
                                             state_names.front(), leg),
                        "a leg name that is not a phase index (p<k>) or another leg");
            c.legs.push_back(leg);
        }
    }
    // NOTE: the ecliptic endpoints need the model's geometry, which depends on no
    // parameter a wrong-beta file could change.
    if (case_model->capabilities().geometry) vars.add_cartesian_endpoints(case_model, c.phases.value_or(1));
    if (doc.contains("static_parameters")) {
        const auto names = rd.strings(doc["static_parameters"], "/static_parameters");
        for (std::size_t i = 0; i < names.size(); ++i) {
            const auto pointer = fmt::format("/static_parameters/{}", i);
            if (!is_identifier(names[i]))
                rd.fail(pointer, fmt::format("the name '{}'", names[i]), "a name of letters, digits and _");
            if (!vars.add_static_parameter(names[i]))
                rd.fail(pointer, fmt::format("the name '{}', already a variable", names[i]),
                        fmt::format("a name other than {}", vars.names()));
            c.static_parameters.push_back(names[i]);
        }
    }
    event_functions functions;
    const auto define = [&](const std::string& name, double value, const std::string& pointer) {
        if (!vars.add(name, fixed_source{value}))
            rd.fail(pointer, fmt::format("the name '{}', already a variable", name),
                    fmt::format("a name other than {}", vars.names()));
    };
    for (const auto& [name, value] : c.parameters) define(name, value, "/model/parameters/" + name);

    if (doc.contains("constants")) {
        for (const auto& [key, value] : rd.object(doc["constants"], "/constants").items()) {
            const auto pointer = "/constants/" + key;
            if (!is_identifier(key))
                rd.fail(pointer, fmt::format("the name '{}'", key), "a name of letters, digits and _");
            c.constants[key] = rd.number(value, pointer);
            define(key, c.constants[key], pointer);
        }
    }

    if (doc.contains("bodies")) {
        const auto& bodies = rd.array(doc["bodies"], "/bodies");
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            const auto pointer = fmt::format("/bodies/{}", i);
            const auto& b = rd.object(bodies[i], pointer);
            rd.keys(b, pointer, {"name"},
                    {"a", "mu_km3_s2", "radius_km", "orbit", "e", "inclination_deg", "raan_deg", "arg_periapsis_deg"});
            case_body body;
            body.name = rd.identifier(b["name"], pointer + "/name");
            const auto builtin = builtin_body(body.name);
            read_orbit(rd, b, pointer, builtin, body);
            // NOTE: a built-in body (core/body.hpp) takes its a from the table
            // unless the case overrides it; any other body must give its a.
            if (b.contains("a"))
                body.a = rd.positive(b["a"], pointer + "/a");
            else if (builtin)
                body.a = builtin->a;
            else
                rd.fail(pointer + "/a", "no such member",
                        fmt::format("the orbit radius a (DU) of '{}', which is not a built-in body", body.name));
            if (b.contains("mu_km3_s2")) body.mu_km3_s2 = rd.positive(b["mu_km3_s2"], pointer + "/mu_km3_s2");
            if (b.contains("radius_km")) body.radius_km = rd.positive(b["radius_km"], pointer + "/radius_km");
            define("a_" + body.name, body.a, pointer + "/name");
            // NOTE: canonical units, mu_sun = the model's mu where it has one (1 by definition).
            const double mu_sun = c.parameters.contains("mu") ? c.parameters.at("mu") : 1.0;
            define("n_" + body.name, std::sqrt(mu_sun / (body.a * body.a * body.a)), pointer + "/name");
            c.mission.bodies[body.name] = mission_body(body);
            for (const auto& name : event_functions::names_of(body.name))
                if (vars.contains(name))
                    rd.fail(pointer + "/name", fmt::format("the body '{}', whose function '{}' is a variable's name", body.name, name),
                            "a body whose functions' names are free");
            functions.add_body(c.mission.bodies[body.name], c.parameters.contains("mu") ? c.parameters.at("mu") : 1.0);
            c.bodies.push_back(std::move(body));
        }
    }
    c.mission.mu_sun = c.parameters.contains("mu") ? c.parameters.at("mu") : 1.0;
    if (doc.contains("mission")) {
        read_mission(rd, doc["mission"], c.mission);
        c.has_mission_section = true;
    }

    const auto& events_j = rd.object(doc["events"], "/events");
    rd.keys(events_j, "/events", {"tolerance", "constraints"}, {"propagated_tolerance", "note"});
    if (events_j.contains("note")) c.event_note = rd.string(events_j["note"], "/events/note");
    c.event_tolerance = rd.positive(events_j["tolerance"], "/events/tolerance");
    c.propagated_event_tolerance = events_j.contains("propagated_tolerance")
                                       ? rd.positive(events_j["propagated_tolerance"], "/events/propagated_tolerance")
                                       : c.event_tolerance;
    const auto& constraints = rd.array(events_j["constraints"], "/events/constraints");
    std::set<std::string> constraint_names;
    for (std::size_t i = 0; i < constraints.size(); ++i) {
        const auto pointer = fmt::format("/events/constraints/{}", i);
        const auto& cj = rd.object(constraints[i], pointer);
        rd.keys(cj, pointer, {"name", "expression"}, {"lower", "upper", "on"});
        event_constraint ec;
        ec.name = rd.identifier(cj["name"], pointer + "/name");
        if (!constraint_names.insert(ec.name).second)
            rd.fail(pointer + "/name", fmt::format("'{}' a second time", ec.name), "a name unique among the constraints");
        ec.expression = rd.string(cj["expression"], pointer + "/expression");
        if (!cj.contains("lower") && !cj.contains("upper"))
            rd.fail(pointer, "neither 'lower' nor 'upper'", "at least one bound");
        if (cj.contains("lower")) ec.lower = bound(rd, cj["lower"], pointer + "/lower", vars, functions);
        if (cj.contains("upper")) ec.upper = bound(rd, cj["upper"], pointer + "/upper", vars, functions);
        if (ec.lower > ec.upper)
            rd.fail(pointer, fmt::format("lower {} > upper {}", ec.lower, ec.upper), "lower <= upper");
        if (cj.contains("on")) {
            const auto on = rd.string(cj["on"], pointer + "/on");
            if (on == "solution") ec.on = event_target::solution;
            else if (on == "propagated") ec.on = event_target::propagated;
            else if (on == "both") ec.on = event_target::both;
            else rd.fail(pointer + "/on", fmt::format("'{}'", on), "'solution', 'propagated' or 'both'");
        }
        c.events.push_back(std::move(ec));
    }
    c.program = std::make_shared<const event_program>(std::move(vars), std::move(functions), c.events, source, "/events/constraints");

    if (doc.contains("thresholds")) {
        const auto& known = known_threshold_names();
        for (const auto& [key, value] : rd.object(doc["thresholds"], "/thresholds").items()) {
            const auto pointer = "/thresholds/" + key;
            if (std::find(known.begin(), known.end(), key) == known.end())
                rd.fail(pointer, fmt::format("the check '{}'", key), fmt::format("one of {}", known));
            // NOTE: not positive(): second_order's threshold is a (negative) curvature floor.
            c.thresholds[key] = rd.number(value, pointer);
        }
    }

    const auto& solutions = rd.array(doc["solutions"], "/solutions");
    if (solutions.empty()) rd.fail("/solutions", "an empty array", "at least one solution");
    for (std::size_t i = 0; i < solutions.size(); ++i) {
        const auto pointer = fmt::format("/solutions/{}", i);
        const auto& sj = rd.object(solutions[i], pointer);
        rd.keys(sj, pointer, {"file", "expected"}, {});
        case_solution s;
        const auto file = rd.string(sj["file"], pointer + "/file");
        if (file.empty()) rd.fail(pointer + "/file", "an empty string", "a path relative to the case file");
        s.file = (base_dir / file).lexically_normal();
        const auto epointer = pointer + "/expected";
        const auto& ej = rd.object(sj["expected"], epointer);
        rd.keys(ej, epointer, {"verdict"}, {"failing_checks", "inconclusive_checks"});
        s.expected.verdict = rd.string(ej["verdict"], epointer + "/verdict");
        if (ej.contains("failing_checks"))
            s.expected.failing_checks = rd.strings(ej["failing_checks"], epointer + "/failing_checks");
        if (ej.contains("inconclusive_checks"))
            s.expected.inconclusive_checks = rd.strings(ej["inconclusive_checks"], epointer + "/inconclusive_checks");
        check_expectation(rd, s.expected, epointer);
        c.solutions.push_back(std::move(s));
    }
    return c;
}

case_definition load_case(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw_input_error(path.string(), "a file that cannot be opened", "a readable case file");
    std::ostringstream text;
    text << in.rdbuf();
    const auto base = std::filesystem::absolute(path).parent_path();
    return parse_case(text.str(), path.string(), base);
}

} // namespace ocpaudit

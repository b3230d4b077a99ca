#include "ocpaudit/cases/event_program.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <muParser.h>

#include <cctype>
#include <mutex>
#include <variant>

namespace ocpaudit {

struct event_program::impl {
    event_variables variables;
    event_functions functions; ///< holds the orbits the parsers' callbacks read
    std::vector<event_constraint> constraints;
    // NOTE: muparser keeps raw pointers to the slots, so they live in one
    // heap block that never moves, and the parsers are never copied.
    std::unique_ptr<double[]> slots;
    std::vector<std::unique_ptr<mu::Parser>> parsers;
    bool uses_time = false;
    std::vector<std::vector<std::size_t>> used; ///< per constraint, indices into variables
    std::mutex mutex;
};

namespace {

bool is_identifier(const std::string& s)
{
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (const char ch : s)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
    return true;
}

/// NOTE: the longest expression of the repository's cases has 253 characters.
/// muparser's byte code grows with the text, and each expression is evaluated
/// once per variable for its gradient, so a case of megabyte expressions would
/// cost the audit seconds for nothing a mission needs: 4096 characters is 16
/// times the longest in use.
constexpr std::size_t max_expression_chars = 4096;

} // namespace

event_program::event_program(event_variables variables, event_functions functions,
                             std::vector<event_constraint> constraints, const std::string& source,
                             const std::string& pointer_prefix)
    : m_impl(std::make_unique<impl>())
{
    auto& p = *m_impl;
    p.variables = std::move(variables);
    p.functions = std::move(functions);
    p.constraints = std::move(constraints);
    const auto n = p.variables.size();
    p.slots = std::make_unique<double[]>(n);
    const auto names = p.variables.names();
    for (std::size_t i = 0; i < p.constraints.size(); ++i) {
        const auto& c = p.constraints[i];
        const auto where = fmt::format("{}: {}/{}/expression (constraint '{}')", source, pointer_prefix, i, c.name);
        const auto expected =
            p.functions.names().empty()
                ? fmt::format("an expression over {}", fmt::join(names, ", "))
                : fmt::format("an expression over {} calling {}", fmt::join(names, ", "),
                              fmt::join(p.functions.names(), ", "));
        if (c.expression.size() > max_expression_chars)
            throw_input_error(where, fmt::format("an expression of {} characters", c.expression.size()),
                              fmt::format("at most {} characters", max_expression_chars));
        auto parser = std::make_unique<mu::Parser>();
        try {
            for (std::size_t k = 0; k < n; ++k) parser->DefineVar(names[k], &p.slots[k]);
            p.functions.define_on(*parser);
            parser->SetExpr(c.expression);
            int results = 0;
            // NOTE: the first Eval parses the whole expression into byte code;
            // every later call only runs the byte code.
            (void)parser->Eval(results);
            if (results != 1)
                throw_input_error(where, fmt::format("'{}' ({} comma-separated values)", c.expression, results),
                                  "a single value");
        } catch (const mu::Parser::exception_type& e) {
            const auto& token = e.GetToken();
            if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && is_identifier(token))
                throw_input_error(where,
                                  fmt::format("'{}' (unknown variable '{}' at position {}; muparser: {})",
                                              c.expression, token, e.GetPos(), e.GetMsg()),
                                  expected);
            throw_input_error(where, fmt::format("'{}' (muparser: {})", c.expression, e.GetMsg()), expected);
        }
        const auto& all = p.variables.variables();
        std::vector<std::size_t> used;
        for (std::size_t k = 0; k < all.size(); ++k) {
            if (!parser->GetUsedVar().contains(all[k].name)) continue;
            used.push_back(k);
            if (std::holds_alternative<time_source>(all[k].source)) p.uses_time = true;
        }
        p.used.push_back(std::move(used));
        p.parsers.push_back(std::move(parser));
    }
}

event_program::~event_program() = default;
event_program::event_program(event_program&&) noexcept = default;
event_program& event_program::operator=(event_program&&) noexcept = default;

const event_variables& event_program::variables() const { return m_impl->variables; }
const std::vector<event_constraint>& event_program::constraints() const { return m_impl->constraints; }
bool event_program::depends_on_time() const { return m_impl->uses_time; }
const std::vector<std::size_t>& event_program::used_variables(std::size_t index) const
{
    return m_impl->used.at(index);
}

std::vector<double> event_program::evaluate(std::span<const double> values) const
{
    auto& p = *m_impl;
    if (values.size() != p.variables.size())
        throw std::invalid_argument(
            fmt::format("event_program::evaluate: {} values for {} variables", values.size(), p.variables.size()));
    std::lock_guard lock(p.mutex);
    std::copy(values.begin(), values.end(), p.slots.get());
    std::vector<double> out;
    out.reserve(p.parsers.size());
    for (const auto& parser : p.parsers) {
        try {
            out.push_back(parser->Eval());
        } catch (const mu::Parser::exception_type&) {
            // NOTE: a parsed expression only throws at run time for domain
            // errors some muparser builds report; it is a numerical failure.
            out.push_back(std::numeric_limits<double>::quiet_NaN());
        }
    }
    return out;
}

} // namespace ocpaudit

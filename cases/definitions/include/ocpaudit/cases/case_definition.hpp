#pragma once
/// @file
/// A case: the optimal-control problem a solution claims to solve (model,
/// parameters, cost, boundary conditions as event constraints), the thresholds
/// to check it with, and the verdicts its reference solutions must get.
/// Read from a case file by load_case() (see cases/README.md for the format).

#include "ocpaudit/cases/event_constraint.hpp"
#include "ocpaudit/cases/event_program.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/mission/mission_settings.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// A body of the case. Its orbit is circular and coplanar at a (the chapter III
/// problems) unless the case declares "orbit": "elliptic", which takes the
/// built-in body's Table 9 elements (core/body.hpp), each overridable by the
/// members e, inclination_deg, raan_deg, arg_periapsis_deg.
struct case_body {
    std::string name;                   ///< lower case, e.g. "earth"; variable a_<name>
    double a = 0.0;                     ///< semi-major axis (the orbit radius when circular), DU
    double e = 0.0;                     ///< eccentricity
    double inclination = 0.0;           ///< rad
    double raan = 0.0;                  ///< longitude of the ascending node, rad
    double arg_periapsis = 0.0;         ///< rad
    bool elliptic = false;              ///< "orbit": "elliptic"
    std::optional<double> mu_km3_s2;    ///< gravitational parameter, for swing-bys
    std::optional<double> radius_km;
};

/// What ocpaudit must conclude on one solution of the case.
struct case_expectation {
    std::string verdict;                      ///< "pass" | "fail" | "inconclusive" | "error"
    std::vector<std::string> failing_checks;  ///< exactly the checks with status fail
    std::vector<std::string> inconclusive_checks; ///< exactly the checks with status inconclusive
};

/// A solution file of the case and its expectation.
struct case_solution {
    std::filesystem::path file;   ///< absolute (resolved against the case file's folder)
    case_expectation expected;
};

struct case_definition {
    std::string source;                          ///< the case file, for messages
    std::string name;
    std::string description;
    std::string model;                           ///< model id, e.g. "sail2d-polar"
    std::map<std::string, double> parameters;    ///< e.g. beta, mu
    cost_kind cost = cost_kind::minimum_time;
    std::vector<case_body> bodies;
    /// The solution's free scalars the events use (/static_parameters): each a
    /// variable of that name, bound from the solution file.
    std::vector<std::string> static_parameters;
    /// The number of phases of the case's solutions (/phases); it defines the
    /// per-phase variables <state>_0_p<k> ... for k < phases, and case_parameters
    /// fails on a solution with another count. std::nullopt: not declared, and
    /// only the phase-0 variables (_p0) are defined.
    std::optional<int> phases;
    /// The legs the case names (/legs): each defines <state>_0_<leg>, <state>_f_<leg>,
    /// t_0_<leg>, t_f_<leg>, read from the phases whose `@name` is the leg or begins
    /// with it and a dot (event_variables).
    std::vector<std::string> legs;
    std::map<std::string, double> constants;
    /// The mission checks' settings: default_mission_settings() with every
    /// /bodies entry added (a, and mu_km3_s2 / radius_km where given, else the
    /// built-in body's of that name, else NaN), and the /mission section's
    /// periapsis limits, launch limit and tolerances.
    mission_settings mission = default_mission_settings();
    bool has_mission_section = false; ///< the file has a /mission section
    std::vector<event_constraint> events;
    double event_tolerance = 0.0;                ///< on the solution's nodes
    double propagated_event_tolerance = 0.0;     ///< on the propagated final state
    std::string event_note;                      ///< the reason for the tolerances (/events/note)
    /// Per-check thresholds (check name -> value); a check not named uses the CLI default.
    std::map<std::string, double> thresholds;
    std::vector<case_solution> solutions;        ///< at least one; the first is the default

    /// The events parsed once at load, bound to variables(); shared by copies.
    std::shared_ptr<const event_program> program;
};

} // namespace ocpaudit

#pragma once
/// @file
/// The functions of the case bodies' orbits that event expressions (and bounds)
/// may call, canonical units, ecliptic Cartesian frame (core/orbit.hpp). For a
/// body B:
///   B_x(nu), B_y(nu), B_z(nu), B_vx(nu), B_vy(nu), B_vz(nu), B_r(nu): its
///   position, velocity and distance from the Sun at true anomaly nu;
///   B_anomaly(nu0, dt): its true anomaly dt TU after it was at nu0 (Kepler's
///   equation), continuous (one period later nu0 + 2 pi).
/// A circular coplanar body (the chapter III problems) has e = i = 0 and its
/// perihelion on the x axis, so nu is its longitude there.

#include "ocpaudit/core/body.hpp"

#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace mu {
class ParserBase;
}

namespace ocpaudit {

class event_functions {
public:
    event_functions();

    /// Adds the functions of body @p b (named after b.name) about a Sun of
    /// gravitational parameter @p mu_sun.
    void add_body(const body& b, double mu_sun);

    /// The names add_body gives the functions of a body named @p body_name.
    [[nodiscard]] static std::vector<std::string> names_of(const std::string& body_name);

    /// Every function name, in definition order.
    [[nodiscard]] const std::vector<std::string>& names() const { return m_names; }

    /// Defines every function on @p parser. The parser must not outlive this
    /// object or its copies (they share the orbits the callbacks read).
    void define_on(mu::ParserBase& parser) const;

    struct orbit {
        body b;
        double mu_sun = 1.0;
    };

private:
    // NOTE: muparser keeps a raw pointer to each callback's data, so the orbits
    // live in a deque (stable addresses) shared by every copy.
    std::shared_ptr<std::deque<orbit>> m_orbits;
    std::vector<std::string> m_names;
};

} // namespace ocpaudit

#pragma once
/// @file
/// Transitional names for the core body table (ocpaudit/core/body.hpp), kept
/// only while the producers move to it; new code includes core/body.hpp.

#include "ocpaudit/core/body.hpp"

namespace ocpaudit {

using body_constants = body;
[[nodiscard]] inline body earth_constants() { return builtin_body_named("earth"); }
[[nodiscard]] inline body mars_constants() { return builtin_body_named("mars"); }

} // namespace ocpaudit

#pragma once
/// @file
/// The exit-status convention of the command-line tools: the body's own status,
/// 2 for bad input (input_error), 3 for any other failure, each printed to stderr as
/// "error: <what>".

#include "ocpaudit/core/input_error.hpp"

#include <cstdio>
#include <exception>

namespace ocpaudit {

template <class Body>
[[nodiscard]] int run_tool(Body&& body)
{
    try {
        return body();
    } catch (const input_error& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 3;
    }
}

} // namespace ocpaudit

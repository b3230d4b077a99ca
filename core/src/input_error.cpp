#include "ocpaudit/core/input_error.hpp"

namespace ocpaudit {

void throw_input_error(const std::string& where, const std::string& found, const std::string& expected)
{
    throw input_error(where + ": found " + found + ", expected " + expected);
}

} // namespace ocpaudit

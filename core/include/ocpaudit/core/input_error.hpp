#pragma once
/// @file
/// Bad input (a malformed file, an unknown model, a bad option) is thrown as
/// input_error; numerical trouble is never thrown, it is a result value.

#include <stdexcept>
#include <string>

namespace ocpaudit {

class input_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Builds and throws "<where>: found <found>, expected <expected>".
/// @p where names the file and the piece, e.g. "a.h5: /phases/0/time[3]".
[[noreturn]] void throw_input_error(const std::string& where, const std::string& found,
                                    const std::string& expected);

} // namespace ocpaudit

// libFuzzer target: everything the parent does with the bytes a reader child
// sent (finish_read in importers/src/solution_reader.cpp): decode_reply, then
// for an ok reply decode_solution and validate_solution. The child may have
// been corrupted by the file it read, so any byte string must come back as a
// refusal (a failure, an input error, a malformed result), never a crash,
// undefined behaviour or an allocation the bytes do not bound.

#include "sandbox_support.hpp"
#include "solution_codec.hpp"

#include "fuzz_support.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const ocpaudit::read_limits limits = ocpaudit::fuzz::fuzz_limits();
    const auto reply = ocpaudit::detail::decode_reply(std::string(reinterpret_cast<const char*>(data), size));
    if (reply.status != ocpaudit::detail::child_result::kind::ok) return 0;
    try {
        auto sol = ocpaudit::detail::decode_solution(reply.payload, limits);
        ocpaudit::validate_solution(sol);
    } catch (const std::invalid_argument&) {
        // NOTE: a malformed result, refused as such by finish_read.
    } catch (const ocpaudit::input_error&) {
    }
    return 0;
}

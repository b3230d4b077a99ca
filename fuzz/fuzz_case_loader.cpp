// libFuzzer target: the case-file loader (parse_case, what load_case runs on a
// file's text): JSON, keys, models, thresholds and the muparser event
// expressions compiled. Every input must end as a case or an input_error.

#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/input_error.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    try {
        (void)ocpaudit::parse_case(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz/case.json",
                                   "/nonexistent-fuzz-case-dir");
    } catch (const ocpaudit::input_error&) {
    }
    return 0;
}

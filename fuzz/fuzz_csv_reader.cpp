// libFuzzer target: the CSV reader as read_solution_in_process runs it (signature,
// raw reader, the problem completed, validate_solution), on a file in /dev/shm
// (the reader takes a path). An input without the CSV signature is skipped: it
// would go to another format's reader, which has its own target. Every input
// must end as a solution or an input_error.


#include "fuzz_support.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const ocpaudit::read_limits limits = ocpaudit::fuzz::fuzz_limits();
    static const ocpaudit::problem_statement problem = ocpaudit::fuzz::sail_problem();
    static const ocpaudit::fuzz::shm_file file(".csv");
    const auto& path = file.write(data, size);
    if (ocpaudit::solution_format(path) != "csv") return 0;
    try {
        (void)ocpaudit::read_solution_in_process(path, limits, problem);
    } catch (const ocpaudit::input_error&) {
    }
    return 0;
}

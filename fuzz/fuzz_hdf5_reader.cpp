// libFuzzer target: the HDF5 (format version 1) reader in this process, on an
// in-memory file image (HDF5's core driver), then validate_solution: what
// read_solution_in_process does with a file, with no disk in between. Every
// input must end as a solution or an input_error.
//
// NOTE: libhdf5 (system HDF5 1.10.8, not instrumented) crashes on some hostile
// images before our code sees anything; in production that happens in the
// sandboxed child and becomes an input error. Here it is a crash of the target:
// fuzz/run_fuzzers.sh keeps fuzzing past it and tells it from a crash in our
// code by the stack (fuzz/README.md).

#include "raw_readers.hpp"

#include "fuzz_support.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const ocpaudit::read_limits limits = ocpaudit::fuzz::fuzz_limits();
    try {
        auto sol = ocpaudit::detail::read_hdf5_image(
            std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.h5", limits);
        ocpaudit::validate_solution(sol);
    } catch (const ocpaudit::input_error&) {
        // NOTE: the refusal every malformed file must get.
    }
    return 0;
}

#pragma once
// One kept sandboxed reader process per worker of for_each_with_progress
// (progress_meter.hpp), as check's batch, report and converge read their files:
// every reader is forked when this is made, by the one thread there is before
// the workers start (solution_reader_process::start_process says why), and kept
// from file to file (solution_reader.hpp says when it is replaced, from its
// worker's thread).

#include "check_command.hpp"

#include "ocpaudit/importers/solution_reader.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace ocpaudit::app {

class worker_readers {
public:
    /// @pre the process runs one thread (make it before the workers start).
    /// @throws std::system_error when a reader process cannot be made.
    worker_readers(std::size_t workers, const check_options& options, const problem_statement& problem)
    {
        const read_limits limits = read_limits_of(options);
        for (std::size_t w = 0; w < workers; ++w) {
            m_readers.push_back(std::make_unique<solution_reader_process>(limits, problem));
            m_readers.back()->start_process();
        }
    }
    /// The reader of @p worker. Call it from that worker's thread only.
    solution_reader_process& of(std::size_t worker) { return *m_readers.at(worker); }

private:
    std::vector<std::unique_ptr<solution_reader_process>> m_readers;
};

} // namespace ocpaudit::app

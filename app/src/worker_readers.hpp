#pragma once
// One sandboxed reader per worker of for_each_with_progress (progress_meter.hpp),
// as check's batch, report and converge read their files: every reader's
// supervisor process is forked when this is made, by the one thread there is
// before the workers start, and forks that reader's processes from then on
// (solution_reader.hpp says why, and when a kept process is replaced).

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
    worker_readers(std::size_t workers, const check_options& options, const problem_statement& problem,
                   reader_reuse reuse = reader_reuse::kept)
    {
        const read_limits limits = read_limits_of(options);
        for (std::size_t w = 0; w < workers; ++w) {
            m_readers.push_back(std::make_unique<solution_reader_process>(limits, problem, reuse));
            m_readers.back()->start_process();
        }
    }
    /// The reader of @p worker. Call it from that worker's thread only.
    solution_reader_process& of(std::size_t worker) { return *m_readers.at(worker); }

private:
    std::vector<std::unique_ptr<solution_reader_process>> m_readers;
};

} // namespace ocpaudit::app

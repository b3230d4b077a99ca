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
#include <optional>
#include <utility>
#include <vector>

namespace ocpaudit::app {

class worker_readers {
public:
    /// @pre the process runs one thread (make it before the workers start).
    /// @throws std::system_error when a reader process cannot be made.
    worker_readers(std::size_t workers, const check_options& options, problem_statement problem)
        : m_limits(read_limits_of(options)), m_problem(std::move(problem)), m_readers(workers)
    {
        for (auto& reader : m_readers) {
            reader.emplace(m_limits, m_problem);
            reader->start_process();
        }
    }
    /// The reader of @p worker. Call it from that worker's thread only.
    solution_reader_process& of(std::size_t worker) { return *m_readers.at(worker); }

private:
    read_limits m_limits;
    problem_statement m_problem;
    std::vector<std::optional<solution_reader_process>> m_readers;
};

} // namespace ocpaudit::app

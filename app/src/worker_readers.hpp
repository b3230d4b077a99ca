#pragma once
// One kept sandboxed reader process per worker of for_each_with_progress
// (progress_meter.hpp), as check's batch, report and converge read their files:
// each reader is forked by its worker's first file, from that worker's thread,
// and kept from file to file (solution_reader.hpp says when it is replaced).

#include "check_command.hpp"

#include "ocpaudit/importers/solution_reader.hpp"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace ocpaudit::app {

class worker_readers {
public:
    worker_readers(std::size_t workers, const check_options& options, problem_statement problem)
        : m_limits(read_limits_of(options)), m_problem(std::move(problem)), m_readers(workers)
    {
    }
    /// The reader of @p worker, made on the first call. Call it from that worker's thread only.
    solution_reader_process& of(std::size_t worker)
    {
        auto& reader = m_readers.at(worker);
        if (!reader) reader.emplace(m_limits, m_problem);
        return *reader;
    }

private:
    read_limits m_limits;
    problem_statement m_problem;
    std::vector<std::optional<solution_reader_process>> m_readers;
};

} // namespace ocpaudit::app

#include "raw_readers.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace ocpaudit::detail {

std::string file_head(const std::string& path, std::size_t n)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return {};
    std::string head(n, '\0');
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::pread(fd, head.data() + got, n - got, static_cast<off_t>(got));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) {
            got = 0;
            break;
        }
        if (r == 0) break;
        got += static_cast<std::size_t>(r);
    }
    ::close(fd);
    head.resize(got);
    return head;
}

// NOTE: the registration list, one line per format: READER(x, states_problem,
// description) calls `bool recognises_x(const std::string&)` and
// `solution read_x(const std::string&, const read_limits&, const problem_statement&)`,
// defined in x_reader.cpp (the HDF5 one in solution_reader.cpp). The first is the default.
#define OCPAUDIT_READERS(READER)                                                                                       \
    READER(hdf5, true, "HDF5, format version 1 (docs/solution-format.md)")                                            \
    READER(mat, false, "MAT-file v5/v7/v7.3 of GPOPS-II (output.result.solution) or DIDO (primal, dual)")            \
    READER(csv, false, "CSV: a header row naming time, states, controls, lambda_<state>, hamiltonian, phase")

#define OCPAUDIT_DECLARE_READER(x, states_problem, description)                                                        \
    bool recognises_##x(const std::string& path);                                                                      \
    solution read_##x(const std::string& path, const read_limits& limits, const problem_statement& problem);
OCPAUDIT_READERS(OCPAUDIT_DECLARE_READER)
#undef OCPAUDIT_DECLARE_READER

const std::vector<raw_reader>& registered_readers()
{
#define OCPAUDIT_MAKE_READER(x, states_problem, description)                                                           \
    raw_reader{#x, description, states_problem, &recognises_##x, &read_##x},
    static const std::vector<raw_reader> all{OCPAUDIT_READERS(OCPAUDIT_MAKE_READER)};
#undef OCPAUDIT_MAKE_READER
    return all;
}

const raw_reader& reader_for(const std::string& path)
{
    const auto& all = registered_readers();
    for (std::size_t i = 1; i < all.size(); ++i)
        if (all[i].recognises(path)) return all[i];
    return all.front();
}

} // namespace ocpaudit::detail

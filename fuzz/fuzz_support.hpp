#pragma once
/// @file
/// What the fuzz targets share: the limits they read under, the problem a MAT or
/// CSV file is read against, and a file in /dev/shm for the readers that take a
/// path.

#include "ocpaudit/importers/solution_reader.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace ocpaudit::fuzz {

/// read_limits at a tenth of the defaults' node count, so that an input that
/// declares the largest allowed size costs milliseconds, not seconds, per run;
/// the checks against the limits are the same code at any value.
inline read_limits fuzz_limits()
{
    read_limits limits;
    limits.max_nodes = 100'000;
    return limits;
}

/// The problem the MAT and CSV fixtures are read against (tests/importers).
inline problem_statement sail_problem()
{
    problem_statement p;
    p.model = "sail2d-polar";
    p.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    p.cost = cost_kind::minimum_time;
    p.origin = "the fuzz target";
    return p;
}

/// A file of this process in /dev/shm (memory, not disk), rewritten with each input.
class shm_file {
public:
    explicit shm_file(const std::string& suffix)
        : m_path("/dev/shm/ocpaudit-fuzz-" + std::to_string(::getpid()) + suffix)
    {
    }
    shm_file(const shm_file&) = delete;
    shm_file& operator=(const shm_file&) = delete;
    ~shm_file() { ::unlink(m_path.c_str()); }

    const std::string& write(const std::uint8_t* data, std::size_t size) const
    {
        std::ofstream out(m_path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        return m_path;
    }

private:
    std::string m_path;
};

} // namespace ocpaudit::fuzz

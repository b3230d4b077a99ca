#include "raw_readers.hpp"

namespace ocpaudit::detail {

// NOTE: the registration list, one line per format: READER(x, description)
// calls `bool recognises_x(const std::string&)` and
// `solution read_x(const std::string&, const read_limits&)`, defined in x_reader.cpp
// (the HDF5 one in solution_reader.cpp). The first is the default.
#define OCPAUDIT_READERS(READER)                                                                                       \
    READER(hdf5, "HDF5, format version 1 (docs/solution-format.md)")

#define OCPAUDIT_DECLARE_READER(x, description)                                                                        \
    bool recognises_##x(const std::string& path);                                                                      \
    solution read_##x(const std::string& path, const read_limits& limits);
OCPAUDIT_READERS(OCPAUDIT_DECLARE_READER)
#undef OCPAUDIT_DECLARE_READER

const std::vector<raw_reader>& registered_readers()
{
#define OCPAUDIT_MAKE_READER(x, description) raw_reader{#x, description, &recognises_##x, &read_##x},
    static const std::vector<raw_reader> all{OCPAUDIT_READERS(OCPAUDIT_MAKE_READER)};
#undef OCPAUDIT_MAKE_READER
    return all;
}

const raw_reader& reader_for(const std::string& path)
{
    for (const auto& r : registered_readers())
        if (r.recognises(path)) return r;
    return registered_readers().front();
}

} // namespace ocpaudit::detail

#include "hdf5_handle.hpp"

namespace ocpaudit::detail {

namespace {

// NOTE: an error description comes from the (possibly hostile) file's parse;
// it is cut so that a message never grows without bound.
constexpr std::size_t max_error_text = 200;

herr_t keep_innermost(unsigned /*n*/, const H5E_error2_t* error, void* data)
{
    auto* text = static_cast<std::string*>(data);
    *text = error->desc != nullptr ? error->desc : "";
    return 0;
}

} // namespace

std::string hdf5_error_text()
{
    std::string text;
    // NOTE: walking downward starts at the API call and visits the innermost
    // (most specific) entry last, which is the one kept.
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, keep_innermost, &text);
    if (text.empty()) return "no detail";
    if (text.size() > max_error_text) text.resize(max_error_text);
    return text;
}

void silence_hdf5_errors()
{
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

} // namespace ocpaudit::detail

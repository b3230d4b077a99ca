// The inputs that found a defect in our code, kept as tests of the normal
// build (fuzz/README.md): each must now come back as the refusal it should
// have had. A sanitizer build (tools/sanitize.sh) also shows the defect gone.

#include "sandbox_support.hpp"
#include "solution_codec.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace ocpaudit::detail {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path regressions = OCPAUDIT_FUZZ_REGRESSIONS_DIR;

std::string bytes_of(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// What finish_read does with a reply, as fuzz_reply_decoder runs it: the
/// refusal's text, or "accepted".
std::string parent_verdict(const std::string& reply)
{
    const auto result = decode_reply(reply);
    if (result.status != child_result::kind::ok) return "refused: " + result.payload;
    try {
        auto sol = decode_solution(result.payload, read_limits{});
        validate_solution(sol);
    } catch (const std::invalid_argument& e) {
        return std::string("malformed: ") + e.what();
    } catch (const input_error& e) {
        return std::string("input error: ") + e.what();
    }
    return "accepted";
}

TEST(fuzz_regressions, a_reply_whose_format_version_is_1e300_is_malformed_not_undefined_behaviour)
{
    // NOTE: the real reply of cases/earth_mars_flyby/flyby_16.h5 with the CBOR
    // integer 1 of "format_version" replaced by the float64 1e300; json's
    // get<int>() cast it to int, undefined behaviour (UBSan float-cast-overflow).
    const auto verdict = parent_verdict(bytes_of(regressions / "reply_decoder" / "format_version_1e300.reply"));
    EXPECT_THAT(verdict, HasSubstr("malformed: 'format_version' is not an integer of at most 32 bits"));
}

TEST(fuzz_regressions, every_kept_reply_is_refused)
{
    std::vector<std::filesystem::path> inputs;
    for (const auto& entry : std::filesystem::directory_iterator(regressions / "reply_decoder"))
        inputs.push_back(entry.path());
    ASSERT_FALSE(inputs.empty());
    for (const auto& input : inputs)
        EXPECT_NE(parent_verdict(bytes_of(input)), "accepted") << input;
}

} // namespace
} // namespace ocpaudit::detail

// Seeds of fuzz_reply_decoder: the replies a reader child really sends. For
// each solution file given, the framed ok reply holding its encoded solution;
// then one framed input error and one framed failure.
// Usage: fuzz_make_reply_seeds OUT_DIR FILE.h5 ...

#include "sandbox_support.hpp"
#include "solution_codec.hpp"

#include "ocpaudit/importers/solution_reader.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

void write_reply(const std::filesystem::path& path, ocpaudit::detail::child_result::kind kind, const std::string& payload)
{
    char header[ocpaudit::detail::reply_header_bytes];
    header[0] = static_cast<char>(kind);
    const std::uint64_t length = payload.size();
    std::memcpy(header + 1, &length, sizeof length);
    std::ofstream out(path, std::ios::binary);
    out.write(header, sizeof header);
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT_DIR FILE.h5 ...\n", argv[0]);
        return 2;
    }
    const std::filesystem::path out = argv[1];
    std::filesystem::create_directories(out);
    using kind = ocpaudit::detail::child_result::kind;
    for (int i = 2; i < argc; ++i) {
        try {
            const auto sol = ocpaudit::read_solution_in_process(argv[i]);
            write_reply(out / (std::filesystem::path(argv[i]).stem().string() + ".reply"), kind::ok,
                        ocpaudit::detail::encode_solution(sol));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: skipped (%s)\n", argv[i], e.what());
        }
    }
    write_reply(out / "input_error.reply", kind::input_error, "f.h5: /phases/0/time: found a, expected b");
    write_reply(out / "failure.reply", kind::failure, "crashed: signal 11 (SIGSEGV)");
    return 0;
}

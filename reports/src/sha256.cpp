#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/reports/sha256.hpp"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <memory>

namespace ocpaudit {

std::string sha256_file(const std::string& path)
{
    const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
    if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("OpenSSL: cannot initialise SHA-256");
    // NOTE: plain POSIX reads: a std::ifstream costs more to open than hashing a
    // small solution file does. Nothing below throws, so the descriptor is closed
    // once, after the loop.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw_input_error(path, "a file that cannot be opened", "a readable file");
    std::array<char, 1 << 16> buf; // NOTE: not zero-filled: only what read() wrote is hashed
    for (;;) {
        const ssize_t n = ::read(fd, buf.data(), buf.size());
        if (n < 0 && errno == EINTR) continue;
        // NOTE: a read error (a directory: EISDIR) ends the digest as the end of
        // the file would; the reader, which runs next, names the defect.
        if (n <= 0) break;
        EVP_DigestUpdate(ctx.get(), buf.data(), static_cast<std::size_t>(n));
    }
    ::close(fd);
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int len = 0;
    EVP_DigestFinal_ex(ctx.get(), md.data(), &len);
    std::string hex;
    for (unsigned int i = 0; i < len; ++i) hex += fmt::format("{:02x}", md[i]);
    return hex;
}

} // namespace ocpaudit

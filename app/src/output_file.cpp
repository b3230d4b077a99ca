#include "output_file.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace ocpaudit::app {

namespace {

[[noreturn]] void cannot_write(const std::string& option, const std::string& path)
{
    throw_input_error(fmt::format("{} {}", option, path), "a file that cannot be written", "a writable path");
}

bool is_special(const std::string& path)
{
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

/// A temporary file beside @p path (the rename stays on one file system), open
/// for writing; its name is returned through @p name.
int make_temporary(const std::string& path, std::string& name)
{
    const std::filesystem::path target(path);
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string pattern = (dir / ("." + target.filename().string() + ".ocpaudit-XXXXXX")).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const int fd = ::mkstemp(buffer.data());
    if (fd >= 0) {
        // NOTE: mkstemp makes it 0600; a report is as readable as any file the user writes.
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::fchmod(fd, 0666 & ~mask);
        name = buffer.data();
    }
    return fd;
}

bool write_all(int fd, const std::string& text)
{
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    return true;
}

} // namespace

void write_output(const std::string& option, const std::string& path, const std::string& text)
{
    if (is_special(path)) {
        const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
        const bool ok = fd >= 0 && write_all(fd, text);
        if (fd >= 0) ::close(fd);
        if (!ok) cannot_write(option, path);
        return;
    }
    std::string temporary;
    const int fd = make_temporary(path, temporary);
    if (fd < 0) cannot_write(option, path);
    const bool written = write_all(fd, text);
    const bool closed = ::close(fd) == 0;
    if (!written || !closed || ::rename(temporary.c_str(), path.c_str()) != 0) {
        ::unlink(temporary.c_str());
        cannot_write(option, path);
    }
}

void check_writable(const std::string& option, const std::string& path)
{
    if (is_special(path)) {
        if (::access(path.c_str(), W_OK) != 0) cannot_write(option, path);
        return;
    }
    std::string temporary;
    const int fd = make_temporary(path, temporary);
    if (fd < 0) cannot_write(option, path);
    ::close(fd);
    ::unlink(temporary.c_str());
}

void write_output_with(const std::string& option, const std::string& path,
                       const std::function<void(const std::string& temporary)>& write)
{
    if (is_special(path)) {
        write(path);
        return;
    }
    std::string temporary;
    const int fd = make_temporary(path, temporary);
    if (fd < 0) cannot_write(option, path);
    ::close(fd);
    try {
        write(temporary);
    } catch (...) {
        ::unlink(temporary.c_str());
        throw;
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        ::unlink(temporary.c_str());
        cannot_write(option, path);
    }
}

} // namespace ocpaudit::app

#include "jamdem/io/file_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

#include "jamdem/core/error.hpp"

namespace jamdem {

namespace {

int open_lock_file(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
        throw IoError(fmt::format("{}: cannot open the lock file ({})", path, std::strerror(errno)));
    }
    return fd;
}

int lock(int fd, int operation) {
    int rc = 0;
    do rc = ::flock(fd, operation);
    while (rc != 0 && errno == EINTR);
    return rc == 0 ? 0 : errno;
}

[[noreturn]] void lock_failed(int fd, const std::string& path, int error) {
    ::close(fd);
    throw IoError(fmt::format("{}: cannot lock ({})", path, std::strerror(error)));
}

std::string holder(int fd) {
    char text[256] = {};
    const ssize_t got = ::pread(fd, text, sizeof text - 1, 0);
    std::string s(text, got > 0 ? static_cast<std::size_t>(got) : 0);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
    return s;
}

void write_holder(int fd) {
    char host[HOST_NAME_MAX + 1] = {};
    if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "?");
    const std::string text = fmt::format("{} {}\n", static_cast<long>(::getpid()), host);
    // Best effort: the holder's name only serves messages, the lock itself is flock's.
    if (::ftruncate(fd, 0) == 0) {
        [[maybe_unused]] const ssize_t wrote = ::pwrite(fd, text.data(), text.size(), 0);
    }
}

}  // namespace

FileLock FileLock::try_acquire(const std::string& path, const std::string& what) {
    const int fd = open_lock_file(path);
    const int error = lock(fd, LOCK_EX | LOCK_NB);
    if (error == EWOULDBLOCK) {
        const std::string who = holder(fd);
        ::close(fd);
        const auto space = who.find(' ');
        if (space == std::string::npos) {
            throw BusyError(fmt::format("{}: in use by another process (lock file {})", what, path));
        }
        throw BusyError(fmt::format("{}: in use by process {} on {} (lock file {}); wait for it "
                                    "to finish or stop it",
                                    what, who.substr(0, space), who.substr(space + 1), path));
    }
    if (error != 0) lock_failed(fd, path, error);
    write_holder(fd);
    return FileLock(fd);
}

FileLock FileLock::acquire(const std::string& path) {
    const int fd = open_lock_file(path);
    const int error = lock(fd, LOCK_EX);
    if (error != 0) lock_failed(fd, path, error);
    write_holder(fd);
    return FileLock(fd);
}

FileLock::~FileLock() {
    if (fd_ >= 0) ::close(fd_);
}

}  // namespace jamdem

#include "jamdem/io/text_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <zlib.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

#include "jamdem/core/error.hpp"

namespace jamdem {

std::string gzip(const std::string& content) {
    z_stream z{};
    // windowBits 15 + 16: a gzip header and trailer around the deflate stream.
    if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
        Z_OK) {
        throw std::bad_alloc();
    }
    std::string out(deflateBound(&z, static_cast<uLong>(content.size())), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(content.data()));
    z.avail_in = static_cast<uInt>(content.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int status = deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    // deflateBound leaves room for the whole stream: anything else is a bug.
    if (status != Z_STREAM_END) throw std::logic_error("gzip: deflate did not finish");
    return out;
}

std::string read_maybe_gzipped(const std::string& path) {
    gzFile file = gzopen(path.c_str(), "rb");
    if (file == nullptr) {
        throw FileError(fmt::format("{}: cannot open ({})", path, std::strerror(errno)));
    }
    std::string content;
    char buffer[1 << 16];
    int got = 0;
    while ((got = gzread(file, buffer, sizeof buffer)) > 0) content.append(buffer, got);
    int error = Z_OK;
    const char* message = gzerror(file, &error);
    std::string reason = error != Z_OK && error != Z_STREAM_END ? message : "";
    if (error == Z_ERRNO) reason = std::strerror(errno);
    gzclose(file);
    if (got < 0 || !reason.empty()) {
        throw FileError(fmt::format("{}: read error ({})", path, reason));
    }
    return content;
}

namespace {

// Unique within the process; with the PID, unique among the processes sharing a directory.
std::atomic<unsigned long> temporary_counter{0};

[[noreturn]] void write_failed(const std::string& path, int error) {
    throw IoError(fmt::format("{}: cannot write ({})", path, std::strerror(error)));
}

}  // namespace

void write_atomically(const std::string& path, const std::string& content) {
    const std::string temporary =
        fmt::format("{}.tmp.{}.{}", path, static_cast<long>(getpid()), temporary_counter++);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) write_failed(path, errno);
    const char* data = content.data();
    std::size_t left = content.size();
    int error = 0;
    while (left > 0 && error == 0) {
        const ssize_t wrote = ::write(fd, data, left);
        if (wrote < 0) {
            if (errno != EINTR) error = errno;
            continue;
        }
        data += wrote;
        left -= static_cast<std::size_t>(wrote);
    }
    // Network file systems may report a full disk only when the file is closed.
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
    if (error != 0) {
        ::unlink(temporary.c_str());
        write_failed(path, error);
    }
}

}  // namespace jamdem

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

// Large enough that a write() call costs little against the bytes it moves.
constexpr std::size_t kBufferBytes = std::size_t{1} << 20;

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)),
      temporary_(fmt::format("{}.tmp.{}.{}", path_, static_cast<long>(getpid()),
                             temporary_counter++)) {
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd_ < 0) write_failed(path_, errno);
    buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) {  // not committed: an exception is on its way
        ::close(fd_);
        ::unlink(temporary_.c_str());
    }
}

void AtomicFile::write(std::string_view bytes) {
    if (buffer_.size() + bytes.size() > kBufferBytes) flush();
    if (bytes.size() >= kBufferBytes) {
        write_through(bytes);
    } else {
        buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
    }
}

void AtomicFile::flush() {
    write_through({buffer_.data(), buffer_.size()});
    buffer_.clear();
}

void AtomicFile::write_through(std::string_view bytes) {
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t wrote = ::write(fd_, data, left);
        if (wrote < 0) {
            if (errno != EINTR) write_failed(path_, errno);  // the destructor removes the file
            continue;
        }
        data += wrote;
        left -= static_cast<std::size_t>(wrote);
    }
    written_ += bytes.size();
}

void AtomicFile::commit() {
    flush();
    // Network file systems may report a full disk only when the file is closed.
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0 || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
        const int error = errno;
        ::unlink(temporary_.c_str());
        write_failed(path_, error);
    }
}

void write_atomically(const std::string& path, std::string_view content) {
    AtomicFile file(path);
    file.write(content);
    file.commit();
}

}  // namespace jamdem

#pragma once
/// Whole-file input (plain or gzip, read transparently through zlib) and atomic output.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace jamdem {

/// The file's content, decompressed if it is gzip. Throws FileError (an InputError) naming the
/// file and the system's reason.
std::string read_maybe_gzipped(const std::string& path);

/// `content` as a gzip stream (zlib, default level), which read_maybe_gzipped() reads back.
std::string gzip(const std::string& content);

/// A file written in pieces under a temporary name beside `path` (path.tmp.<pid>.<n>, a name no
/// other writer uses) and renamed over `path` by commit(), so that a reader, a concurrent writer
/// or a run killed mid-write never sees a partial file, and a large file (a checkpoint) never
/// has to be held in memory whole. Writes go through a buffer. Throws IoError naming `path` and
/// the system's reason ("No space left on device") on failure; a file not committed leaves no
/// temporary behind.
class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();

    void write(std::string_view bytes);
    /// Flushes, closes and renames the file into place.
    void commit();
    std::uint64_t size() const { return written_ + buffer_.size(); }

private:
    void flush();
    void write_through(std::string_view bytes);

    std::string path_;
    std::string temporary_;
    int fd_ = -1;
    std::vector<char> buffer_;
    std::uint64_t written_ = 0;
};

/// `content` as one AtomicFile.
void write_atomically(const std::string& path, std::string_view content);

}  // namespace jamdem

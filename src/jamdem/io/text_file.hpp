#pragma once
/// Whole-file input (plain or gzip, read transparently through zlib) and atomic output.
#include <string>

namespace jamdem {

/// The file's content, decompressed if it is gzip. Throws FileError (an InputError) naming the
/// file and the system's reason.
std::string read_maybe_gzipped(const std::string& path);

/// `content` as a gzip stream (zlib, default level), which read_maybe_gzipped() reads back.
std::string gzip(const std::string& content);

/// Writes `content` to a temporary file beside `path` (path.tmp.<pid>.<n>, a name no other
/// writer uses), then renames it over `path`, so that a reader, a concurrent writer or a run
/// killed mid-write never sees a partial file. Throws IoError naming `path` and the system's
/// reason ("No space left on device") on failure, leaving no temporary behind.
void write_atomically(const std::string& path, const std::string& content);

}  // namespace jamdem

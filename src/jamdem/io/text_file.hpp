#pragma once
/// Whole-file text input (plain or gzip, read transparently through zlib) (atomic output arrives with the run directory).
#include <string>

namespace jamdem {

/// The file's content, decompressed if it is gzip. Throws InputError naming the file.
std::string read_maybe_gzipped(const std::string& path);

}  // namespace jamdem

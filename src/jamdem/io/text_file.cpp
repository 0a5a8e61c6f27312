#include "jamdem/io/text_file.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "jamdem/core/error.hpp"

namespace jamdem {

std::string read_maybe_gzipped(const std::string& path) {
    gzFile file = gzopen(path.c_str(), "rb");
    if (file == nullptr) {
        throw InputError(fmt::format("{}: cannot open ({})", path, std::strerror(errno)));
    }
    std::string content;
    char buffer[1 << 16];
    int got = 0;
    while ((got = gzread(file, buffer, sizeof buffer)) > 0) content.append(buffer, got);
    int error = Z_OK;
    const char* message = gzerror(file, &error);
    const std::string reason = error != Z_OK && error != Z_STREAM_END ? message : "";
    gzclose(file);
    if (got < 0 || !reason.empty()) {
        throw InputError(fmt::format("{}: read error ({})", path, reason));
    }
    return content;
}

}  // namespace jamdem

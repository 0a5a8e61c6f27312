#include "jamdem/io/text_file.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "jamdem/core/error.hpp"

namespace jamdem {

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
    const std::string reason = error != Z_OK && error != Z_STREAM_END ? message : "";
    gzclose(file);
    if (got < 0 || !reason.empty()) {
        throw FileError(fmt::format("{}: read error ({})", path, reason));
    }
    return content;
}

void write_atomically(const std::string& path, const std::string& content) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.flush();
        if (!out) {
            std::remove(temporary.c_str());
            throw FileError(fmt::format("{}: cannot write", path));
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        throw FileError(fmt::format("{}: cannot write ({})", path, reason));
    }
}

}  // namespace jamdem

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "jamdem/core/error.hpp"
#include "jamdem/io/text_file.hpp"

namespace jamdem {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(testing::TempDir()) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Pieces smaller and larger than the file's buffer, in any mix, give the bytes in order.
TEST(AtomicFile, PiecesOfAnySizeArriveInOrder) {
    const fs::path dir = fresh_dir("jamdem_atomic_pieces");
    const std::string path = (dir / "out.bin").string();
    std::string expected;
    {
        AtomicFile file(path);
        for (std::size_t n : {std::size_t{3}, std::size_t{1} << 21, std::size_t{17},
                              (std::size_t{1} << 20) - 5, std::size_t{0}, std::size_t{9}}) {
            const std::string piece(n, static_cast<char>('a' + expected.size() % 26));
            file.write(piece);
            expected += piece;
            EXPECT_EQ(file.size(), expected.size());
        }
        EXPECT_FALSE(fs::exists(path));  // not before commit()
        file.commit();
    }
    EXPECT_EQ(read_maybe_gzipped(path), expected);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

// A file abandoned before commit() (an exception on its way) leaves nothing behind, and the
// file it was to replace untouched.
TEST(AtomicFile, UncommittedLeavesThePreviousFile) {
    const fs::path dir = fresh_dir("jamdem_atomic_abandoned");
    const std::string path = (dir / "out.txt").string();
    write_atomically(path, "previous\n");
    {
        AtomicFile file(path);
        file.write(std::string(3u << 20, 'x'));
    }
    EXPECT_EQ(read_maybe_gzipped(path), "previous\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, UnwritablePlaceNamesThePath) {
    const std::string path = (fresh_dir("jamdem_atomic_missing") / "no" / "out.txt").string();
    try {
        AtomicFile file(path);
        FAIL() << "opened a file in a missing directory";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace jamdem

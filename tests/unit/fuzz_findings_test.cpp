// Every input that once made a fuzz target fail (tests/fuzz, preset fuzz), replayed through the
// same target in the default suite: each must now end in an InputError or a result, never a
// crash or another exception (under the asan preset, never a sanitizer report either).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/targets.hpp"

namespace jamdem {
namespace {

namespace fs = std::filesystem;

class FuzzFindings : public testing::TestWithParam<const char*> {};

TEST_P(FuzzFindings, EveryPastFindingEndsInAnInputErrorOrAResult) {
    const fuzz::Target target = fuzz::target(GetParam());
    ASSERT_NE(target, nullptr);
    const fs::path dir = fs::path(JAMDEM_TEST_DATA_DIR) / "fuzz" / GetParam();
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in), {}};
        SCOPED_TRACE(entry.path().string());
        EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
        ++files;
    }
    EXPECT_GT(files, 0u);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzFindings,
                         testing::Values("run_config", "sweep_config", "lammps_dump",
                                         "lammps_data", "checkpoint", "analysis"),
                         [](const auto& target_name) { return std::string(target_name.param); });

}  // namespace
}  // namespace jamdem

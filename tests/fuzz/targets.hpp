#pragma once
/// The fuzz targets' bodies, shared by the libFuzzer executables (fuzz_main.cpp, preset fuzz)
/// and by the regression test that replays every past finding in the default suite
/// (FuzzFindings, tests/unit/fuzz_findings_test.cpp). Each takes arbitrary bytes, catches only
/// InputError (the one allowed answer to bad input) and lets everything else escape: a crash,
/// a sanitizer report or any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace jamdem::fuzz {

using Target = void (*)(const std::uint8_t* data, std::size_t size);

void run_config(const std::uint8_t* data, std::size_t size);     // TOML run config + resolve
void sweep_config(const std::uint8_t* data, std::size_t size);   // TOML sweep file + points
void lammps_dump(const std::uint8_t* data, std::size_t size);    // dump text
void lammps_data(const std::uint8_t* data, std::size_t size);    // data file text
void checkpoint(const std::uint8_t* data, std::size_t size);     // checkpoint.bin bytes
void analysis(const std::uint8_t* data, std::size_t size);       // any packing → analyze_state

/// The target of that name (run_config, ...), nullptr for none.
Target target(std::string_view name);

}  // namespace jamdem::fuzz

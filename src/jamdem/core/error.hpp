#pragma once
/// Error types of the three tiers (docs/ARCHITECTURE.md, "Errors"):
/// - JAMDEM_ASSERT: a broken invariant, checked in debug builds only.
/// - InputError: bad input found at the edge (config, CLI, files); the CLI prints the one-line
///   message and exits with code 2. The message names the key or file and the allowed range.
///   FileError, a kind of InputError, is a file that cannot be opened, read or written (the
///   Python module raises OSError for it, ValueError for other input errors).
/// - SimulationError: a run going wrong (NaN, deep overlap, blow-up); names particle, step, values
///   and what to change. The CLI exits with code 3.
#include <cassert>
#include <stdexcept>
#include <string>

#define JAMDEM_ASSERT(cond) assert(cond)

namespace jamdem {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct FileError : InputError {
    using InputError::InputError;
};

struct SimulationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace jamdem

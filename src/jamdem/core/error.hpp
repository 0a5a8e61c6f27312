#pragma once
/// Error types (docs/ARCHITECTURE.md, "Errors"); the CLI prints the one-line message and exits
/// with the code given:
/// - JAMDEM_ASSERT: a broken invariant, checked in debug builds only.
/// - InputError (2): bad input found at the edge (config, CLI, input files). The message names
///   the key or file and the allowed range. FileError, a kind of InputError, is an input file
///   that cannot be opened or read (the Python module raises OSError for it, ValueError for
///   other input errors).
/// - SimulationError (3): a run going wrong (NaN, deep overlap, blow-up); names particle, step,
///   values and what to change.
/// - IoError (4): the operating system refused to write, rename, lock or list a file (disk
///   full, permission denied); names the file and the system's reason (Python: OSError).
/// - BusyError (5): a run directory is locked by another live process; names its PID and host.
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

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct BusyError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace jamdem

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <system_error>

#include "commands.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/version.hpp"

namespace {

// Exit codes (README.md): 2 bad input, 3 simulation stopped, 4 I/O or resource failure,
// 5 directory busy, 1 an internal error (a bug).
int run(int argc, char** argv) {
    CLI::App app{"jamdem: DEM and analysis of jammed bidisperse sphere packings"};
    app.set_version_flag("--version", fmt::format("{} (git {})", jamdem::version, jamdem::git_commit()));
    app.require_subcommand(1);
    jamdem::cli::add_regimes(app);
    jamdem::cli::add_run(app);
    jamdem::cli::add_sweep(app);
    jamdem::cli::add_analyze(app);
    jamdem::cli::add_furnas(app);
    jamdem::cli::add_branch(app);
    jamdem::cli::add_config(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        fmt::print(stderr, "jamdem: error: {} (see jamdem --help)\n", e.what());
        return 2;
    } catch (const jamdem::InputError& e) {
        fmt::print(stderr, "jamdem: error: {}\n", e.what());
        return 2;
    } catch (const jamdem::SimulationError& e) {
        fmt::print(stderr, "jamdem: simulation stopped: {}\n", e.what());
        return 3;
    } catch (const jamdem::IoError& e) {
        fmt::print(stderr, "jamdem: I/O error: {}\n", e.what());
        return 4;
    } catch (const std::filesystem::filesystem_error& e) {
        fmt::print(stderr, "jamdem: I/O error: {}: {}\n", e.path1().string(), e.code().message());
        return 4;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "jamdem: out of memory\n");
        return 4;
    } catch (const std::system_error& e) {  // a failed write to stdout, a thread not started
        fmt::print(stderr, "jamdem: system error: {}\n", e.what());
        return 4;
    } catch (const jamdem::BusyError& e) {
        fmt::print(stderr, "jamdem: busy: {}\n", e.what());
        return 5;
    }
    // Output written to a full device fails only when the buffer is flushed.
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
        fmt::print(stderr, "jamdem: I/O error: standard output: cannot write ({})\n",
                   errno != 0 ? std::strerror(errno) : "write error");
        return 4;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "jamdem: internal error (please report): %s\n", e.what());
        return 1;
    } catch (...) {
        std::fprintf(stderr, "jamdem: internal error (please report): unknown exception\n");
        return 1;
    }
}

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <thread>

#include "commands.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/protocol/sweep.hpp"

#ifdef JAMDEM_HAVE_MPI
#include <mpi.h>
#endif

namespace jamdem::cli {

namespace {

#ifdef JAMDEM_HAVE_MPI
// Under mpirun the ranks share the points: each takes the next one, longest first, from a
// counter on rank 0 (MPI one-sided fetch-and-add), which balances the load dynamically however
// unequal the points are. The run directories are the results: rank 0 afterwards reads every
// finished point back through the ordinary sweep, which writes the tables.
class MpiSession {
public:
    MpiSession() {
        active_ = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
        if (!active_) return;
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
    ~MpiSession() {
        if (active_) MPI_Finalize();
    }
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }

    void run_points(const std::vector<SweepPoint>& points, bool quiet) const {
        const std::vector<std::size_t> order = longest_first(points);
        std::int64_t* counter = nullptr;
        MPI_Win window;
        MPI_Win_allocate(rank_ == 0 ? sizeof(std::int64_t) : 0, sizeof(std::int64_t),
                         MPI_INFO_NULL, MPI_COMM_WORLD, &counter, &window);
        if (rank_ == 0) {
            MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, window);
            *counter = 0;
            MPI_Win_unlock(0, window);
        }
        MPI_Barrier(MPI_COMM_WORLD);
        for (;;) {
            const std::int64_t one = 1;
            std::int64_t k = 0;
            MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, window);
            MPI_Fetch_and_op(&one, &k, MPI_INT64_T, 0, 0, MPI_SUM, window);
            MPI_Win_unlock(0, window);
            if (k >= static_cast<std::int64_t>(order.size())) break;
            const SweepPoint& point = points[order[static_cast<std::size_t>(k)]];
            try {
                run_point(point);
                if (!quiet) fmt::print("rank {}: point {} done\n", rank_, point.name);
            } catch (const std::exception& e) {
                fmt::print(stderr, "rank {}: point {} failed: {}\n", rank_, point.name, e.what());
            }
            std::fflush(stdout);
        }
        MPI_Barrier(MPI_COMM_WORLD);
        MPI_Win_free(&window);
    }

private:
    bool active_ = false;
    int rank_ = 0;
    int size_ = 1;
};
#endif

struct SweepOptions {
    std::string path;
    std::vector<std::string> overrides;
    std::string output;
    int jobs = 0;
    bool quiet = false;
    bool tables_only = false;
};

void print_points(const std::vector<PointResult>& results, const std::string& directory) {
    fmt::print("{:>6} {:>6} {:>5} {:>8} {:>8} {:>7} {:>7} {:>8}\n", "δ", "X_S", "seed", "φ_J",
               "±", "n_L", "n_S", "φ_J^c");
    for (const PointResult& r : results) {
        fmt::print("{:>6.3f} {:>6.3f} {:>5} {:>8.4f} {:>8.4f} {:>7.3f} {:>7.3f} {:>8}\n",
                   r.point.size_ratio, r.point.x_small, r.point.seed, r.branch.phi_j,
                   r.branch.phi_j_resolution, r.branch.n_large, r.branch.n_small,
                   r.branch.second_transition ? fmt::format("{:.4f}", r.branch.phi_jc) : "-");
    }
    fmt::print("tables: {0}/points.csv, {0}/summary.csv, {0}/furnas.csv\n", directory);
}

// --tables-only: the tables of the points already finished, nothing computed.
void tables_only(const SweepConfig& sweep, std::size_t total) {
    const FinishedPoints found = write_finished_tables(sweep);
    fmt::print("jamdem sweep: {} of {} points finished in {}/ (nothing computed); {} runs not "
               "finished{}{}\n",
               found.finished.size(), total, sweep.directory, found.unfinished_runs.size(),
               found.unfinished_runs.empty() ? "" : ", first ",
               found.unfinished_runs.empty() ? "" : found.unfinished_runs.front());
    print_points(found.finished, sweep.directory);
}

void sweep_command(const SweepOptions& options) {
    std::vector<std::string> overrides = options.overrides;
    if (!options.output.empty()) overrides.push_back("sweep.directory=" + options.output);
    const SweepConfig sweep = read_sweep_config(options.path, overrides);
    const std::vector<SweepPoint> points = sweep_points(sweep);
    const std::size_t total = points.size();
    if (options.tables_only) {
        tables_only(sweep, total);
        return;
    }
#ifdef JAMDEM_HAVE_MPI
    const MpiSession mpi;
    if (mpi.size() > 1) {
        if (mpi.rank() == 0) {
            fmt::print("jamdem sweep: {} points over {} MPI ranks, in {}/\n", total, mpi.size(),
                       sweep.directory);
            std::fflush(stdout);
            std::error_code ec;
            std::filesystem::create_directories(std::filesystem::path(sweep.directory) / "points", ec);
        }
        mpi.run_points(points, options.quiet);
        if (mpi.rank() != 0) return;
    }
#endif
    const int jobs = options.jobs > 0 ? options.jobs
                                      : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    fmt::print("jamdem sweep: {} points ({} δ × {} X_S × {} seeds; δ = 1 and X_S = 0 are one "
               "monodisperse run per seed): {} runs, {} at a time, in {}/\n",
               total, sweep.size_ratios.size(), sweep.x_small.size(), sweep.seeds.size(),
               longest_first(points).size(), jobs, sweep.directory);
    std::fflush(stdout);
    const bool terminal = !options.quiet && isatty(fileno(stderr)) != 0;
    const auto progress = [&](const SweepProgress& p) {
        if (!p.busy.empty()) {
            if (!options.quiet) {
                fmt::print("{}point {} skipped for now: {}\n", terminal ? "\n" : "", p.point,
                           p.busy);
            }
        } else {
            const std::string eta = p.eta_seconds < 0
                                        ? "?"
                                        : fmt::format("{:.0f} min", std::ceil(p.eta_seconds / 60.0));
            if (terminal) {
                fmt::print(stderr, "\rpoints {}/{}  ETA {}   ", p.done, p.total, eta);
            } else if (!options.quiet) {
                fmt::print("points {}/{} done ({} {}), ETA {}\n", p.done, p.total, p.point,
                           p.computed ? "computed" : "read back", eta);
            }
        }
        std::fflush(stderr);
        std::fflush(stdout);
    };
    const std::vector<PointResult> results = run_sweep(sweep, jobs, progress);
    if (terminal) fmt::print(stderr, "\n");
    print_points(results, sweep.directory);
}

}  // namespace

void add_sweep(CLI::App& app) {
    auto options = std::make_shared<SweepOptions>();
    CLI::App* command = app.add_subcommand(
        "sweep", "one run per (delta, X_S, seed) of a sweep file, in parallel; resumable");
    command->add_option("file", options->path, "sweep TOML file ([sweep] + run sections)")
        ->required();
    command->add_option("--set", options->overrides, "override a key: section.key=value")
        ->take_all();
    command->add_option("--output,-o", options->output, "sweep directory (sweep.directory)");
    command->add_option("--jobs,-j", options->jobs, "points run at once (default: all cores)")
        ->check(CLI::Range(1, 4096));
    command->add_flag("--quiet,-q", options->quiet, "no progress lines");
    command->add_flag("--tables-only", options->tables_only,
                      "compute nothing: write the tables of the points already finished");
    command->callback([options] { sweep_command(*options); });
}

}  // namespace jamdem::cli

#include "jamdem/protocol/sweep.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <set>
#include <thread>

#include "jamdem/analysis/furnas.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/io/file_lock.hpp"
#include "jamdem/io/text_file.hpp"
#include "jamdem/protocol/run.hpp"

namespace jamdem {

namespace fs = std::filesystem;

std::vector<SweepPoint> sweep_points(const SweepConfig& sweep) {
    std::vector<double> ratios = sweep.size_ratios;
    std::vector<double> xs = sweep.x_small;
    std::sort(ratios.begin(), ratios.end());
    std::sort(xs.begin(), xs.end());
    ratios.erase(std::unique(ratios.begin(), ratios.end()), ratios.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    std::vector<std::uint64_t> seeds = sweep.seeds;
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());

    std::vector<SweepPoint> points;
    for (double d : ratios) {
        const std::vector<double> point_xs = d >= 1.0 ? std::vector<double>{0.0} : xs;
        for (double x : point_xs) {
            for (std::uint64_t seed : seeds) {
                SweepPoint p;
                p.size_ratio = d;
                p.x_small = x;
                p.seed = seed;
                // X_S = 0 is the monodisperse packing whatever δ: one run serves every δ.
                const double run_ratio = x == 0.0 ? 1.0 : d;
                p.name = fmt::format("d{:.4g}_x{:.4g}_s{}", run_ratio, x, seed);
                p.config = sweep.base;
                p.config.system.size_ratio = run_ratio;
                p.config.system.x_small = x;
                p.config.system.seed = seed;
                p.config.output.directory = (fs::path(sweep.directory) / "points" / p.name).string();
                p.config.output.threads = 1;
                try {
                    resolve_run(p.config);
                } catch (const InputError& e) {
                    throw InputError(fmt::format("sweep point {}: {}", p.name, e.what()));
                }
                points.push_back(std::move(p));
            }
        }
    }
    return points;
}

namespace {

PointResult point_result(const SweepPoint& point, const RunOutcome& outcome) {
    const ResolvedRun resolved = resolve_run(point.config);
    PointResult r;
    r.point = point;
    r.large = resolved.large;
    r.small = resolved.small;
    r.x_small_realised = resolved.x_small;
    r.branch = outcome.branch;
    r.wall_seconds = outcome.wall_seconds;
    r.computed = !outcome.already_complete;
    return r;
}

}  // namespace

PointResult run_point(const SweepPoint& point, const std::function<bool()>& cancelled) {
    return point_result(point, execute_run(point.config, {}, cancelled));
}

FinishedPoints write_finished_tables(const SweepConfig& sweep) {
    std::error_code ec;
    const bool has_points = fs::is_directory(fs::path(sweep.directory) / "points", ec);
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory) {
        throw IoError(fmt::format("sweep.directory = {}: cannot inspect ({})", sweep.directory,
                                  ec.message()));
    }
    if (!has_points) {
        throw InputError(fmt::format("sweep.directory = {}: holds no points/ directory, so no "
                                     "finished points to tabulate",
                                     sweep.directory));
    }
    FinishedPoints found;
    std::set<std::string> unfinished;
    for (const SweepPoint& point : sweep_points(sweep)) {
        if (const std::optional<RunOutcome> outcome = read_finished_run(point.config)) {
            found.finished.push_back(point_result(point, *outcome));
        } else if (unfinished.insert(point.name).second) {
            found.unfinished_runs.push_back(point.name);
        }
    }
    write_sweep_tables(sweep, found.finished);
    return found;
}

std::vector<std::size_t> longest_first(const std::vector<SweepPoint>& points) {
    std::vector<double> cost(points.size());
    std::vector<std::size_t> order;
    std::set<std::string> names;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!names.insert(points[i].name).second) continue;  // a run shared with an earlier point
        const ResolvedRun r = resolve_run(points[i].config);
        cost[i] = static_cast<double>(r.large + r.small) * r.reference_contact_time / r.time_step;
        order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
    return order;
}

namespace {

const char* status_name(JammingStatus s) {
    switch (s) {
        case JammingStatus::found: return "found";
        case JammingStatus::always_jammed: return "always_jammed";
        case JammingStatus::never_jammed: return "never_jammed";
    }
    return "?";
}

struct MeanSpread {
    double mean = std::numeric_limits<double>::quiet_NaN();
    double spread = std::numeric_limits<double>::quiet_NaN();  // sample standard deviation
};

MeanSpread mean_spread(const std::vector<double>& v) {
    MeanSpread m;
    if (v.empty()) return m;
    m.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double sq = 0.0;
    for (double x : v) sq += (x - m.mean) * (x - m.mean);
    m.spread = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
    return m;
}

std::string number(double v) { return std::isnan(v) ? "nan" : fmt::format("{:.10g}", v); }

}  // namespace

namespace {

enum class Failure { none, simulation, input, io };

// The exit class of a failed point: the gravest over the points decides the sweep's.
Failure failure_of(const std::exception& e) {
    if (dynamic_cast<const IoError*>(&e) != nullptr) return Failure::io;
    if (dynamic_cast<const InputError*>(&e) != nullptr) return Failure::input;
    return Failure::simulation;
}

// How long a worker waits before trying a point locked by another process again.
constexpr std::chrono::milliseconds kBusyRetry{200};

}  // namespace

std::vector<PointResult> run_sweep(const SweepConfig& sweep, int jobs,
                                   const std::function<void(const SweepProgress&)>& report,
                                   const std::function<bool()>& cancelled) {
    const std::vector<SweepPoint> points = sweep_points(sweep);
    std::atomic<bool> stop{false};  // set once `cancelled` said so: no point starts after that
    const std::function<bool()> poll = [&] {
        if (!stop && cancelled && cancelled()) stop = true;
        return stop.load();
    };
    std::error_code ec;
    fs::create_directories(fs::path(sweep.directory) / "points", ec);
    if (ec) {
        throw IoError(fmt::format("sweep.directory = {}: cannot create ({})", sweep.directory,
                                  ec.message()));
    }
    const std::vector<std::size_t> order = longest_first(points);

    std::vector<PointResult> results(points.size());
    std::vector<bool> finished(points.size(), false);
    std::vector<std::string> errors(points.size());
    std::vector<Failure> failures(points.size(), Failure::none);
    // Points are taken from `fresh` first, then from `busy`: those another process held when
    // they were tried, retried until their holder finishes (they read back as complete) or dies
    // (they resume from its checkpoint).
    std::deque<std::size_t> fresh(order.begin(), order.end());
    std::deque<std::size_t> busy;
    std::mutex mutex;
    std::size_t done = 0;
    std::size_t session_points = 0;  // points actually computed (not just found complete)
    const auto start = std::chrono::steady_clock::now();

    auto worker = [&] {
        while (!poll()) {
            std::size_t i = 0;
            bool retry = false;
            {
                std::lock_guard<std::mutex> lock(mutex);
                if (!fresh.empty()) {
                    i = fresh.front();
                    fresh.pop_front();
                } else if (!busy.empty()) {
                    i = busy.front();
                    busy.pop_front();
                    retry = true;
                } else {
                    return;
                }
            }
            if (retry) std::this_thread::sleep_for(kBusyRetry);
            PointResult r;
            std::string error;
            Failure failure = Failure::none;
            try {
                r = run_point(points[i], poll);
            } catch (const RunCancelled&) {
                return;
            } catch (const BusyError& e) {
                std::lock_guard<std::mutex> lock(mutex);
                busy.push_back(i);
                if (report && !retry) {
                    SweepProgress p;
                    p.done = done;
                    p.total = order.size();
                    p.point = points[i].name;
                    p.busy = e.what();
                    report(p);
                }
                continue;
            } catch (const std::exception& e) {
                error = e.what();
                failure = failure_of(e);
            }
            std::lock_guard<std::mutex> lock(mutex);
            ++done;
            const bool computed = error.empty() && r.computed;
            if (error.empty()) {
                results[i] = std::move(r);
                finished[i] = true;
                if (computed) ++session_points;
            } else {
                errors[i] = error;
                failures[i] = failure;
            }
            std::vector<PointResult> so_far;
            for (std::size_t j = 0; j < points.size(); ++j) {
                if (finished[j]) so_far.push_back(results[j]);
            }
            write_sweep_tables(sweep, so_far);
            if (report) {
                SweepProgress p;
                p.done = done;
                p.total = order.size();
                p.point = points[i].name;
                p.computed = computed;
                const double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                if (session_points > 0) {
                    p.eta_seconds = elapsed / static_cast<double>(done) *
                                    static_cast<double>(order.size() - done);
                }
                report(p);
            }
        }
    };
    const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(order.size())));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    // Points that share a run with one computed above read it back (it reports completion);
    // another sweep on the directory may be reading it back at the same moment.
    for (std::size_t i = 0; i < points.size() && !stop; ++i) {
        if (finished[i] || !errors[i].empty()) continue;
        for (;;) {
            try {
                results[i] = run_point(points[i]);
                finished[i] = true;
            } catch (const BusyError&) {
                std::this_thread::sleep_for(kBusyRetry);
                continue;
            } catch (const std::exception& e) {
                errors[i] = e.what();
                failures[i] = failure_of(e);
            }
            break;
        }
    }
    std::vector<PointResult> all;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (finished[i]) all.push_back(results[i]);
    }
    write_sweep_tables(sweep, all);
    if (stop) {
        throw RunCancelled(fmt::format("sweep in {} cancelled; running it again resumes it",
                                       sweep.directory));
    }

    std::string failed;
    Failure gravest = Failure::none;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (errors[i].empty()) continue;
        failed += fmt::format("\n  {}: {}", points[i].name, errors[i]);
        gravest = std::max(gravest, failures[i]);
    }
    if (!failed.empty()) {
        const std::string message = "sweep points failed (the others are in the tables; run the "
                                    "sweep again to retry them):" + failed;
        if (gravest == Failure::io) throw IoError(message);
        if (gravest == Failure::input) throw InputError(message);
        throw SimulationError(message);
    }
    return results;
}

void write_sweep_tables(const SweepConfig& sweep, const std::vector<PointResult>& results) {
    const fs::path dir(sweep.directory);
    std::string points = "size_ratio,x_small,seed,x_small_realised,large,small,status,phi_j,"
                         "phi_j_resolution,phi_j_pressure,second_transition,phi_jc,"
                         "phi_jc_resolution,n_large,n_small,n_small_star,z_network,wall_seconds,"
                         "directory\n";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::map<std::pair<double, double>, std::vector<const PointResult*>> groups;
    for (const PointResult& r : results) {
        const BranchAnalysis& b = r.branch;
        const bool found = b.status == JammingStatus::found;
        const bool second = b.second_transition;
        points += fmt::format(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", number(r.point.size_ratio),
            number(r.point.x_small), r.point.seed, number(r.x_small_realised), r.large, r.small,
            status_name(b.status), number(found ? b.phi_j : nan),
            number(found ? b.phi_j_resolution : nan),
            number(b.pressure_fit ? b.phi_j_pressure : nan), second ? 1 : 0,
            number(second ? b.phi_jc : nan), number(second ? b.phi_jc_resolution : nan),
            number(b.n_large), number(b.n_small), number(second ? b.n_small_star : nan),
            number(b.z_network), number(r.wall_seconds), "points/" + r.point.name);
        groups[{r.point.size_ratio, r.point.x_small}].push_back(&r);
    }
    std::string summary = "size_ratio,x_small,seeds,phi_j_mean,phi_j_std,second_transition_count,"
                          "phi_jc_mean,phi_jc_std,n_large_mean,n_large_std,n_small_mean,"
                          "n_small_std,n_small_star_mean,n_small_star_std\n";
    for (const auto& [key, members] : groups) {
        std::vector<double> phi_j, phi_jc, n_large, n_small, n_star;
        for (const PointResult* r : members) {
            if (r->branch.status != JammingStatus::found) continue;
            phi_j.push_back(r->branch.phi_j);
            n_large.push_back(r->branch.n_large);
            n_small.push_back(r->branch.n_small);
            if (r->branch.second_transition) {
                phi_jc.push_back(r->branch.phi_jc);
                n_star.push_back(r->branch.n_small_star);
            }
        }
        const MeanSpread a = mean_spread(phi_j), b = mean_spread(phi_jc), c = mean_spread(n_large),
                         d = mean_spread(n_small), e = mean_spread(n_star);
        summary += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", number(key.first),
                               number(key.second), members.size(), number(a.mean), number(a.spread),
                               phi_jc.size(), number(b.mean), number(b.spread), number(c.mean),
                               number(c.spread), number(d.mean), number(d.spread), number(e.mean),
                               number(e.spread));
    }
    std::string furnas = "x_small,phi_furnas\n";
    for (int i = 0; i <= 200; ++i) {
        const double x = i / 200.0;
        furnas += fmt::format("{},{}\n", number(x), number(furnas_phi_j(x, sweep.furnas_phi_rcp)));
    }
    // Two sweeps on one directory write the tables one after the other, never interleaved.
    const FileLock lock = FileLock::acquire((dir / "tables.lock").string());
    write_atomically((dir / "points.csv").string(), points);
    write_atomically((dir / "summary.csv").string(), summary);
    write_atomically((dir / "furnas.csv").string(), furnas);
}

}  // namespace jamdem

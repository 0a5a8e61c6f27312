#pragma once
/// A sweep: one run per (δ, X_S, seed) over a base RunConfig, each in its own run directory
/// (points/d<δ>_x<X_S>_s<seed>), run `jobs` at a time, longest (smallest δ) first. Because every
/// point is an ordinary run, a sweep resumes for free: finished points report completion,
/// unfinished ones resume from their checkpoints. The tables (points.csv, summary.csv,
/// furnas.csv) are derived from the points and rewritten atomically after every finished point.
/// Each run directory is locked by the run computing it (protocol/run.hpp), so two sweeps on one
/// directory share the points: each skips those the other holds, computes the rest and then
/// waits for the skipped ones, resuming any whose holder died.
/// δ = 1 is monodisperse whatever X_S, so it gets the single point X_S = 0; X_S = 0 is
/// monodisperse whatever δ, so all its points share the run d1_x0_s<seed>.
#include <functional>
#include <string>
#include <vector>

#include "jamdem/analysis/jamming.hpp"
#include "jamdem/config/sweep_config.hpp"

namespace jamdem {

struct SweepPoint {
    double size_ratio = 1.0;
    double x_small = 0.0;
    std::uint64_t seed = 1;
    std::string name;       // directory below <sweep>/points/
    RunConfig config;       // base with the point's values and output directory
};

struct PointResult {
    SweepPoint point;
    std::size_t large = 0, small = 0;
    double x_small_realised = 0.0;
    BranchAnalysis branch;
    double wall_seconds = 0.0;
    bool computed = false;  // computed or resumed now, not read back as complete
};

/// The points in table order (δ, X_S, seed ascending). Throws InputError naming the point when
/// one cannot run (e.g. too few particles for its box).
std::vector<SweepPoint> sweep_points(const SweepConfig& sweep);

/// Indices of the points that own a run (the first of those sharing one), most expensive first
/// (particles × steps per contact time), so that the long points start early and the short
/// ones fill the gaps.
std::vector<std::size_t> longest_first(const std::vector<SweepPoint>& points);

/// Runs (or resumes, or reads back if finished) one point; `cancelled` as in execute_run().
/// Throws BusyError when another process holds its run directory.
PointResult run_point(const SweepPoint& point, const std::function<bool()>& cancelled = {});

struct SweepProgress {
    std::size_t done = 0;
    std::size_t total = 0;
    double eta_seconds = -1.0;
    std::string point;      // the point just finished, or found busy
    bool computed = false;  // the point was computed (resumed) now, not read back
    std::string busy;       // non-empty: the point is locked by another process (who holds it)
};

/// What a sweep directory holds of a sweep's points: the finished points in table order, and
/// the runs not finished (not started, in progress or failed), each named once.
struct FinishedPoints {
    std::vector<PointResult> finished;
    std::vector<std::string> unfinished_runs;
};
/// Writes the tables of the points finished in the sweep directory, read back without
/// computing anything or locking any point (protocol/run.hpp, read_finished_run), so that it
/// can run beside the sweeps computing the rest; only tables.lock is taken, as by every sweep.
/// Throws InputError, before writing anything, naming sweep.directory when that holds no
/// points/, or naming a point's directory that holds a run of another configuration.
FinishedPoints write_finished_tables(const SweepConfig& sweep);

/// Runs every point not yet finished with `jobs` points at a time; returns all results in
/// table order. report is called after every finished point and when a point is first found
/// busy (from one thread at a time). Failed points are listed in one error of the gravest class
/// among them (IoError, InputError, SimulationError) after the others have finished.
/// `cancelled` (called from the point threads) stops every running point as execute_run()
/// does, starts no other, and throws RunCancelled once the tables hold the finished points.
std::vector<PointResult> run_sweep(const SweepConfig& sweep, int jobs,
                                   const std::function<void(const SweepProgress&)>& report = {},
                                   const std::function<bool()>& cancelled = {});

/// Writes points.csv, summary.csv and furnas.csv into the sweep directory, holding
/// tables.lock there while it does.
void write_sweep_tables(const SweepConfig& sweep, const std::vector<PointResult>& results);

}  // namespace jamdem

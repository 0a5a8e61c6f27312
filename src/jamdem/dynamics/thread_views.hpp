#pragma once
/// ThreadViews: for a step on several threads, each thread's own copy of the positions and
/// velocities, so that no cache line one thread writes is read by another while a step runs.
/// A thread steps its own particles in its view; after its drift it sends the few that other
/// threads' passes read (ForceSchedule::reads_of) through a buffer per pair of threads, written
/// with non-temporal stores, and after the step's barrier it copies what the others sent into
/// its view. The shared arrays get the own particles back (store) only when something outside
/// the steps reads them. Why: a line written by one core and read by another costs a transfer
/// and, at the next write, an invalidation, one at a time behind the stores before it; through
/// the views each particle another thread reads crosses once per step, in a buffer of its own
/// (`exchange_cost` in jamdem_bench compares the two). The values are the same bits, so results
/// do not change.
#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "jamdem/config/run_config.hpp"
#include "jamdem/dynamics/force_schedule.hpp"
#include "jamdem/state/particles.hpp"

namespace jamdem {

class ThreadViews {
public:
    /// Finds what each thread sends to each other one under `schedule`, and sizes the views
    /// for its particles. Each thread must then copy() before it steps on its view.
    void plan(const ForceSchedule& schedule);
    /// Whether the plan is that of this version of the schedule (ForceSchedule::version()).
    bool planned_for(const ForceSchedule& schedule) const {
        return planned_ && version_ == schedule.version();
    }
    /// Fills the thread's view from the shared arrays (after a plan, or any change made
    /// outside a step).
    void copy(int thread, const Particles& p);

    Vec3* position(int thread) { return views_[static_cast<std::size_t>(thread)].position.data(); }
    Vec3* velocity(int thread) { return views_[static_cast<std::size_t>(thread)].velocity.data(); }

    /// Sends the thread's particles that the others read, from its view; before the barrier.
    void send(int thread);
    /// Copies what the other threads sent into the thread's view; after the barrier.
    void receive(int thread);
    /// Copies the thread's own particles (those of its share when planned) from its view into
    /// the shared arrays.
    void store(int thread, Particles& p) const;

private:
    struct View {
        std::vector<Vec3> position, velocity;
    };
    // From one thread to another: the sender's particles the receiver reads, and their
    // position and velocity one after the other (16-byte aligned, as the stores need).
    struct Channel {
        std::vector<Index> particles;
        std::vector<Vec3> data;
    };
    Channel& channel(int from, int to) {
        return channels_[static_cast<std::size_t>(from * threads_ + to)];
    }

    int threads_ = 0;
    std::vector<ParticleRange> own_;  // per thread, as planned
    std::vector<View> views_;
    std::vector<Channel> channels_;  // threads × threads, [from][to]
    std::uint64_t version_ = 0;
    bool planned_ = false;
};

/// Whether a step on several threads reads the others' particles through the views or in place,
/// in the shared arrays: as `setting` says, or, for Exchange::automatic, timed. Both give the
/// same bits; which is faster depends on the case (the share of particles other threads read)
/// and on how dear the host makes line transfers at the time (other processes on its cores
/// make them dearer), so every kPeriod steps both are timed, in alternate blocks, and the
/// faster is kept until the next trial.
class ExchangeChoice {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::uint64_t kBlockSteps = 64;  // a trial: in place, views, in place, views
    static constexpr std::uint64_t kPeriod = 8192;    // steps from one trial to the next

    explicit ExchangeChoice(Exchange setting = Exchange::automatic) : setting_(setting) {}

    bool viewed() const {
        if (setting_ != Exchange::automatic) return setting_ == Exchange::copies;
        return step_ < 4 * kBlockSteps ? (step_ / kBlockSteps) % 2 == 1 : viewed_;
    }
    /// The step just taken, in the way viewed() gave, took `time`.
    void record(Clock::duration time) {
        if (setting_ != Exchange::automatic) return;
        if (step_ < 4 * kBlockSteps) trial_[viewed() ? 1 : 0] += time;
        if (++step_ == 4 * kBlockSteps) viewed_ = trial_[1] < trial_[0];
        if (step_ == kPeriod) {
            step_ = 0;
            trial_ = {};
        }
    }

private:
    Exchange setting_;
    std::uint64_t step_ = 0;  // within the period
    std::array<Clock::duration, 2> trial_{};  // in place, views
    bool viewed_ = false;
};

}  // namespace jamdem

#pragma once
/// StateSampler: the relaxation pool. A sampled state is a copy of the branch, relaxed at fixed
/// volume and measured on a worker thread (std::async), while the branch goes on untouched; at
/// most relaxation_workers() copies are in flight, and finished states are delivered in the
/// order they were sampled, so that results do not depend on the worker count. Measuring
/// (analyze_state, then static_state()) also asks the store for the state's snapshot files.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <optional>

#include "jamdem/config/run_config.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/protocol/relaxation.hpp"
#include "jamdem/protocol/resolved_run.hpp"
#include "jamdem/protocol/run_store.hpp"
#include "jamdem/protocol/static_state.hpp"

namespace jamdem {

class StateSampler {
public:
    /// Receives each state in sampling order; `relaxed_on_worker` when its relaxation steps were
    /// spent on a copy (not on the branch itself). Called on the sampling thread.
    using Deliver = std::function<void(const StaticState& state, bool relaxed_on_worker)>;

    /// `config`, `resolved` and `store` must outlive the sampler.
    StateSampler(const RunConfig& config, const ResolvedRun& resolved, RunStore& store,
                 Deliver deliver);

    /// Measures the relaxed `relaxed` (relaxed by `r`) as state `index`, on this thread.
    StaticState measure(Simulation& relaxed, std::uint64_t index,
                        const RelaxationResult& r) const;
    /// Samples state `index` of `branch` on a worker: a copy relaxed by config.relaxation, or
    /// measured as it is when `relaxed` gives the branch's own relaxation. Delivers the oldest
    /// states first while every worker is busy.
    void sample(const Simulation& branch, std::uint64_t index,
                std::optional<RelaxationResult> relaxed = {});
    /// Delivers the finished states at the front of the queue, or (wait_all) all of them.
    void collect(bool wait_all);
    /// Waits for every worker without delivering (before a run stops).
    void wait();
    /// States sampled but not yet delivered.
    std::size_t pending() const { return pending_.size(); }

private:
    void deliver_oldest();

    const RunConfig& config_;
    const ResolvedRun& resolved_;
    RunStore& store_;
    Deliver deliver_;
    int workers_ = 1;
    struct Pending {
        std::future<StaticState> state;
        bool relaxed_on_worker = false;
    };
    std::deque<Pending> pending_;  // last: destroyed first, waiting for its workers
};

}  // namespace jamdem

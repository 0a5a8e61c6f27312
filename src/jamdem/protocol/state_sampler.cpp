#include "jamdem/protocol/state_sampler.hpp"

#include <chrono>
#include <utility>

#include "jamdem/analysis/state_analysis.hpp"

namespace jamdem {

StateSampler::StateSampler(const RunConfig& config, const ResolvedRun& resolved, RunStore& store,
                           Deliver deliver)
    : config_(config), resolved_(resolved), store_(store), deliver_(std::move(deliver)),
      workers_(relaxation_workers(config, resolved)) {}

StaticState StateSampler::measure(Simulation& relaxed, std::uint64_t index,
                                  const RelaxationResult& r) const {
    const Snapshot snap = relaxed.snapshot();
    StateAnalysisOptions options;
    options.large_diameter = 2.0 * config_.material.large_radius;
    options.stiffness = config_.material.stiffness;
    options.network_energy_floor = config_.relaxation.potential_floor * resolved_.energy_scale;
    const StateAnalysis a = analyze_state(snap, resolved_.model, options);
    const StaticState s = static_state(a, index, relaxed.step_count() - r.steps, r);
    store_.save_snapshot(s, snap, a, relaxed.step_count());
    return s;
}

void StateSampler::sample(const Simulation& branch, std::uint64_t index,
                          std::optional<RelaxationResult> relaxed) {
    while (pending_.size() >= static_cast<std::size_t>(workers_)) deliver_oldest();
    auto job = [this, index, relaxed, copy = branch]() mutable {
        const RelaxationResult r =
            relaxed ? *relaxed : relax(copy, config_.relaxation, resolved_.energy_scale);
        return measure(copy, index, r);
    };
    pending_.push_back({std::async(std::launch::async, std::move(job)), !relaxed});
}

void StateSampler::deliver_oldest() {
    Pending oldest = std::move(pending_.front());
    pending_.pop_front();
    deliver_(oldest.state.get(), oldest.relaxed_on_worker);
}

void StateSampler::collect(bool wait_all) {
    while (!pending_.empty() &&
           (wait_all || pending_.front().state.wait_for(std::chrono::seconds(0)) ==
                            std::future_status::ready)) {
        deliver_oldest();
    }
}

void StateSampler::wait() {
    for (auto& job : pending_) job.state.wait();
}

}  // namespace jamdem

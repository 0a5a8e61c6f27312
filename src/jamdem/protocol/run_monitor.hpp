#pragma once
/// RunMonitor: execute_run's two hooks (run.hpp) as the branch polls them. After every 500th
/// step of a dynamic ramp, at each check inside a relaxation of the branch and after each
/// quasistatic jump it polls the cancel hook, and when
/// asked to stop waits for the state workers and throws RunCancelled, leaving the last
/// checkpoint. It sends a progress line at the first polled step of each phase of a ramp and at
/// most once per 0.5 s after it (with the ETA of the dynamic branch at the speed since the last
/// line), after each jump and at most once per 0.5 s inside a relaxation (ETA unknown: the
/// relaxations' lengths are not known in advance).
/// Neither hook changes the run's results.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "jamdem/protocol/branch.hpp"
#include "jamdem/protocol/run.hpp"
#include "jamdem/protocol/state_sampler.hpp"

namespace jamdem {

class RunMonitor {
public:
    /// The hooks may be empty; `directory` names the run when it is cancelled. The hooks must
    /// outlive the monitor.
    RunMonitor(const std::function<void(const RunProgress&)>& report,
               const std::function<bool()>& cancelled, std::string directory);

    /// A resumed run: speeds count from step `step`.
    void resume_at(std::uint64_t step) { last_report_step_ = step; }
    /// After a ramp step of `branch`; `states` are those delivered so far.
    void after_step(const Branch& branch, StateSampler& sampler, std::size_t states);
    /// After a quasistatic jump of `branch`.
    void after_jump(const Branch& branch, StateSampler& sampler, std::size_t states);
    /// At a check inside a relaxation of `branch` (every relaxation.check_every steps).
    void during_relaxation(const Branch& branch, StateSampler& sampler, std::size_t states);

private:
    void report(const Branch& branch, const StateSampler& sampler, std::size_t states,
                double eta_seconds);
    void poll_cancel(const Branch& branch, StateSampler& sampler) const;

    const std::function<void(const RunProgress&)>& report_;
    const std::function<bool()>& cancelled_;
    std::string directory_;
    std::chrono::steady_clock::time_point last_report_ = std::chrono::steady_clock::now();
    std::uint64_t last_report_step_ = 0;
    std::optional<BranchPhase> last_phase_;  // of the last line sent
};

}  // namespace jamdem

#include "jamdem/protocol/run_monitor.hpp"

#include <fmt/format.h>

#include <utility>

namespace jamdem {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

RunMonitor::RunMonitor(const std::function<void(const RunProgress&)>& report,
                       const std::function<bool()>& cancelled, std::string directory)
    : report_(report), cancelled_(cancelled), directory_(std::move(directory)) {}

void RunMonitor::after_step(const Branch& branch, StateSampler& sampler, std::size_t states) {
    const std::uint64_t step = branch.sim().step_count();
    if (step % 500 != 0) return;
    poll_cancel(branch, sampler);
    const double since = seconds_since(last_report_);
    // A new phase is reported at once, so that a caller sees every phase whatever the speed.
    const bool new_phase = !last_phase_ || *last_phase_ != branch.cursor().phase;
    if (!report_ || (since < 0.5 && !new_phase)) return;
    const double steps_per_second = static_cast<double>(step - last_report_step_) / since;
    report(branch, sampler, states, branch.remaining_steps() / steps_per_second);
}

void RunMonitor::after_jump(const Branch& branch, StateSampler& sampler, std::size_t states) {
    if (report_) report(branch, sampler, states, -1.0);
    poll_cancel(branch, sampler);
}

void RunMonitor::during_relaxation(const Branch& branch, StateSampler& sampler,
                                   std::size_t states) {
    poll_cancel(branch, sampler);
    if (report_ && seconds_since(last_report_) >= 0.5) report(branch, sampler, states, -1.0);
}

void RunMonitor::report(const Branch& branch, const StateSampler& sampler, std::size_t states,
                        double eta_seconds) {
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_report_).count();
    const std::uint64_t step = branch.sim().step_count();
    report_({phase_name(branch.cursor().phase), branch.sim().packing_fraction(),
             static_cast<double>(step - last_report_step_) / since, eta_seconds,
             states + sampler.pending()});
    last_report_ = now;
    last_report_step_ = step;
    last_phase_ = branch.cursor().phase;
}

void RunMonitor::poll_cancel(const Branch& branch, StateSampler& sampler) const {
    if (!cancelled_ || !cancelled_()) return;
    sampler.wait();
    throw RunCancelled(fmt::format("run in {} cancelled at step {}; running it again resumes it",
                                   directory_, branch.sim().step_count()));
}

}  // namespace jamdem

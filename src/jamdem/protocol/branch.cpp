#include "jamdem/protocol/branch.hpp"

#include <cmath>
#include <utility>

#include "jamdem/core/error.hpp"
#include "jamdem/protocol/health.hpp"
#include "jamdem/protocol/run_store.hpp"
#include "jamdem/protocol/schedule.hpp"

namespace jamdem {

Branch::Branch(const RunConfig& config, const ResolvedRun& resolved, Simulation sim,
               BranchCursor cursor, std::string timeseries,
               std::optional<Simulation> trial_origin)
    : config_(config), resolved_(resolved), sim_(std::move(sim)), cursor_(cursor),
      timeseries_(std::move(timeseries)), trial_origin_(std::move(trial_origin)) {
    JAMDEM_ASSERT(trial_origin_.has_value() == (cursor_.in_trial != 0));
}

void Branch::count_steps(std::uint64_t steps) { cursor_.count(steps * resolved_.particles()); }

bool Branch::begin_segment(std::uint64_t segment) {
    const auto ramp =
        decompression_ramp(config_.protocol, segment, std::log(sim_.box().lengths().x),
                           resolved_.reference_contact_time, resolved_.time_step);
    if (!ramp) return false;
    cursor_.segment = segment;
    cursor_.phase_steps = 0;
    cursor_.ramp = *ramp;
    return true;
}

void Branch::run_ramp(const std::function<void()>& after_step) {
    const bool cosine =
        cursor_.phase == BranchPhase::compress && config_.protocol.ramp == Ramp::cosine;
    while (cursor_.phase_steps < cursor_.ramp.steps) {
        const double target = ramp_log_length(cursor_.ramp, cursor_.phase_steps + 1, cosine);
        sim_.step((target - std::log(sim_.box().lengths().x)) / resolved_.time_step);
        ++cursor_.phase_steps;
        count_steps(1);
        const std::uint64_t step = sim_.step_count();
        const bool series = step % config_.output.timeseries_every == 0;
        if (series || step % config_.health.check_every == 0) {
            const Observables o = sim_.observe();
            check_health(sim_, o, config_, resolved_);
            if (series) {
                timeseries_ +=
                    timeseries_row(step, resolved_.time_step, static_cast<int>(cursor_.phase), o);
            }
        }
        after_step();
    }
}

RelaxationResult Branch::relax(const RelaxationConfig& relaxation, const FireProgress* resume,
                               const FirePause& pause) {
    const RelaxationResult r =
        jamdem::relax(sim_, relaxation, resolved_.energy_scale, resume, pause);
    count_steps(r.steps);
    return r;
}

RelaxationResult Branch::jump_to(double phi, const RelaxationConfig& relaxation,
                                 const FireProgress* resume, const FirePause& pause) {
    if (!resume) sim_.deform(std::cbrt(sim_.packing_fraction() / phi));
    const RelaxationResult r = relax(relaxation, resume, pause);
    check_health(sim_, r.final, config_, resolved_);
    timeseries_ += timeseries_row(sim_.step_count(), resolved_.time_step,
                                  static_cast<int>(cursor_.phase), r.final);
    return r;
}

double Branch::remaining_steps() const {
    const bool compressing = cursor_.phase == BranchPhase::compress;
    return remaining_dynamic_time(
        config_.protocol, compressing ? cursor_.ramp.steps - cursor_.phase_steps : 0,
        compressing ? config_.protocol.phi_max : sim_.packing_fraction(),
        resolved_.reference_contact_time, resolved_.time_step) / resolved_.time_step;
}

void Branch::begin_trial() {
    JAMDEM_ASSERT(!trial_origin_);
    trial_origin_.emplace(sim_);
    cursor_.in_trial = 1;
    cursor_.trial_series_length = timeseries_.size();
    cursor_.trial_evaluations = cursor_.decompression_evaluations;
}

void Branch::undo_trial() {
    JAMDEM_ASSERT(trial_origin_);
    cursor_.discarded_evaluations += cursor_.decompression_evaluations - cursor_.trial_evaluations;
    cursor_.decompression_evaluations = cursor_.trial_evaluations;
    sim_ = std::move(*trial_origin_);
    timeseries_.resize(cursor_.trial_series_length);
    keep_trial();
}

void Branch::keep_trial() {
    trial_origin_.reset();
    cursor_.in_trial = 0;
    cursor_.trial_series_length = 0;
    cursor_.trial_evaluations = 0;
}

}  // namespace jamdem

#include "jamdem/dynamics/fire.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace jamdem {

namespace {

constexpr double kIncrease = 1.1;      // f_inc
constexpr double kDecrease = 0.5;      // f_dec
constexpr double kAlphaStart = 0.25;   // α_start
constexpr double kAlphaShrink = 0.99;  // f_α
constexpr std::uint64_t kDelay = 20;   // N_delay: steps before dt may grow
constexpr double kMaxStepFactor = 10.0;   // dt_max / dt_0
constexpr double kMinStepFactor = 0.02;   // dt_min / dt_0

// A particle's velocity after the kick v += F dt / m_FIRE.
inline Vec3 kicked(Vec3 v, const Vec3& force, double dt, double inverse_inertia) {
    v += force * (dt * inverse_inertia);
    return v;
}

}  // namespace

MinimizeResult FireMinimizer::minimize(ParticleTeam& team, const ContactModel& elastic,
                                       double md_time_step, const FireProgress* resume,
                                       const FirePause& pause) const {
    const MinimizeSettings& settings = settings_;
    Particles& particles = team.modify();  // FIRE steps on the shared arrays
    const std::size_t n = particles.size();
    double largest = 0.0, smallest = particles.radius.empty() ? 0.0 : particles.radius[0];
    for (double r : particles.radius) {
        largest = std::max(largest, r);
        smallest = std::min(smallest, r);
    }
    // Inertia m R_max / R ∝ R² for one density: the contacts of a sphere grow as R² too.
    // Recomputed after every list rebuild, which reorders the particles.
    std::vector<double> inverse_inertia(n);
    auto set_inertia = [&] {
        for (std::size_t i = 0; i < n; ++i) {
            inverse_inertia[i] = particles.inv_mass[i] * particles.radius[i] / largest;
        }
    };
    set_inertia();
    // The MD step resolves the smallest real mass; the smallest inertia is R_max/R_min larger.
    const double dt0 = md_time_step * std::sqrt(largest / smallest);
    const double dt_max = kMaxStepFactor * dt0;
    const double dt_min = kMinStepFactor * dt0;
    // Where the minimisation is between two steps; a pause is given it, a resume starts from it.
    FireProgress at = resume ? *resume : FireProgress{0, dt0, kAlphaStart, 0};

    if (!resume) {
        for (auto& v : particles.velocity) v = {};
    }
    team.compute_forces(elastic, 0.0, 0.0);
    ForceSchedule& schedule = team.schedule();

    // Sums over particles are taken per slab, then over the slabs in order, so that they do
    // not depend on the thread count (each thread fills the entries of its own slabs).
    std::vector<double> power_by_slab, f2_by_slab, downhill_v2_by_slab, uphill_v2_by_slab;
    MinimizeResult result;
    // A resumed minimisation made its check at this step before it was paused.
    bool checked = resume != nullptr;
    for (;;) {
        if (!checked &&
            (at.steps % settings.check_every == 0 || at.steps >= settings.max_steps)) {
            const ForceTotals t =
                measure_contacts(elastic, team.box(), team.neighbors().pairs(), particles);
            double net2 = 0.0;
            for (const Vec3& f : particles.force) net2 += norm2(f);
            // Relative to the contact forces, so that it holds as well just above φ_J, where
            // they are tiny, as deep in the jammed phase. An unjammed state ends without
            // contacts (E_pot = 0), or creeping towards that with a vanishing energy.
            const bool unjammed =
                t.potential_energy <= static_cast<double>(n) * settings.energy_floor;
            const bool balanced =
                t.contacts > 0 && std::sqrt(net2 / static_cast<double>(n)) <=
                                      settings.force_ratio * t.force_sum /
                                          static_cast<double>(t.contacts);
            result.converged = unjammed || balanced;
            if (result.converged || at.steps >= settings.max_steps) break;
            if (pause) {
                const std::size_t rebuilds = team.neighbors().rebuild_count();
                pause(at);
                if (team.neighbors().rebuild_count() != rebuilds) {
                    set_inertia();
                    team.compute_forces(elastic, 0.0, 0.0);
                }
            }
        }
        checked = false;
        const auto slabs = static_cast<std::size_t>(schedule.slab_count());
        power_by_slab.resize(slabs);
        f2_by_slab.resize(slabs);
        downhill_v2_by_slab.resize(slabs);
        uphill_v2_by_slab.resize(slabs);
        const double budget = team.neighbors().inner_budget(team.box());
        // The FIRE state after this step for either sign of the power F·v, known before it is:
        // the first sweep sums |v|² after the kick for both, so that one more sweep does the
        // kick, the steering and the drift together.
        FireProgress if_downhill{at.steps + 1, at.dt, at.alpha, at.positive + 1};
        if (if_downhill.positive > kDelay) {
            if_downhill.dt = std::min(at.dt * kIncrease, dt_max);
            if_downhill.alpha *= kAlphaShrink;
        }
        FireProgress if_uphill{at.steps + 1, at.dt, at.alpha, 0};
        if (at.steps >= kDelay) {
            if_uphill.dt = std::max(at.dt * kDecrease, dt_min);
            if_uphill.alpha = kAlphaStart;
        }
        bool uphill = false;
        const std::size_t rebuilds = team.neighbors().rebuild_count();
        team.pass_in_place(elastic, [&](const auto& law, ParticleTeam::Lane& lane) {
            const ForceSchedule::Share mine = lane.share;
            Vec3* const position = lane.position;
            Vec3* const velocity = lane.velocity;
            Vec3* const force = particles.force.data();
            auto own_slabs = [&](auto&& per_slab) {
                schedule.timed(mine, [&] {
                    for (int s = mine.first; s < mine.last; ++s) {
                        per_slab(static_cast<std::size_t>(s), schedule.slab_start(s),
                                 schedule.slab_start(s + 1));
                    }
                });
            };
            auto total = [](const std::vector<double>& by_slab) {
                double sum = 0.0;
                for (double x : by_slab) sum += x;
                return sum;
            };
            own_slabs([&](std::size_t s, Index first, Index end) {
                double p = 0.0, f2 = 0.0, down2 = 0.0, up2 = 0.0;
                for (Index i = first; i < end; ++i) {
                    p += dot(force[i], velocity[i]);
                    f2 += norm2(force[i]);
                    const double m = inverse_inertia[i];
                    down2 += norm2(kicked(velocity[i], force[i], if_downhill.dt, m));
                    up2 += norm2(kicked({}, force[i], if_uphill.dt, m));
                }
                power_by_slab[s] = p;
                f2_by_slab[s] = f2;
                downhill_v2_by_slab[s] = down2;
                uphill_v2_by_slab[s] = up2;
            });
            team.barrier();
            // Every thread takes the same decision from the same sums.
            const bool up = !(total(power_by_slab) > 0.0);
            const FireProgress& next = up ? if_uphill : if_downhill;
            const double v2 = total(up ? uphill_v2_by_slab : downhill_v2_by_slab);
            const double f2 = total(f2_by_slab);
            // Steer the velocity towards the force: v ← (1 − α) v + α |v| F̂; uphill, first
            // step back half a step and stop.
            const double steer = f2 > 0.0 ? next.alpha * std::sqrt(v2 / f2) : 0.0;
            LargestDisplacements moved;
            own_slabs([&](std::size_t, Index first, Index end) {
                for (Index i = first; i < end; ++i) {
                    if (up) position[i] -= velocity[i] * (0.5 * next.dt);
                    const Vec3 v = kicked(up ? Vec3{} : velocity[i], force[i], next.dt,
                                          inverse_inertia[i]);
                    velocity[i] = v * (1.0 - next.alpha) + force[i] * steer;
                    position[i] += velocity[i] * next.dt;
                    force[i] = {};
                    const double u2 =
                        team.neighbors().inner_displacement2(i, position[i], team.box());
                    if (u2 > moved.second * moved.second) moved.add(std::sqrt(u2));
                }
            });
            if (lane.thread == 0) uphill = up;
            if (!team.check_list(lane, moved, budget)) return;
            const PairKernel kernel(law, elastic.table, team.box(), 0.0, 0.0,
                                    team.neighbors().pairs(), particles, particles.force.data());
            force_pass(kernel, schedule, lane.share);
        });
        if (team.neighbors().rebuild_count() != rebuilds) set_inertia();  // a rebuild re-sorts
        at = uphill ? if_uphill : if_downhill;
    }
    for (auto& v : particles.velocity) v = {};
    result.steps = at.steps;
    return result;
}

}  // namespace jamdem

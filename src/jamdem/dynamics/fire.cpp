/// Simulation::minimize: FIRE 2.0 with semi-implicit Euler steps (Guénolé et al., Comput. Mater.
/// Sci. 175, 109584, 2020, Algorithm 2, with their recommended parameters).
#include <algorithm>
#include <cmath>

#include "jamdem/dynamics/simulation.hpp"

namespace jamdem {

namespace {

constexpr double kIncrease = 1.1;      // f_inc
constexpr double kDecrease = 0.5;      // f_dec
constexpr double kAlphaStart = 0.25;   // α_start
constexpr double kAlphaShrink = 0.99;  // f_α
constexpr std::uint64_t kDelay = 20;   // N_delay: steps before dt may grow
constexpr double kMaxStepFactor = 10.0;   // dt_max / dt_0
constexpr double kMinStepFactor = 0.02;   // dt_min / dt_0

}  // namespace

MinimizeResult Simulation::minimize(const MinimizeSettings& settings) {
    gather();  // FIRE steps on the shared arrays
    ContactModel elastic = model_;
    const int species = elastic.table.species_count();
    for (Species a = 0; a < species; ++a) {
        for (Species b = a; b < species; ++b) {
            PairCoefficients c = elastic.table(a, b);
            c.damping = 0.0;
            elastic.table.set(a, b, c);
        }
    }
    const std::size_t n = particles_.size();
    double largest = 0.0, smallest = particles_.radius.empty() ? 0.0 : particles_.radius[0];
    for (double r : particles_.radius) {
        largest = std::max(largest, r);
        smallest = std::min(smallest, r);
    }
    // Inertia m R_max / R ∝ R² for one density: the contacts of a sphere grow as R² too.
    // Recomputed after every list rebuild, which reorders the particles.
    std::vector<double> inverse_inertia(n);
    auto set_inertia = [&] {
        for (std::size_t i = 0; i < n; ++i) {
            inverse_inertia[i] = particles_.inv_mass[i] * particles_.radius[i] / largest;
        }
    };
    set_inertia();
    // The MD step resolves the smallest real mass; the smallest inertia is R_max/R_min larger.
    const double dt0 = params_.time_step * std::sqrt(largest / smallest);
    const double dt_max = kMaxStepFactor * dt0;
    const double dt_min = kMinStepFactor * dt0;
    double dt = dt0;
    double alpha = kAlphaStart;
    std::uint64_t positive = 0;

    for (auto& v : particles_.velocity) v = {};
    kick_pending_ = false;  // from rest
    views_current_ = false;  // its steps change the shared arrays only
    strain_rate_ = 0.0;
    compute_forces(elastic, box_, 0.0, 0.0, neighbors_.pairs(), particles_, schedule_, team_);

    // Sums over particles are taken per slab, then over the slabs in order, so that they do
    // not depend on the thread count (each thread fills the entries of its own slabs).
    std::vector<double> power_by_slab, v2_by_slab, f2_by_slab;
    MinimizeResult result;
    for (;;) {
        if (result.steps % settings.check_every == 0 || result.steps >= settings.max_steps) {
            const ForceTotals t =
                measure_contacts(elastic, box_, 0.0, neighbors_.pairs(), particles_);
            double net2 = 0.0;
            for (const Vec3& f : particles_.force) net2 += norm2(f);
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
            if (result.converged || result.steps >= settings.max_steps) break;
        }
        const auto slabs = static_cast<std::size_t>(schedule_.slab_count());
        power_by_slab.resize(slabs);
        v2_by_slab.resize(slabs);
        f2_by_slab.resize(slabs);
        const double budget = neighbors_.inner_budget(box_);
        schedule_.begin_pass(neighbors_.pairs());
        // The FIRE state after this step: every thread computes the same values from the
        // same sums; thread 0 stores them.
        double next_dt = dt, next_alpha = alpha;
        std::uint64_t next_positive = positive;
        const std::size_t rebuilds = neighbors_.rebuild_count();
        run_team(team_, elastic, [&](const auto& law, int thread) {
            const ForceSchedule::Share mine = schedule_.share(thread);
            Vec3* const position = particles_.position.data();
            Vec3* const velocity = particles_.velocity.data();
            Vec3* const force = particles_.force.data();
            auto own_slabs = [&](auto&& per_slab) {
                schedule_.timed(mine, [&] {
                    for (int s = mine.first; s < mine.last; ++s) {
                        per_slab(static_cast<std::size_t>(s), schedule_.slab_start(s),
                                 schedule_.slab_start(s + 1));
                    }
                });
            };
            auto total = [](const std::vector<double>& by_slab) {
                double sum = 0.0;
                for (double x : by_slab) sum += x;
                return sum;
            };
            own_slabs([&](std::size_t s, Index first, Index end) {
                double p = 0.0;
                for (Index i = first; i < end; ++i) p += dot(force[i], velocity[i]);
                power_by_slab[s] = p;
            });
            team_.barrier();
            double step_dt = dt, step_alpha = alpha;
            std::uint64_t step_positive = positive;
            const bool uphill = !(total(power_by_slab) > 0.0);
            if (!uphill) {
                if (++step_positive > kDelay) {
                    step_dt = std::min(step_dt * kIncrease, dt_max);
                    step_alpha *= kAlphaShrink;
                }
            } else {
                step_positive = 0;
                if (result.steps >= kDelay) {
                    step_dt = std::max(step_dt * kDecrease, dt_min);
                    step_alpha = kAlphaStart;
                }
            }
            own_slabs([&](std::size_t s, Index first, Index end) {
                double v2 = 0.0, f2 = 0.0;
                for (Index i = first; i < end; ++i) {
                    if (uphill) {  // step back half a step and stop
                        position[i] -= velocity[i] * (0.5 * step_dt);
                        velocity[i] = {};
                    }
                    velocity[i] += force[i] * (step_dt * inverse_inertia[i]);
                    v2 += norm2(velocity[i]);
                    f2 += norm2(force[i]);
                }
                v2_by_slab[s] = v2;
                f2_by_slab[s] = f2;
            });
            team_.barrier();
            // Steer the velocity towards the force: v ← (1 − α) v + α |v| F̂.
            const double v2 = total(v2_by_slab), f2 = total(f2_by_slab);
            const double steer = f2 > 0.0 ? step_alpha * std::sqrt(v2 / f2) : 0.0;
            LargestDisplacements moved;
            own_slabs([&](std::size_t, Index first, Index end) {
                for (Index i = first; i < end; ++i) {
                    velocity[i] = velocity[i] * (1.0 - step_alpha) + force[i] * steer;
                    position[i] += velocity[i] * step_dt;
                    force[i] = {};
                    const double u2 = neighbors_.inner_displacement2(i, position[i], box_);
                    if (u2 > moved.second * moved.second) moved.add(std::sqrt(u2));
                }
            });
            const std::optional<ForceSchedule::Share> share =
                check_list_in_team(thread, moved, budget);
            if (!share) return;
            const PairKernel kernel(law, elastic.table, box_, 0.0, 0.0, neighbors_.pairs(),
                                    particles_, particles_.force.data());
            kernel.forces(schedule_, *share);
            if (thread == 0) {
                next_dt = step_dt;
                next_alpha = step_alpha;
                next_positive = step_positive;
            }
        });
        rethrow_failure();
        if (neighbors_.rebuild_count() != rebuilds) set_inertia();  // a rebuild re-sorts
        dt = next_dt;
        alpha = next_alpha;
        positive = next_positive;
        ++result.steps;
        ++step_count_;
    }
    for (auto& v : particles_.velocity) v = {};
    evaluate_forces(0.0);
    return result;
}

}  // namespace jamdem

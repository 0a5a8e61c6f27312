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

    auto elastic_forces = [&] {
        compute_forces(elastic, box_, 0.0, 0.0, neighbors_.pairs(), particles_, schedule_);
    };
    for (auto& v : particles_.velocity) v = {};
    strain_rate_ = 0.0;
    elastic_forces();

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
        double power = 0.0;
        for (std::size_t i = 0; i < n; ++i) power += dot(particles_.force[i], particles_.velocity[i]);
        if (power > 0.0) {
            if (++positive > kDelay) {
                dt = std::min(dt * kIncrease, dt_max);
                alpha *= kAlphaShrink;
            }
        } else {
            positive = 0;
            if (result.steps >= kDelay) {
                dt = std::max(dt * kDecrease, dt_min);
                alpha = kAlphaStart;
            }
            for (std::size_t i = 0; i < n; ++i) {
                particles_.position[i] -= particles_.velocity[i] * (0.5 * dt);
                particles_.velocity[i] = {};
            }
        }
        double v2 = 0.0, f2 = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            particles_.velocity[i] += particles_.force[i] * (dt * inverse_inertia[i]);
            v2 += norm2(particles_.velocity[i]);
            f2 += norm2(particles_.force[i]);
        }
        // Steer the velocity towards the force: v ← (1 − α) v + α |v| F̂.
        const double steer = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            particles_.velocity[i] = particles_.velocity[i] * (1.0 - alpha) +
                                     particles_.force[i] * steer;
            particles_.position[i] += particles_.velocity[i] * dt;
        }
        if (!neighbors_.refresh(particles_, box_)) {
            rebuild_neighbors();
            set_inertia();
        }
        elastic_forces();
        ++result.steps;
        ++step_count_;
    }
    for (auto& v : particles_.velocity) v = {};
    evaluate_forces(0.0);
    return result;
}

}  // namespace jamdem

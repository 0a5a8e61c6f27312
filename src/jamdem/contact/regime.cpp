#include "jamdem/contact/regime.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace jamdem {

namespace {

// Leapfrog / velocity Verlet with a velocity-dependent force evaluated at the half step is
// stable for the damped oscillator x'' = −ω0² x − b x' when ω0² dt² + 2 b dt < 4 (eigenvalues
// of the one-step map; b = 2η). The positive root of that quadratic:
double stability_limit(double omega2, double b) {
    if (omega2 <= 0.0) return 2.0 / b;
    return (-b + std::sqrt(b * b + 4.0 * omega2)) / omega2;
}

}  // namespace

std::vector<double> species_min_mass(const Particles& particles, int species_count) {
    std::vector<double> mass(static_cast<std::size_t>(species_count), 0.0);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const double m = 1.0 / particles.inv_mass[i];
        double& slot = mass[particles.species[i]];
        slot = slot == 0.0 ? m : std::min(slot, m);
    }
    return mass;
}

std::vector<PairRegime> pair_regimes(const ContactModel& model,
                                     const std::vector<double>& species_mass, double drag) {
    std::vector<PairRegime> rows;
    const int n = model.table.species_count();
    for (int a = 0; a < n; ++a) {
        for (int b = a; b < n; ++b) {
            const double ma = species_mass[static_cast<std::size_t>(a)];
            const double mb = species_mass[static_cast<std::size_t>(b)];
            if (ma <= 0.0 || mb <= 0.0) continue;
            PairRegime r;
            r.a = static_cast<Species>(a);
            r.b = static_cast<Species>(b);
            r.reduced_mass = ma * mb / (ma + mb);
            r.stiffness = linear_stiffness(model, r.a, r.b);
            r.damping = model.table(r.a, r.b).damping;
            r.critical_damping = 2.0 * std::sqrt(r.reduced_mass * r.stiffness);
            const double omega2 = r.stiffness / r.reduced_mass;
            const double eta = r.damping / (2.0 * r.reduced_mass);
            r.undamped_half_period = std::numbers::pi / std::sqrt(omega2);
            r.overdamped = eta >= std::sqrt(omega2);
            if (r.overdamped) {
                r.contact_time = r.undamped_half_period;
                r.restitution = 0.0;
            } else {
                r.contact_time = std::numbers::pi / std::sqrt(omega2 - eta * eta);
                r.restitution = std::exp(-eta * r.contact_time);
            }
            const double rate = r.damping / r.reduced_mass + drag / std::min(ma, mb);
            r.stability_limit = stability_limit(omega2, rate);
            rows.push_back(r);
        }
    }
    return rows;
}

double max_stable_time_step(const std::vector<PairRegime>& regimes) {
    double limit = std::numeric_limits<double>::infinity();
    for (const auto& r : regimes) limit = std::min(limit, r.stability_limit);
    return limit;
}

double default_time_step(const std::vector<PairRegime>& regimes) {
    double dt = std::numeric_limits<double>::infinity();
    for (const auto& r : regimes) dt = std::min(dt, r.contact_time / 50.0);
    return std::min(dt, max_stable_time_step(regimes));
}

void check_time_step(double dt, const std::vector<PairRegime>& regimes, const std::string& key) {
    const double limit = max_stable_time_step(regimes);
    if (!(dt > 0.0) || dt > limit) {
        throw InputError(fmt::format(
            "{} = {:.6g} s is outside the stable range (0, {:.6g}] s (the two-body stability "
            "limit of the stiffest, most damped pair); lower it or leave it unset for the "
            "default t_c/50",
            key, dt, limit));
    }
}

double damping_for_restitution(double restitution, double reduced_mass, double stiffness) {
    if (!(restitution > 0.0 && restitution <= 1.0)) {
        throw InputError(fmt::format("restitution = {} is outside the allowed range (0, 1]",
                                     restitution));
    }
    const double log_e = std::log(restitution);
    return -2.0 * log_e * std::sqrt(reduced_mass * stiffness) /
           std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

std::string format_regimes(const std::vector<PairRegime>& regimes,
                           const std::vector<std::string>& species_names, double time_step) {
    std::string out = fmt::format("{:<6} {:>11} {:>10} {:>10} {:>12} {:>11} {:>8} {:>11}\n",
                                  "pair", "m_red [kg]", "γ_n/γ_c", "t_c [s]", "regime", "e",
                                  "t_c/dt", "dt_max [s]");
    for (const auto& r : regimes) {
        const std::string name = species_names[r.a] + species_names[r.b];
        out += fmt::format("{:<6} {:>11.4e} {:>10.3f} {:>10.4e} {:>12} {:>11} {:>8.1f} {:>11.4e}\n",
                           name, r.reduced_mass, r.damping / r.critical_damping, r.contact_time,
                           r.overdamped ? "overdamped" : "underdamped",
                           r.overdamped ? std::string("-") : fmt::format("{:.4f}", r.restitution),
                           r.contact_time / time_step, r.stability_limit);
    }
    return out;
}

}  // namespace jamdem

#pragma once
/// Contact regimes and the time step. For every species pair: reduced mass, linear stiffness,
/// damping, contact time t_c and restitution e of a two-body head-on collision — or
/// "overdamped" when the dashpot exceeds critical damping — and the linear stability limit of
/// the integrator. From these, the default time step and the check of a user time step.
///
/// Closed forms for the linear law (unclipped), reduced mass m, stiffness k, damping γ:
///   ω0² = k/m, η = γ/(2m), t_c = π/√(ω0² − η²), e = exp(−η t_c); overdamped when η ≥ ω0
///   (e.g. Luding, Granular Matter 10, 235 (2008), Eqs. 4-6).
#include <string>
#include <vector>

#include "jamdem/contact/contact_law.hpp"

namespace jamdem {

struct PairRegime {
    Species a = 0, b = 0;
    double reduced_mass = 0.0;           // [kg], of the lightest particles of the two species
    double stiffness = 0.0;              // linearised k [N/m]
    double damping = 0.0;                // γ_n [kg/s]
    double critical_damping = 0.0;       // 2 √(m k) [kg/s]
    bool overdamped = false;
    double contact_time = 0.0;           // damped t_c [s]; the undamped value when overdamped
    double undamped_half_period = 0.0;   // π √(m/k) [s]
    double restitution = 0.0;            // e; 0 when overdamped
    double stability_limit = 0.0;        // largest stable dt of the pair with drag [s]
};

/// One row per unordered species pair (a ≤ b). species_mass[s] is the smallest mass of species s
/// [kg] (the fastest contact); species absent from the system are skipped (mass 0).
std::vector<PairRegime> pair_regimes(const ContactModel& model,
                                     const std::vector<double>& species_mass, double drag);

/// Smallest particle mass of each species [kg]; 0 for a species with no particle.
std::vector<double> species_min_mass(const Particles& particles, int species_count);

/// t_c/50 of the fastest pair (undamped half-period where overdamped), never above the largest
/// time step accepted by check_time_step. The factor 50 is the paper's.
double default_time_step(const std::vector<PairRegime>& regimes);

/// The largest accepted time step: the smallest two-body stability limit. A particle pressed by
/// several strongly damped contacts at once can be unstable somewhat below it (docs/physics.md);
/// the run's health checks catch that.
double max_stable_time_step(const std::vector<PairRegime>& regimes);

/// Throws InputError naming `key` when dt is not in (0, max_stable_time_step].
void check_time_step(double dt, const std::vector<PairRegime>& regimes, const std::string& key);

/// γ_n that gives restitution e ∈ (0, 1] to a linear unclipped pair of reduced mass m and
/// stiffness k: γ = −2 ln(e) √(m k) / √(π² + ln² e).
double damping_for_restitution(double restitution, double reduced_mass, double stiffness);

/// A human-readable table of the regimes, one line per pair, with species names.
std::string format_regimes(const std::vector<PairRegime>& regimes,
                           const std::vector<std::string>& species_names, double time_step);

}  // namespace jamdem

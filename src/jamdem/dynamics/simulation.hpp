#pragma once
/// Simulation: one system advanced by velocity Verlet (Swope et al. 1982) with the contact
/// forces evaluated at the half-step velocity, as LAMMPS' fix nve does for velocity-dependent
/// forces. One step:
///   v += ½ dt F/m;  x += dt v;  affine scaling by exp(ε̇ dt);  update the Verlet list;
///   F = contacts + drag (at the half-step v);  v += ½ dt F/m.
/// It owns its particles, box, model and neighbor list; the protocol drives it through step()
/// and reads observables. At every list rebuild positions are wrapped and particles reordered
/// spatially: index i is not stable across steps, tag[i] is; between rebuilds a position may
/// lie outside the box by less than the skin (wrap it with box().wrap() to output it). It does
/// not decide the time step: the caller passes a checked one. Threads, their copies of the
/// particles and the list are its ParticleTeam's (dynamics/particle_team.hpp): a step is one
/// pass of it. A step leaves its last half kick pending and the next step applies it in its
/// first pass, addition for addition as separate kicks would (one sweep of the velocities per
/// step); whatever reads the velocities (particles(), observe(), state(), ...) applies it first,
/// so it is never seen and never changes a bit. Those readers are therefore not const.
#include <cstdint>
#include <exception>
#include <optional>

#include "jamdem/dynamics/fire.hpp"
#include "jamdem/dynamics/particle_team.hpp"
#include "jamdem/state/snapshot.hpp"

namespace jamdem {

/// What a state looks like, measured without changing it.
struct Observables {
    double packing_fraction = 0.0;
    double kinetic_energy = 0.0;    // Σ ½ m v² of the non-affine velocities [J]
    double potential_energy = 0.0;  // [J]
    double pressure = 0.0;          // virial pressure (2 E_kin + Σ f_ij·r_ij) / (3V) [Pa]
    std::size_t contacts = 0;
    double max_relative_overlap = 0.0;  // max α / min(R_i, R_j)
};

struct SimulationParams {
    double time_step = 0.0;  // [s], checked by check_time_step() beforehand
    double drag = 0.0;       // background drag γ_b [kg/s]
    double skin = 0.0;       // Verlet skin [m]
    int threads = 1;         // for forces and integration; results do not depend on it
    Exchange exchange = Exchange::automatic;  // threads' copies (ParticleTeam); same results
};

/// The dynamic state of a Simulation, enough to continue it bit for bit (checkpoints).
struct SimulationState {
    Particles particles;  // forces included: the next half-kick uses them
    PeriodicBox box;
    std::uint64_t step_count = 0;
    double strain_rate = 0.0;  // of the last step
    // Σ (4/3) π R³, summed once in the particles' first order: summed again after they were
    // re-sorted it could differ in the last bit, and φ with it (the quasistatic jump targets).
    double solid_volume = 0.0;
};

class Simulation {
public:
    /// Builds the neighbor list and the initial forces (at rest strain rate).
    Simulation(Particles particles, PeriodicBox box, ContactModel model, SimulationParams params);
    /// Continues from a saved state without recomputing its forces. Bit-identical to the run
    /// that saved it if that run called rebuild_neighbors() right before saving.
    Simulation(SimulationState state, ContactModel model, SimulationParams params);

    /// Advances one step under the isotropic true strain rate ε̇ = d ln L / dt [1/s]
    /// (negative compresses).
    void step(double strain_rate = 0.0);
    void run(std::uint64_t steps, double strain_rate = 0.0);
    /// Scales the box and every position by `factor` at once (a quasistatic jump), at rest.
    void deform(double factor);
    /// Minimises the elastic energy at fixed box by FIRE 2.0 (Bitzek et al. 2006; Guénolé et
    /// al. 2020, semi-implicit Euler): the dashpots and the drag are ignored, and each particle's
    /// inertia is m (R_max/R), so that a large sphere touching many small ones relaxes at the
    /// same pace as they do. Ends at rest; steps count in step_count(). Threads as in step():
    /// one team per FIRE step, its sums taken per slab, so results do not depend on them.
    /// `resume` and `pause` as in FireMinimizer::minimize; step_count() is up to date when
    /// `pause` is called, and a state() saved there continues with `resume`.
    MinimizeResult minimize(const MinimizeSettings& settings, const FireProgress* resume = nullptr,
                            const FirePause& pause = {});

    /// The particles at the last full step (this applies a pending half kick, see step()).
    const Particles& particles();
    const PeriodicBox& box() const { return team_.box(); }
    const ContactModel& model() const { return model_; }
    const SimulationParams& params() const { return params_; }
    const VerletList& neighbors() const { return team_.neighbors(); }
    const ForceSchedule& schedule() const { return team_.schedule(); }
    const ParticleTeam& team() const { return team_; }
    std::uint64_t step_count() const { return step_count_; }

    double kinetic_energy();
    double packing_fraction() const { return solid_volume_ / team_.box().volume(); }
    /// Contacts, energies and pressure of the current state (full-step velocities and the last
    /// step's strain rate, so the dashpot part of the pressure is included). One pair pass.
    Observables observe();

    /// Wraps positions, sorts particles spatially and rebuilds the Verlet list now.
    void rebuild_neighbors() { team_.rebuild_neighbors(); }
    SimulationState state() { return {particles(), box(), step_count_, strain_rate_, solid_volume_}; }
    /// The particles with positions wrapped into the box, for analysis and output.
    Snapshot snapshot() {
        Snapshot s{particles(), box()};
        for (auto& r : s.particles.position) r = box().wrap(r);
        return s;
    }

private:
    // One thread's particles at the start of a step (see step()).
    LargestDisplacements kick_and_drift(ParticleRange range, double dt,
                                        double scale, bool settle, Vec3* force,
                                        const double* inv_mass, Vec3* velocity,
                                        Vec3* position) const;
    // Applies the last step's pending half kick: velocities at the full step.
    void settle_kick();

    // Σ (4/3) π R³ in the particles' first order: initialised before team_ sorts them.
    double solid_volume_ = 0.0;
    ParticleTeam team_;
    ContactModel model_;
    SimulationParams params_;
    std::uint64_t step_count_ = 0;
    double strain_rate_ = 0.0;  // of the last step
    bool kick_pending_ = false;  // the last step's second half kick is not applied yet
};

}  // namespace jamdem

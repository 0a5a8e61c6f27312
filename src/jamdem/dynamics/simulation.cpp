#include "jamdem/dynamics/simulation.hpp"

#include <cmath>
#include <utility>

namespace jamdem {

namespace {

// How far ahead the integrator requests a particle's lines [particles; ~12 lines of an array].
constexpr Index kPrefetchAhead = 32;

// Half a kick of one particle, v += ½ dt F/m: one expression for the step's pass and for a
// pending kick applied later, so that both round alike.
inline void half_kick(Vec3& velocity, const Vec3& force, double half_dt, double inv_mass) {
    velocity += force * (half_dt * inv_mass);
}

}  // namespace

Simulation::Simulation(Particles particles, PeriodicBox box, ContactModel model,
                       SimulationParams params)
    : solid_volume_(solid_volume(particles)),
      team_(std::move(particles), box, params.skin, params.threads, params.exchange),
      model_(std::move(model)),
      params_(params) {
    team_.compute_forces(model_, 0.0, params_.drag);
}

Simulation::Simulation(SimulationState state, ContactModel model, SimulationParams params)
    : solid_volume_(state.solid_volume),
      team_(std::move(state.particles), state.box, params.skin, params.threads, params.exchange),
      model_(std::move(model)),
      params_(params),
      step_count_(state.step_count),
      strain_rate_(state.strain_rate) {}

// One thread's particles at the start of a step: the last half kick of the step before if it
// is still pending, the half kick, drift, affine scaling (by exactly 1 at rest), forces cleared
// for the pass; positions and velocities those given (the shared arrays, or the thread's copy).
// Returns their two largest moves since the inner list.
LargestDisplacements Simulation::kick_and_drift(ParticleRange range, double dt,
                                               double scale, bool settle, Vec3* force,
                                               const double* inv_mass, Vec3* velocity,
                                               Vec3* position) const {
    const double half = 0.5 * dt;
    const VerletList& neighbors = team_.neighbors();
    const PeriodicBox& box = team_.box();
    LargestDisplacements moved;
    for (Index i = range.first; i < range.end; ++i) {
        // When the step reads in place, a border particle's lines were read by a neighbouring
        // thread's force pass: asking for them writable ahead of the stores lets the
        // invalidations overlap.
        if (i + kPrefetchAhead < range.end) {
            __builtin_prefetch(&velocity[i + kPrefetchAhead], 1);
            __builtin_prefetch(&position[i + kPrefetchAhead], 1);
        }
        Vec3 v = velocity[i];
        // Two additions, as two separate half kicks would round them.
        if (settle) half_kick(v, force[i], half, inv_mass[i]);
        half_kick(v, force[i], half, inv_mass[i]);
        const Vec3 r = (position[i] + v * dt) * scale;
        velocity[i] = v;
        position[i] = r;
        force[i] = {};
        const double u2 = neighbors.inner_displacement2(i, r, box);
        if (u2 > moved.second * moved.second) moved.add(std::sqrt(u2));
    }
    return moved;
}

void Simulation::settle_kick() {
    if (!kick_pending_) return;
    Particles& p = team_.modify();
    const double half = 0.5 * params_.time_step;
    for (std::size_t i = 0; i < p.size(); ++i) {
        half_kick(p.velocity[i], p.force[i], half, p.inv_mass[i]);
    }
    kick_pending_ = false;
}

void Simulation::step(double strain_rate) {
    const double dt = params_.time_step;
    const double scale = std::exp(strain_rate * dt);
    PeriodicBox& box = team_.box();
    box.set_lengths(box.lengths() * scale);
    // Taken before the pass: a refilter in it changes the reference.
    const double budget = team_.neighbors().inner_budget(box);
    // One pass for the whole step: each thread kicks, drifts and clears the forces of the
    // particles of its own slabs, the list check is the only barrier inside, and the force
    // pass writes only the thread's own forces (dynamics/force_schedule.hpp). The step's last
    // half kick is left to the next step's first pass (or to settle_kick()): the pass's end
    // is then the only wait before velocities change that other threads read, and the
    // velocities are swept once per step instead of twice.
    const bool settle = kick_pending_;
    team_.pass(model_, [&](const auto& law, ParticleTeam::Lane& lane) {
        ForceSchedule& schedule = team_.schedule();
        Particles& shared = *lane.shared;
        LargestDisplacements moved;
        schedule.timed(lane.share, [&] {
            moved = kick_and_drift(team_.own(lane), dt, scale, settle, shared.force.data(),
                                   shared.inv_mass.data(), lane.velocity, lane.position);
            team_.send(lane);
        });
        if (!team_.check_list(lane, moved, budget)) return;
        const PairKernel kernel(law, model_.table, box, strain_rate, params_.drag,
                                team_.neighbors().pairs(), shared, lane.position, lane.velocity,
                                shared.force.data());
        force_pass(kernel, schedule, lane.share);
    });
    kick_pending_ = true;
    strain_rate_ = strain_rate;
    ++step_count_;
}

void Simulation::deform(double factor) {
    Particles& p = team_.modify();
    deform_affinely(team_.box(), p.position, factor);
    for (auto& v : p.velocity) v = {};
    kick_pending_ = false;  // at rest
    team_.refresh_neighbors();
    strain_rate_ = 0.0;
    team_.compute_forces(model_, 0.0, params_.drag);
}

MinimizeResult Simulation::minimize(const MinimizeSettings& settings, const FireProgress* resume,
                                    const FirePause& pause) {
    ContactModel elastic = model_;
    const int species = elastic.table.species_count();
    for (Species a = 0; a < species; ++a) {
        for (Species b = a; b < species; ++b) {
            PairCoefficients c = elastic.table(a, b);
            c.damping = 0.0;
            elastic.table.set(a, b, c);
        }
    }
    kick_pending_ = false;  // FIRE starts from rest
    strain_rate_ = 0.0;
    const std::uint64_t start = step_count_ - (resume ? resume->steps : 0);
    FirePause counted;
    if (pause) {
        counted = [&](const FireProgress& progress) {
            step_count_ = start + progress.steps;
            pause(progress);
        };
    }
    const MinimizeResult result = FireMinimizer(settings).minimize(team_, elastic,
                                                                   params_.time_step, resume,
                                                                   counted);
    step_count_ = start + result.steps;
    team_.compute_forces(model_, 0.0, params_.drag);  // at rest: the contact forces alone
    return result;
}

void Simulation::run(std::uint64_t steps, double strain_rate) {
    for (std::uint64_t s = 0; s < steps; ++s) step(strain_rate);
}

const Particles& Simulation::particles() {
    settle_kick();
    return team_.particles();
}

double Simulation::kinetic_energy() {
    const Particles& p = particles();
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) e += norm2(p.velocity[i]) / p.inv_mass[i];
    return 0.5 * e;
}

Observables Simulation::observe() {
    settle_kick();  // the dashpots' part of the pressure takes the full-step velocities
    const ForceTotals t = team_.measure(model_, strain_rate_);
    Observables o;
    o.packing_fraction = packing_fraction();
    o.kinetic_energy = kinetic_energy();
    o.potential_energy = t.potential_energy;
    o.pressure = (2.0 * o.kinetic_energy + t.virial) / (3.0 * box().volume());
    o.contacts = t.contacts;
    o.max_relative_overlap = t.max_relative_overlap;
    return o;
}

}  // namespace jamdem

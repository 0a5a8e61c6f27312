#include "jamdem/dynamics/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "jamdem/neighbor/spatial_order.hpp"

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
    : particles_(std::move(particles)),
      box_(box),
      model_(std::move(model)),
      params_(params),
      neighbors_(params.skin),
      team_(params.threads),
      moved_(static_cast<std::size_t>(params.threads)),
      solid_volume_(solid_volume(particles_)) {
    rebuild_neighbors();
    evaluate_forces(0.0);
}

Simulation::Simulation(SimulationState state, ContactModel model, SimulationParams params)
    : particles_(std::move(state.particles)),
      box_(state.box),
      model_(std::move(model)),
      params_(params),
      neighbors_(params.skin),
      team_(params.threads),
      moved_(static_cast<std::size_t>(params.threads)),
      solid_volume_(state.solid_volume),
      step_count_(state.step_count),
      strain_rate_(state.strain_rate) {
    rebuild_neighbors();
}

void Simulation::rebuild_neighbors() {
    gather();
    double smallest = particles_.radius.empty() ? 0.0 : particles_.radius[0];
    for (double r : particles_.radius) smallest = std::min(smallest, r);
    for (auto& r : particles_.position) r = box_.wrap(r);
    SpatialOrder sorted = spatial_order(particles_, box_, 2.0 * smallest + params_.skin,
                                        2.0 * largest_radius(particles_) + params_.skin);
    reorder(particles_, sorted.order);
    neighbors_.rebuild(particles_, box_);
    // The slabs are used whatever the thread count, so that the sum order never changes.
    schedule_.set(std::move(sorted.slab_starts), sorted.slab_classes, neighbors_.pairs(),
                  params_.threads);
}

inline void Simulation::refresh_neighbors() {
    if (neighbors_.refresh(particles_, box_)) {
        schedule_.list_changed(neighbors_.pairs());  // a refilter changes the ghost pairs
    } else {
        rebuild_neighbors();
    }
}

void Simulation::evaluate_forces(double strain_rate) {
    compute_forces(model_, box_, strain_rate, params_.drag, neighbors_.pairs(), particles_,
                   schedule_, team_);
}

// One thread's particles at the start of a step: the last half kick of the step before if it
// is still pending, the half kick, drift, affine scaling (by exactly 1 at rest), forces cleared
// for the pass; positions and velocities those given (the shared arrays, or the thread's view).
// Returns their two largest moves since the inner list.
LargestDisplacements Simulation::kick_and_drift(ForceSchedule::ParticleRange range, double dt,
                                               double scale, bool settle, Vec3* velocity,
                                               Vec3* position) {
    Vec3* const force = particles_.force.data();
    const double* const inv_mass = particles_.inv_mass.data();
    const double half = 0.5 * dt;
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
        const double u2 = neighbors_.inner_displacement2(i, r, box_);
        if (u2 > moved.second * moved.second) moved.add(std::sqrt(u2));
    }
    return moved;
}

void Simulation::gather() const {
    if (!views_ahead_) return;
    for (int t = 0; t < params_.threads; ++t) views_.store(t, particles_);
    views_ahead_ = false;
}

void Simulation::settle_kick() const {
    gather();
    if (!kick_pending_) return;
    views_current_ = false;
    Vec3* const velocity = particles_.velocity.data();
    const Vec3* const force = particles_.force.data();
    const double* const inv_mass = particles_.inv_mass.data();
    const double half = 0.5 * params_.time_step;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        half_kick(velocity[i], force[i], half, inv_mass[i]);
    }
    kick_pending_ = false;
}

std::optional<ForceSchedule::Share> Simulation::check_list_in_team(
    int thread, const LargestDisplacements& mine, double budget) {
    const bool viewed = views_ahead_;  // a step on the views (not FIRE, not in place)
    moved_[static_cast<std::size_t>(thread)] = mine;
    team_.barrier();
    LargestDisplacements moved;
    for (const LargestDisplacements& m : moved_) moved.merge(m);
    if (moved.first + moved.second >= budget) {  // the same answer on every thread
        if (viewed) {  // the list is found from the shared arrays
            views_.store(thread, particles_);
            team_.barrier();
            if (thread == 0) views_ahead_ = false;  // every thread has read it
        }
        if (thread == 0) {
            try {
                refresh_neighbors();
                if (viewed) views_.plan(schedule_);  // the views are filled after the barrier
            } catch (...) {  // e.g. a box shrunk below the list's reach
                failure_ = std::current_exception();
            }
        }
        team_.barrier();
        if (failure_) return std::nullopt;
    }
    return schedule_.share(thread);  // a rebuild re-sorts the particles
}

void Simulation::rethrow_failure() {
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

void Simulation::step(double strain_rate) {
    if (params_.threads == 1) {
        step_team<false>(strain_rate);
    } else {
        const ExchangeChoice::Clock::time_point start = ExchangeChoice::Clock::now();
        if (exchange_.viewed()) {
            step_team<true>(strain_rate);
        } else {
            gather();
            views_current_ = false;
            step_team<false>(strain_rate);
        }
        exchange_.record(ExchangeChoice::Clock::now() - start);
    }
    kick_pending_ = true;
    strain_rate_ = strain_rate;
    ++step_count_;
}

template <bool kViewed>
void Simulation::step_team(double strain_rate) {
    const double dt = params_.time_step;
    const double scale = std::exp(strain_rate * dt);
    box_.set_lengths(box_.lengths() * scale);
    schedule_.begin_pass(neighbors_.pairs());
    // Taken before the team starts: a refilter in it changes the reference.
    const double budget = neighbors_.inner_budget(box_);
    // One team for the whole step: each thread kicks, drifts and clears the forces of the
    // particles of its own slabs, the list check is the only barrier inside, and the force
    // pass writes only the thread's own forces (dynamics/force_schedule.hpp). The step's last
    // half kick is left to the next step's first pass (or to settle_kick()): the team's end
    // is then the only wait before velocities change that other threads read, and the
    // velocities are swept once per step instead of twice. With several threads each steps on
    // its view (dynamics/thread_views.hpp), filled anew after a change from outside the steps
    // or a new plan.
    const bool settle = kick_pending_;
    bool refill = false;
    if constexpr (kViewed) {
        refill = !views_current_ || !views_.planned_for(schedule_);
        // The views are filled from the shared arrays, which lack the last steps' own
        // particles if only the runs moved (begin_pass above).
        if (refill) gather();
        if (!views_.planned_for(schedule_)) views_.plan(schedule_);
        views_ahead_ = true;  // from the drift on
    }
    run_team(team_, model_, [&](const auto& law, int thread) {
        Vec3* velocity = particles_.velocity.data();
        Vec3* position = particles_.position.data();
        if constexpr (kViewed) {
            if (refill) {
                views_.copy(thread, particles_);
                team_.barrier();  // before any thread's drift writes the shared arrays
            }
            velocity = views_.velocity(thread);
            position = views_.position(thread);
        }
        const ForceSchedule::Share mine = schedule_.share(thread);
        LargestDisplacements moved;
        schedule_.timed(mine, [&] {
            moved = kick_and_drift(schedule_.particles_of(mine), dt, scale, settle, velocity,
                                   position);
            if constexpr (kViewed) views_.send(thread);
        });
        const std::uint64_t version = schedule_.version();
        const std::optional<ForceSchedule::Share> share = check_list_in_team(thread, moved, budget);
        if (!share) return;
        if constexpr (kViewed) {
            if (schedule_.version() == version) {
                views_.receive(thread);
            } else {  // a new list, planned by thread 0 at the barrier
                views_.copy(thread, particles_);
            }
        }
        const PairKernel kernel(law, model_.table, box_, strain_rate, params_.drag,
                                neighbors_.pairs(), particles_, position, velocity,
                                particles_.force.data());
        kernel.forces(schedule_, *share);
    });
    rethrow_failure();
    if constexpr (kViewed) views_current_ = true;
}

void Simulation::deform(double factor) {
    gather();
    views_current_ = false;
    deform_affinely(box_, particles_.position, factor);
    for (auto& v : particles_.velocity) v = {};
    kick_pending_ = false;  // at rest
    refresh_neighbors();
    strain_rate_ = 0.0;
    evaluate_forces(0.0);
}

void Simulation::run(std::uint64_t steps, double strain_rate) {
    for (std::uint64_t s = 0; s < steps; ++s) step(strain_rate);
}

const Particles& Simulation::particles() const {
    settle_kick();
    return particles_;
}

double Simulation::kinetic_energy() const {
    settle_kick();
    double e = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        e += norm2(particles_.velocity[i]) / particles_.inv_mass[i];
    }
    return 0.5 * e;
}

Observables Simulation::observe() const {
    settle_kick();  // the dashpots' part of the pressure takes the full-step velocities
    const ForceTotals t = measure_contacts(model_, box_, strain_rate_, neighbors_.pairs(),
                                           particles_);
    Observables o;
    o.packing_fraction = packing_fraction();
    o.kinetic_energy = kinetic_energy();
    o.potential_energy = t.potential_energy;
    o.pressure = (2.0 * o.kinetic_energy + t.virial) / (3.0 * box_.volume());
    o.contacts = t.contacts;
    o.max_relative_overlap = t.max_relative_overlap;
    return o;
}

}  // namespace jamdem

#include "jamdem/dynamics/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "jamdem/neighbor/spatial_order.hpp"

namespace jamdem {

Simulation::Simulation(Particles particles, PeriodicBox box, ContactModel model,
                       SimulationParams params)
    : particles_(std::move(particles)),
      box_(box),
      model_(std::move(model)),
      params_(params),
      neighbors_(params.skin, params.threads),
      schedule_{{}, 1, params.threads},
      solid_volume_(solid_volume(particles_)) {
    rebuild_neighbors();
    evaluate_forces(0.0);
}

Simulation::Simulation(SimulationState state, ContactModel model, SimulationParams params)
    : particles_(std::move(state.particles)),
      box_(state.box),
      model_(std::move(model)),
      params_(params),
      neighbors_(params.skin, params.threads),
      schedule_{{}, 1, params.threads},
      solid_volume_(solid_volume(particles_)),
      step_count_(state.step_count),
      strain_rate_(state.strain_rate) {
    rebuild_neighbors();
}

void Simulation::rebuild_neighbors() {
    double smallest = particles_.radius.empty() ? 0.0 : particles_.radius[0];
    for (double r : particles_.radius) smallest = std::min(smallest, r);
    for (auto& r : particles_.position) r = box_.wrap(r);
    SpatialOrder sorted = spatial_order(particles_, box_, 2.0 * smallest + params_.skin,
                                        2.0 * largest_radius(particles_) + params_.skin);
    reorder(particles_, sorted.order);
    neighbors_.rebuild(particles_, box_);
    // The slabs are used whatever the thread count, so that the sum order never changes.
    schedule_.slab_starts = std::move(sorted.slab_starts);
    schedule_.classes = sorted.slab_classes;
}

void Simulation::evaluate_forces(double strain_rate) {
    compute_forces(model_, box_, strain_rate, params_.drag, neighbors_.pairs(), particles_,
                   schedule_);
}

void Simulation::step(double strain_rate) {
    const double dt = params_.time_step;
    const double half = 0.5 * dt;
    const auto n = static_cast<long>(particles_.size());
    Vec3* const velocity = particles_.velocity.data();
    Vec3* const position = particles_.position.data();
    const Vec3* const force = particles_.force.data();
    const double* const inv_mass = particles_.inv_mass.data();
#pragma omp parallel for schedule(static) num_threads(params_.threads) if (params_.threads > 1)
    for (long i = 0; i < n; ++i) {
        velocity[i] += force[i] * (half * inv_mass[i]);
        position[i] += velocity[i] * dt;
    }
    if (strain_rate != 0.0) {
        deform_affinely(box_, particles_.position, std::exp(strain_rate * dt));
    }
    if (!neighbors_.refresh(particles_, box_)) rebuild_neighbors();
    evaluate_forces(strain_rate);
    strain_rate_ = strain_rate;
    // The list rebuild may have reordered the particles: take the pointers again.
    Vec3* const v = particles_.velocity.data();
    const Vec3* const f = particles_.force.data();
    const double* const w = particles_.inv_mass.data();
#pragma omp parallel for schedule(static) num_threads(params_.threads) if (params_.threads > 1)
    for (long i = 0; i < n; ++i) v[i] += f[i] * (half * w[i]);
    ++step_count_;
}

void Simulation::deform(double factor) {
    deform_affinely(box_, particles_.position, factor);
    for (auto& v : particles_.velocity) v = {};
    if (!neighbors_.refresh(particles_, box_)) rebuild_neighbors();
    strain_rate_ = 0.0;
    evaluate_forces(0.0);
}

void Simulation::run(std::uint64_t steps, double strain_rate) {
    for (std::uint64_t s = 0; s < steps; ++s) step(strain_rate);
}

double Simulation::kinetic_energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        e += norm2(particles_.velocity[i]) / particles_.inv_mass[i];
    }
    return 0.5 * e;
}

Observables Simulation::observe() const {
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

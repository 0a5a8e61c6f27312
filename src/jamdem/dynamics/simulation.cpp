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
      neighbors_(params.skin),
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
      solid_volume_(solid_volume(particles_)),
      step_count_(state.step_count),
      strain_rate_(state.strain_rate) {
    rebuild_neighbors();
}

void Simulation::rebuild_neighbors() {
    double smallest = particles_.radius.empty() ? 0.0 : particles_.radius[0];
    for (double r : particles_.radius) smallest = std::min(smallest, r);
    for (auto& r : particles_.position) r = box_.wrap(r);
    reorder(particles_, spatial_order(particles_, box_, 2.0 * smallest + params_.skin));
    neighbors_.rebuild(particles_, box_);
}

void Simulation::evaluate_forces(double strain_rate) {
    compute_forces(model_, box_, strain_rate, params_.drag, neighbors_.pairs(), particles_);
}

void Simulation::step(double strain_rate) {
    const double dt = params_.time_step;
    const double half = 0.5 * dt;
    const std::size_t n = particles_.size();
    for (std::size_t i = 0; i < n; ++i) {
        particles_.velocity[i] += particles_.force[i] * (half * particles_.inv_mass[i]);
        particles_.position[i] += particles_.velocity[i] * dt;
    }
    if (strain_rate != 0.0) {
        deform_affinely(box_, particles_.position, std::exp(strain_rate * dt));
    }
    if (neighbors_.needs_rebuild(particles_, box_)) rebuild_neighbors();
    evaluate_forces(strain_rate);
    strain_rate_ = strain_rate;
    for (std::size_t i = 0; i < n; ++i) {
        particles_.velocity[i] += particles_.force[i] * (half * particles_.inv_mass[i]);
    }
    ++step_count_;
}

void Simulation::deform(double factor) {
    deform_affinely(box_, particles_.position, factor);
    for (auto& v : particles_.velocity) v = {};
    if (neighbors_.needs_rebuild(particles_, box_)) rebuild_neighbors();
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

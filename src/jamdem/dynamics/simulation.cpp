#include "jamdem/dynamics/simulation.hpp"

#include <cmath>

namespace jamdem {

Simulation::Simulation(Particles particles, PeriodicBox box, ContactModel model,
                       SimulationParams params)
    : particles_(std::move(particles)),
      box_(box),
      model_(std::move(model)),
      params_(params),
      neighbors_(params.skin),
      solid_volume_(solid_volume(particles_)) {
    for (auto& r : particles_.position) r = box_.wrap(r);
    neighbors_.rebuild(particles_, box_);
    evaluate_forces(0.0);
}

void Simulation::evaluate_forces(double strain_rate) {
    totals_ = compute_forces(model_, box_, strain_rate, params_.drag, neighbors_.pairs(),
                             particles_);
}

void Simulation::step(double strain_rate) {
    const double dt = params_.time_step;
    const double half = 0.5 * dt;
    const std::size_t n = particles_.size();
    for (std::size_t i = 0; i < n; ++i) {
        particles_.velocity[i] += particles_.force[i] * (half * particles_.inv_mass[i]);
        particles_.position[i] = box_.wrap(particles_.position[i] + particles_.velocity[i] * dt);
    }
    if (strain_rate != 0.0) {
        deform_affinely(box_, particles_.position, std::exp(strain_rate * dt));
    }
    neighbors_.update(particles_, box_);
    evaluate_forces(strain_rate);
    for (std::size_t i = 0; i < n; ++i) {
        particles_.velocity[i] += particles_.force[i] * (half * particles_.inv_mass[i]);
    }
    ++step_count_;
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

double Simulation::pressure() const {
    return (2.0 * kinetic_energy() + totals_.virial) / (3.0 * box_.volume());
}

}  // namespace jamdem

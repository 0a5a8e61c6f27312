#include "jamdem/dynamics/particle_team.hpp"

#include <algorithm>

#include "jamdem/neighbor/spatial_order.hpp"

namespace jamdem {

ParticleTeam::ParticleTeam(Particles particles, PeriodicBox box, double skin, int threads,
                           Exchange exchange)
    : particles_(std::move(particles)),
      box_(box),
      neighbors_(skin),
      team_(threads),
      exchange_(exchange),
      moved_(static_cast<std::size_t>(threads)),
      list_rows_(static_cast<std::size_t>(threads) - 1) {
    rebuild_neighbors();
}

void ParticleTeam::rebuild_neighbors() {
    store_copies();
    run_list_update(ListUpdate::rebuild);
}

void ParticleTeam::refresh_neighbors() {
    store_copies();
    const ListUpdate update = neighbors_.update_needed(particles_, box_);
    if (update != ListUpdate::none) run_list_update(update);
}

void ParticleTeam::run_list_update(ListUpdate update) {
    team_.run([&](int thread) { update_list(thread, update); });
    rethrow_failure();
}

void ParticleTeam::update_list(int thread, ListUpdate update) {
    if (update == ListUpdate::none) return;
    if (thread == 0) {
        try {
            begin_list_update(update);
        } catch (...) {  // e.g. a box shrunk below the list's reach
            failure_ = std::current_exception();
        }
    }
    team_.barrier();
    if (failure_) return;
    const auto n = static_cast<std::uint64_t>(particles_.size());
    const auto threads = static_cast<std::uint64_t>(team_.size());
    const auto t = static_cast<std::uint64_t>(thread);
    const ParticleRange rows{static_cast<Index>(n * t / threads),
                             static_cast<Index>(n * (t + 1) / threads)};
    VerletList::Rows* const apart =
        thread == 0 ? nullptr : &list_rows_[static_cast<std::size_t>(thread) - 1];
    neighbors_.update_rows(update, particles_, box_, rows, apart);
    team_.barrier();
    if (thread == 0) {
        try {
            finish_list_update(update);
        } catch (...) {
            failure_ = std::current_exception();
        }
    }
    team_.barrier();
}

void ParticleTeam::begin_list_update(ListUpdate update) {
    if (update == ListUpdate::rebuild) {
        copies_current_ = false;  // the particles are re-sorted
        double smallest = particles_.radius.empty() ? 0.0 : particles_.radius[0];
        for (double r : particles_.radius) smallest = std::min(smallest, r);
        for (auto& r : particles_.position) r = box_.wrap(r);
        sorted_ = spatial_order(particles_, box_, 2.0 * smallest + neighbors_.skin(),
                                2.0 * largest_radius(particles_) + neighbors_.skin());
        reorder(particles_, sorted_.order);
    }
    neighbors_.begin_update(update, particles_, box_);
}

void ParticleTeam::finish_list_update(ListUpdate update) {
    neighbors_.finish_update(update, list_rows_, particles_, box_);
    if (update == ListUpdate::rebuild) {
        // The slabs are used whatever the thread count, so that the sum order never changes.
        schedule_.set(std::move(sorted_.slab_starts), sorted_.slab_classes, neighbors_.pairs(),
                      team_.size());
    } else {
        schedule_.list_changed(neighbors_.pairs());  // a refilter changes the ghost pairs
    }
}

void ParticleTeam::compute_forces(const ContactModel& model, double strain_rate, double drag) {
    store_copies();
    // Each thread clears and writes only its own particles' forces: no barrier inside.
    schedule_.begin_pass(neighbors_.pairs());
    Vec3* const force = particles_.force.data();
    run_team(team_, model, [&](const auto& law, int thread) {
        const PairKernel kernel(law, model.table, box_, strain_rate, drag, neighbors_.pairs(),
                                particles_, force);
        const ForceSchedule::Share share = schedule_.share(thread);
        const ParticleRange mine = schedule_.particles_of(share);
        for (Index i = mine.first; i < mine.end; ++i) force[i] = {};
        force_pass(kernel, schedule_, share);
    });
}

void ParticleTeam::send(const Lane& lane) {
    if (on_copies_) copies_.send(lane.thread);
}

bool ParticleTeam::check_list(Lane& lane, const LargestDisplacements& mine, double budget) {
    const int thread = lane.thread;
    const std::uint64_t version = schedule_.version();
    moved_[static_cast<std::size_t>(thread)] = mine;
    team_.barrier();
    LargestDisplacements moved;
    for (const LargestDisplacements& m : moved_) moved.merge(m);
    if (moved.first + moved.second >= budget) {  // the same answer on every thread
        if (on_copies_) {  // the list is found from the shared arrays
            copies_.store(thread, particles_);
            team_.barrier();
            if (thread == 0) copies_ahead_ = false;  // every thread has stored its own
        }
        if (thread == 0) list_update_ = neighbors_.update_needed(particles_, box_);
        team_.barrier();
        update_list(thread, list_update_);
        if (failure_) return false;
        if (on_copies_) {  // the copies are filled after the barrier
            if (thread == 0) copies_.plan(schedule_);
            team_.barrier();
        }
    }
    lane.share = schedule_.share(thread);  // a rebuild re-sorts the particles
    if (on_copies_) {
        if (schedule_.version() == version) {
            copies_.receive(thread);
        } else {  // a new list, planned by thread 0 at the barrier
            copies_.copy(thread, particles_);
        }
    }
    return true;
}

void ParticleTeam::store_copies() {
    if (!copies_ahead_) return;
    for (int t = 0; t < team_.size(); ++t) copies_.store(t, particles_);
    copies_ahead_ = false;
}

void ParticleTeam::rethrow_failure() {
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

}  // namespace jamdem

#pragma once
/// ParticleTeam: the particles, their box and Verlet list, and the threads that step them, kept
/// coherent behind its accessors (as HOOMD-blue's ArrayHandle does with its access modes), so
/// that no caller has to remember which copy is current.
///
/// A pass is one parallel sweep over the particles (an MD step, a FIRE step): every thread of
/// the team works on the particles of its own slabs (dynamics/force_schedule.hpp), the list check
/// is a barrier inside it (check_list), and the force pass writes only the thread's own forces.
/// A pass on the threads' copies (dynamics/thread_views.hpp) reads and writes each thread's own
/// copy of the positions and velocities and leaves the shared arrays behind; every accessor
/// below brings them up to date first, and a change made through modify() makes the next such
/// pass fill the copies anew. The copies are the same bits as the shared arrays, so whether a
/// pass uses them (ExchangeChoice, `dynamics.exchange`) never changes a result.
#include <cstdint>
#include <exception>
#include <optional>
#include <utility>
#include <vector>

#include "jamdem/config/run_config.hpp"
#include "jamdem/dynamics/force_pass.hpp"
#include "jamdem/dynamics/thread_views.hpp"
#include "jamdem/neighbor/spatial_order.hpp"
#include "jamdem/neighbor/verlet_list.hpp"

namespace jamdem {

class ParticleTeam {
public:
    /// Sorts the particles spatially and builds the list. skin [m] > 0, threads ≥ 1.
    ParticleTeam(Particles particles, PeriodicBox box, double skin, int threads, Exchange exchange);

    /// The particles, current.
    const Particles& particles() {
        store_copies();
        return particles_;
    }
    /// The particles for a change made outside a pass: current, and the threads' copies are
    /// filled anew before the next pass on them.
    Particles& modify() {
        store_copies();
        copies_current_ = false;
        return particles_;
    }
    /// Outside a pass; positions are scaled in the pass that follows, or through modify().
    PeriodicBox& box() { return box_; }
    const PeriodicBox& box() const { return box_; }
    const VerletList& neighbors() const { return neighbors_; }
    const ForceSchedule& schedule() const { return schedule_; }
    /// Inside a pass: the schedule that times each thread's work (its own entry only).
    ForceSchedule& schedule() { return schedule_; }
    int threads() const { return team_.size(); }
    /// Two-thread passes on the copies and in place so far (summary.json reports them).
    std::uint64_t passes_on_copies() const { return passes_on_copies_; }
    std::uint64_t passes_in_place() const { return passes_in_place_; }

    /// Wraps positions, sorts particles spatially, rebuilds the list and the slabs now.
    void rebuild_neighbors();
    /// Keeps the list complete after the particles or the box moved outside a pass.
    void refresh_neighbors();
    /// The forces of `model` at rest strain rate ε̇ and drag γ_b, on every thread.
    void compute_forces(const ContactModel& model, double strain_rate, double drag);
    /// Contact totals of the current particles (reads them only).
    ForceTotals measure(const ContactModel& model, double strain_rate) {
        return measure_contacts(model, box_, neighbors_.pairs(), particles(), strain_rate);
    }

    /// One thread of a pass: its share of the slabs and the arrays it steps on.
    struct Lane {
        int thread = 0;
        ForceSchedule::Share share;
        Vec3* position = nullptr;  // its copy, or the shared array
        Vec3* velocity = nullptr;
        Particles* shared = nullptr;  // forces, radii, masses, species (not its positions)
    };
    /// The particles a lane steps.
    ParticleRange own(const Lane& lane) const {
        return schedule_.particles_of(lane.share);
    }

    /// Runs one pass: body(law, lane) on every thread, the law of `model` resolved once, on the
    /// threads' copies if the exchange choice says so (several threads only). Inside, a body
    /// calls check_list() once, on every thread, after it moved its particles.
    template <class Body>
    void pass(const ContactModel& model, Body&& body);
    /// A pass on the shared arrays whatever the exchange choice (FIRE).
    template <class Body>
    void pass_in_place(const ContactModel& model, Body&& body);

    /// Inside a pass: every thread waits for the others.
    void barrier() { team_.barrier(); }
    /// Inside a pass, on every thread, with the two largest displacements of its particles
    /// since the inner list and the list's budget taken before the pass: one barrier, then a
    /// refilter or a rebuild if the merged two spend it. Returns false if that rebuild threw
    /// (the pass then ends; it is rethrown once the team has), else the lane is the thread's
    /// share of the (possibly new) slabs with its arrays ready for the force pass.
    [[nodiscard]] bool check_list(Lane& lane, const LargestDisplacements& moved, double budget);
    /// Inside a pass, after its own particles moved: sends those that other threads read.
    void send(const Lane& lane);

private:
    template <class Body>
    void run(const ContactModel& model, bool on_copies, Body&& body);
    // The list update `update` on a team run of its own, outside a pass.
    void run_list_update(ListUpdate update);
    // Inside a team run, on every thread with the same `update`: the list's rows shared out
    // over the threads between barriers, thread 0 doing the serial parts (a rebuild's wrap,
    // spatial sort and binning first; joining the rows and the slabs last). A failure of the
    // rebuild is left in failure_, and every thread returns.
    void update_list(int thread, ListUpdate update);
    void begin_list_update(ListUpdate update);  // thread 0
    void finish_list_update(ListUpdate update);  // thread 0
    void store_copies();  // brings the shared arrays up to the copies' last pass
    void rethrow_failure();

    Particles particles_;
    PeriodicBox box_;
    VerletList neighbors_;
    ForceSchedule schedule_;  // slabs of the spatial order, set at every list rebuild
    ThreadTeam team_;
    ThreadViews copies_;       // with several threads
    ExchangeChoice exchange_;  // whether a pass uses copies_
    bool on_copies_ = false;        // the pass running now
    bool refill_ = false;           // its copies are filled from the shared arrays first
    bool copies_current_ = false;   // false after any change made outside a pass
    bool copies_ahead_ = false;     // the shared arrays lack the copies' last pass
    std::vector<LargestDisplacements> moved_;  // per thread, for check_list()
    ListUpdate list_update_ = ListUpdate::none;  // check_list()'s, decided by thread 0
    std::vector<VerletList::Rows> list_rows_;    // per thread but 0: its rows of a list update
    SpatialOrder sorted_;  // a rebuild's spatial order, from its start to its slabs
    std::exception_ptr failure_;                // of a rebuild inside the team
    std::uint64_t passes_on_copies_ = 0;
    std::uint64_t passes_in_place_ = 0;
};

template <class Body>
void ParticleTeam::pass(const ContactModel& model, Body&& body) {
    if (team_.size() == 1) {
        run(model, false, body);
        return;
    }
    const ExchangeChoice::Clock::time_point start = ExchangeChoice::Clock::now();
    const bool on_copies = exchange_.viewed();
    run(model, on_copies, body);
    exchange_.record(ExchangeChoice::Clock::now() - start);
    ++(on_copies ? passes_on_copies_ : passes_in_place_);
}

template <class Body>
void ParticleTeam::pass_in_place(const ContactModel& model, Body&& body) {
    run(model, false, body);
}

template <class Body>
void ParticleTeam::run(const ContactModel& model, bool on_copies, Body&& body) {
    schedule_.begin_pass(neighbors_.pairs());
    on_copies_ = on_copies;
    if (on_copies) {
        refill_ = !copies_current_ || !copies_.planned_for(schedule_);
        // The copies are filled from the shared arrays, which lack the last passes' own
        // particles if only the runs moved (begin_pass above).
        if (refill_) store_copies();
        if (!copies_.planned_for(schedule_)) copies_.plan(schedule_);
        copies_ahead_ = true;  // from the drift on
    } else {
        store_copies();
        copies_current_ = false;  // the pass changes the shared arrays only
    }
    run_team(team_, model, [&](const auto& law, int thread) {
        Lane lane{thread, schedule_.share(thread), particles_.position.data(),
                  particles_.velocity.data(), &particles_};
        if (on_copies) {
            if (refill_) {
                copies_.copy(thread, particles_);
                team_.barrier();  // before any thread's drift writes the shared arrays
            }
            lane.position = copies_.position(thread);
            lane.velocity = copies_.velocity(thread);
        }
        body(law, lane);
    });
    rethrow_failure();
    if (on_copies) copies_current_ = true;
}

}  // namespace jamdem

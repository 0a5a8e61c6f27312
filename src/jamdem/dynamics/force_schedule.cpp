#include "jamdem/dynamics/force_schedule.hpp"

#include <algorithm>

namespace jamdem {

void ForceSchedule::set(std::vector<Index> slab_starts, int classes, const PairList& list,
                        int threads) {
    slab_starts_ = std::move(slab_starts);
    classes_ = classes;
    reach_ = (classes - 1) / 2;
    threads_ = threads;
    const int slabs = slab_count();
    cost_before_.resize(static_cast<std::size_t>(slabs) + 1);
    for (int s = 0; s <= slabs; ++s) {
        const Index first = slab_start(s);
        cost_before_[static_cast<std::size_t>(s)] =
            static_cast<double>(first) + static_cast<double>(list.offsets[first]);
    }
    // The threads' speeds outlast a list rebuild: keep their weights.
    if (static_cast<int>(weight_.size()) != threads) {
        weight_.assign(static_cast<std::size_t>(threads), 1.0 / threads);
    }
    busy_.assign(static_cast<std::size_t>(threads), Busy{});
    passes_since_balance_ = 0;
    assign_runs(list);
}

std::vector<int> ForceSchedule::balanced_runs() const {
    const int slabs = slab_count();
    const double total = cost_before(slabs);
    std::vector<int> first_slab(static_cast<std::size_t>(threads_) + 1, slabs);
    first_slab[0] = 0;
    double before = 0.0;  // the weight of the runs before thread t's
    int slab = 0;
    for (int t = 1; t < threads_; ++t) {
        before += weight_[static_cast<std::size_t>(t) - 1];
        const double target = total * before;
        // The slab boundary nearest the target; every run keeps a slab if there are enough,
        // so that every thread's speed stays measured.
        while (slab < slabs && cost_before(slab + 1) <= target) ++slab;
        if (slab < slabs && cost_before(slab + 1) - target < target - cost_before(slab)) ++slab;
        if (slabs >= threads_) {
            slab = std::clamp(slab, first_slab[static_cast<std::size_t>(t) - 1] + 1,
                              slabs - (threads_ - t));
        }
        first_slab[static_cast<std::size_t>(t)] = slab;
    }
    return first_slab;
}

void ForceSchedule::assign_runs(const PairList& list) {
    first_slab_ = balanced_runs();
    plans_.resize(static_cast<std::size_t>(threads_));
    for (int t = 0; t < threads_; ++t) {
        const auto ut = static_cast<std::size_t>(t);
        plans_[ut] = plan(first_slab_[ut], first_slab_[ut + 1]);
    }
    list_changed(list);
}

void ForceSchedule::list_changed(const PairList& list) {
    ++version_;
    cross_pairs_.resize(static_cast<std::size_t>(threads_));
    reads_.resize(static_cast<std::size_t>(threads_));
    for (int t = 0; t < threads_; ++t) {
        const auto ut = static_cast<std::size_t>(t);
        const ParticleRange own = particles_of(share(t));
        std::vector<ListedPair>& pairs = cross_pairs_[ut];
        std::vector<Index>& reads = reads_[ut];
        pairs.clear();
        reads.clear();
        for (Visit& v : plans_[ut]) {
            v.first_pair = pairs.size();
            // An own slab's partners are all the thread's own.
            for (Index i = slab_start(v.slab);
                 v.role != SlabRole::own && i < slab_start(v.slab + 1); ++i) {
                for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                    const Index j = list.neighbors[k];
                    if (v.role == SlabRole::ghost && own.contains(j)) {
                        pairs.push_back({i, k});
                        reads.push_back(i);
                    } else if (v.role == SlabRole::border && !own.contains(j)) {
                        reads.push_back(j);
                    }
                }
            }
            v.end_pair = pairs.size();
        }
        std::sort(reads.begin(), reads.end());
        reads.erase(std::unique(reads.begin(), reads.end()), reads.end());
    }
}

std::vector<ForceSchedule::Visit> ForceSchedule::plan(int first, int last) const {
    const int slabs = slab_count();
    std::vector<Visit> visits;
    if (first == last) return visits;
    auto owned = [&](int s) { return s >= first && s < last; };
    // Whether a slab within m of s (cyclically) is owned, or is not.
    auto within_reach = [&](int s, bool of_owned) {
        for (int d = 1; d <= reach_; ++d) {
            for (int other : {(s + d) % slabs, (s - d + slabs) % slabs}) {
                if (owned(other) == of_owned) return true;
            }
        }
        return false;
    };
    for (int c = 0; c < classes_; ++c) {
        for (int s = c; s < slabs; s += classes_) {
            if (owned(s)) {
                visits.push_back({s, within_reach(s, false) ? SlabRole::border : SlabRole::own});
            } else if (within_reach(s, true)) {
                visits.push_back({s, SlabRole::ghost});
            }
        }
    }
    return visits;
}

void ForceSchedule::begin_pass(const PairList& list) {
    if (threads_ == 1 || ++passes_since_balance_ < kPassesPerBalance) return;
    passes_since_balance_ = 0;
    // A thread's speed: the cost of its run per second of its work. The new weights go half
    // way towards the speeds, so that one noisy window moves the runs only a little.
    std::vector<double> speed(static_cast<std::size_t>(threads_));
    double total_speed = 0.0;
    bool all_timed = true;  // a thread without work has no speed
    for (std::size_t t = 0; t < speed.size(); ++t) {
        const double seconds = std::chrono::duration<double>(busy_[t].time).count();
        const double cost = cost_before(first_slab_[t + 1]) - cost_before(first_slab_[t]);
        all_timed = all_timed && seconds > 0.0 && cost > 0.0;
        speed[t] = all_timed ? cost / seconds : 0.0;
        total_speed += speed[t];
    }
    busy_.assign(busy_.size(), Busy{});
    if (!all_timed) return;
    for (std::size_t t = 0; t < speed.size(); ++t) {
        weight_[t] = 0.5 * (weight_[t] + speed[t] / total_speed);
    }
    if (balanced_runs() != first_slab_) assign_runs(list);  // else the plans stand
}

ForceSchedule::Share ForceSchedule::share(int thread) const {
    return {first_slab_[static_cast<std::size_t>(thread)],
            first_slab_[static_cast<std::size_t>(thread) + 1], thread};
}

}  // namespace jamdem

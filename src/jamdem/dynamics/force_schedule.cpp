#include "jamdem/dynamics/force_schedule.hpp"

#include <algorithm>
#include <thread>

namespace jamdem {

void ForceSchedule::set(std::vector<Index> slab_starts, int classes, const PairList& list,
                        int threads) {
    slab_starts_ = std::move(slab_starts);
    classes_ = classes;
    reach_ = (classes - 1) / 2;
    threads_ = threads;
    const int slabs = slab_count();
    if (static_cast<int>(done_.size()) != slabs) {
        done_ = std::vector<Flag>(static_cast<std::size_t>(slabs));
    }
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
    assign_runs();
}

void ForceSchedule::assign_runs() {
    const int slabs = slab_count();
    const double total = cost_before(slabs);
    first_slab_.assign(static_cast<std::size_t>(threads_) + 1, slabs);
    first_slab_[0] = 0;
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
            slab = std::clamp(slab, first_slab_[static_cast<std::size_t>(t) - 1] + 1,
                              slabs - (threads_ - t));
        }
        first_slab_[static_cast<std::size_t>(t)] = slab;
    }
}

void ForceSchedule::begin_pass() {
    ++pass_;
    if (threads_ == 1 || ++passes_since_balance_ < kPassesPerBalance) return;
    passes_since_balance_ = 0;
    // A thread's speed: the cost of its run per second of its work. The new weights go half
    // way towards the speeds, so that one noisy window moves the runs only a little.
    std::vector<double> speed(static_cast<std::size_t>(threads_));
    double total_speed = 0.0;
    bool all_timed = true;  // a thread without work, or never in a full team, has no speed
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
    assign_runs();
}

ForceSchedule::Share ForceSchedule::share(int thread, int team) const {
    if (team != threads_) return thread == 0 ? Share{0, slab_count()} : Share{};
    return {first_slab_[static_cast<std::size_t>(thread)],
            first_slab_[static_cast<std::size_t>(thread) + 1], thread};
}

ForceSchedule::Clock::duration ForceSchedule::wait(int slab) const {
    const std::atomic<std::uint64_t>& flag = done_[static_cast<std::size_t>(slab)].pass;
    if (flag.load(std::memory_order_acquire) == pass_) return {};
    const Clock::time_point start = Clock::now();
    // Spin: the other thread is at most a slab away. Yield if it is not running at all.
    for (int spins = 0; flag.load(std::memory_order_acquire) != pass_; ++spins) {
        if (spins > 4096) std::this_thread::yield();
    }
    return Clock::now() - start;
}

void ForceSchedule::wait_for_borders(const Share& share) const {
    if (share.first == share.last) return;
    const int slabs = slab_count();
    for (int d = 1; d <= reach_; ++d) {
        for (int other : {(share.last - 1 + d) % slabs, (share.first - d + slabs) % slabs}) {
            if (!owns(share, other)) wait(other);
        }
    }
}

}  // namespace jamdem

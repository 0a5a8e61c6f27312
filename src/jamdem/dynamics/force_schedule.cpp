#include "jamdem/dynamics/force_schedule.hpp"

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
    // Contiguous runs of about equal work: a slab costs its particles plus its listed pairs.
    auto cost_before = [&](int slab) {
        const Index first = slab_starts_[static_cast<std::size_t>(slab)];
        return static_cast<double>(first) + static_cast<double>(list.offsets[first]);
    };
    const double total = cost_before(slabs);
    first_slab_.assign(static_cast<std::size_t>(threads) + 1, slabs);
    int slab = 0;
    for (int t = 0; t < threads; ++t) {
        const double target = total * t / threads;
        while (slab < slabs && cost_before(slab) < target) ++slab;
        first_slab_[static_cast<std::size_t>(t)] = slab;
    }
}

ForceSchedule::Share ForceSchedule::share(int thread, int team) const {
    if (team != threads_) return thread == 0 ? Share{0, slab_count()} : Share{};
    return {first_slab_[static_cast<std::size_t>(thread)],
            first_slab_[static_cast<std::size_t>(thread) + 1]};
}

void ForceSchedule::wait(int slab) const {
    const std::atomic<std::uint64_t>& flag = done_[static_cast<std::size_t>(slab)].pass;
    // Spin: the other thread is at most a slab away. Yield if it is not running at all.
    for (int spins = 0; flag.load(std::memory_order_acquire) != pass_; ++spins) {
        if (spins > 4096) std::this_thread::yield();
    }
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

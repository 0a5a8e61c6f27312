#include "jamdem/core/thread_team.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>

namespace jamdem {

namespace {

using Clock = std::chrono::steady_clock;
// A wait first spins (the other threads of a step are usually microseconds away), then yields
// the core for a while (another run's thread may need it), then sleeps in the kernel.
constexpr auto kSpinTime = std::chrono::microseconds(20);
constexpr auto kYieldTime = std::chrono::microseconds(500);
constexpr int kSpinsPerClockRead = 32;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
}

}  // namespace

struct ThreadTeam::Shared {
    explicit Shared(int team) : size(static_cast<std::uint32_t>(team)) {}

    // Waits until done(word's value).
    template <class Done>
    void await(const std::atomic<std::uint32_t>& word, Done done) noexcept {
        const Clock::time_point start = Clock::now();
        while (Clock::now() - start < kSpinTime) {
            for (int i = 0; i < kSpinsPerClockRead; ++i) {
                if (done(word.load(std::memory_order_acquire))) return;
                cpu_relax();
            }
        }
        while (Clock::now() - start < kYieldTime) {
            if (done(word.load(std::memory_order_acquire))) return;
            std::this_thread::yield();
        }
        // Announced before the last look, so that advance() either sees a sleeper or this
        // thread sees its change (both sequentially consistent).
        sleepers.fetch_add(1);
        for (std::uint32_t seen = word.load(); !done(seen); seen = word.load()) word.wait(seen);
        sleepers.fetch_sub(1);
    }
    // Changes `word` and wakes whoever sleeps on it.
    void advance(std::atomic<std::uint32_t>& word) noexcept {
        word.fetch_add(1);
        if (sleepers.load() != 0) word.notify_all();
    }
    void barrier() noexcept {
        const std::uint32_t seen = barriers.load(std::memory_order_acquire);
        if (arrived.fetch_add(1) + 1 == size) {
            arrived.store(0, std::memory_order_relaxed);  // published by the advance
            advance(barriers);
        } else {
            await(barriers, [seen](std::uint32_t now) { return now != seen; });
        }
    }

    const std::uint32_t size;
    // Each group in a cache line of its own, so that a wait costs as few line transfers as
    // can be: the run's start (written by thread 0), the barrier, the run's end.
    alignas(64) std::atomic<std::uint32_t> runs{0};  // advanced to start a run (or to stop)
    void (*call)(void*, int) noexcept = nullptr;
    void* body = nullptr;
    bool stopping = false;
    alignas(64) std::atomic<std::uint32_t> arrived{0};   // at the current barrier
    std::atomic<std::uint32_t> barriers{0};              // advanced when all have arrived
    alignas(64) std::atomic<std::uint32_t> finished{0};  // worker runs ended, ever
    alignas(64) std::atomic<std::uint32_t> sleepers{0};
};

ThreadTeam::ThreadTeam(int threads) : shared_(std::make_unique<Shared>(threads)) {
    for (int t = 1; t < threads; ++t) {
        workers_.emplace_back(&ThreadTeam::work, std::ref(*shared_), t);
    }
}

ThreadTeam::ThreadTeam(const ThreadTeam& other) : ThreadTeam(other.size()) {}

ThreadTeam& ThreadTeam::operator=(const ThreadTeam& other) {
    return *this = ThreadTeam(other.size());
}

ThreadTeam::ThreadTeam(ThreadTeam&& other) noexcept = default;

ThreadTeam& ThreadTeam::operator=(ThreadTeam&& other) noexcept {
    if (this != &other) {
        stop();
        shared_ = std::move(other.shared_);
        workers_ = std::move(other.workers_);
    }
    return *this;
}

ThreadTeam::~ThreadTeam() { stop(); }

void ThreadTeam::stop() noexcept {
    if (workers_.empty()) return;
    shared_->stopping = true;
    shared_->advance(shared_->runs);
    for (std::thread& w : workers_) w.join();
    workers_.clear();
}

void ThreadTeam::start(void (*invoke)(void*, int) noexcept, void* body) noexcept {
    shared_->call = invoke;
    shared_->body = body;
    shared_->advance(shared_->runs);
}

void ThreadTeam::finish() noexcept {
    Shared& s = *shared_;
    // Every worker ends each run once: after run r, (size − 1) r runs have ended.
    const std::uint32_t ended = s.runs.load(std::memory_order_relaxed) * (s.size - 1);
    s.await(s.finished, [ended](std::uint32_t now) { return now == ended; });
}

void ThreadTeam::barrier() noexcept {
    if (!workers_.empty()) shared_->barrier();
}

void ThreadTeam::work(Shared& s, int thread) noexcept {
    std::uint32_t seen = 0;  // the last run taken
    for (;;) {
        s.await(s.runs, [seen](std::uint32_t now) { return now != seen; });
        ++seen;  // a run starts only after every thread has ended the one before
        if (s.stopping) return;
        s.call(s.body, thread);
        s.advance(s.finished);
    }
}

}  // namespace jamdem

#pragma once
/// ThreadTeam: a fixed team of threads that runs one body on all of them at once, the caller
/// as thread 0, with a barrier for the body to use. It replaces an OpenMP parallel region for
/// the MD step, whose start and barrier cost a sizeable share of a step at N of a few thousand:
/// the workers live as long as the team, a run starts and ends by one counter each, and the
/// barrier is a counter and a generation in one cache line. Waits spin for a few microseconds,
/// then yield the core, then sleep, so that a team on cores already filled by other work
/// (sweep --jobs) gives them up.
/// A team of one starts no thread and runs the body on the caller.
#include <memory>
#include <thread>
#include <type_traits>
#include <vector>

namespace jamdem {

class ThreadTeam {
public:
    /// Starts `threads` − 1 workers (threads ≥ 1).
    explicit ThreadTeam(int threads = 1);
    /// A copy is a team of its own of the same size (a copied Simulation runs on its own).
    ThreadTeam(const ThreadTeam& other);
    ThreadTeam& operator=(const ThreadTeam& other);
    ThreadTeam(ThreadTeam&& other) noexcept;
    ThreadTeam& operator=(ThreadTeam&& other) noexcept;
    ~ThreadTeam();

    int size() const { return static_cast<int>(workers_.size()) + 1; }

    /// Runs body(thread) on every thread of the team, thread 0 on the caller, and returns when
    /// all have finished. With workers, an exception escaping the body ends the program (as in
    /// an OpenMP region: the other threads may be waiting for it at a barrier).
    template <class Body>
    void run(Body&& body) {
        if (workers_.empty()) {
            body(0);
            return;
        }
        start(&call<std::remove_reference_t<Body>>, &body);
        call<std::remove_reference_t<Body>>(&body, 0);
        finish();
    }
    /// Waits, inside a run, until every thread of the team has reached it; what each thread
    /// wrote before is then seen by all.
    void barrier() noexcept;

private:
    struct Shared;
    template <class Body>
    static void call(void* body, int thread) noexcept {
        (*static_cast<Body*>(body))(thread);
    }
    void start(void (*invoke)(void*, int) noexcept, void* body) noexcept;
    void finish() noexcept;  // waits for the workers to end the run
    void stop() noexcept;
    static void work(Shared& shared, int thread) noexcept;

    std::unique_ptr<Shared> shared_;
    std::vector<std::thread> workers_;
};

}  // namespace jamdem

#include "jamdem/dynamics/thread_views.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace jamdem {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "a channel's data is read as doubles");

void ThreadViews::plan(const ForceSchedule& schedule) {
    threads_ = schedule.threads();
    const auto n = static_cast<std::size_t>(schedule.slab_start(schedule.slab_count()));
    views_.resize(static_cast<std::size_t>(threads_));
    for (View& v : views_) {
        v.position.resize(n);
        v.velocity.resize(n);
    }
    own_.resize(static_cast<std::size_t>(threads_));
    for (int t = 0; t < threads_; ++t) {
        own_[static_cast<std::size_t>(t)] = schedule.particles_of(schedule.share(t));
    }
    channels_.resize(static_cast<std::size_t>(threads_ * threads_));
    for (Channel& c : channels_) c.particles.clear();
    for (int to = 0; to < threads_; ++to) {
        const std::vector<Index>& reads = schedule.reads_of(schedule.share(to));
        for (int from = 0; from < threads_; ++from) {
            const ParticleRange own = own_[static_cast<std::size_t>(from)];
            // reads is sorted and a sender's particles are contiguous.
            const auto first = std::lower_bound(reads.begin(), reads.end(), own.first);
            const auto last = std::lower_bound(first, reads.end(), own.end);
            Channel& c = channel(from, to);
            c.particles.assign(first, last);
            c.data.resize(2 * c.particles.size());
        }
    }
    version_ = schedule.version();
    planned_ = true;
}

void ThreadViews::copy(int thread, const Particles& p) {
    View& v = views_[static_cast<std::size_t>(thread)];
    std::copy(p.position.begin(), p.position.end(), v.position.begin());
    std::copy(p.velocity.begin(), p.velocity.end(), v.velocity.begin());
}

void ThreadViews::store(int thread, Particles& p) const {
    const View& v = views_[static_cast<std::size_t>(thread)];
    const ParticleRange own = own_[static_cast<std::size_t>(thread)];
    std::copy(v.position.begin() + own.first, v.position.begin() + own.end,
              p.position.begin() + own.first);
    std::copy(v.velocity.begin() + own.first, v.velocity.begin() + own.end,
              p.velocity.begin() + own.first);
}

void ThreadViews::send(int thread) {
    const View& v = views_[static_cast<std::size_t>(thread)];
    for (int to = 0; to < threads_; ++to) {
        if (to == thread) continue;
        Channel& c = channel(thread, to);
        auto* out = reinterpret_cast<double*>(c.data.data());
        for (const Index i : c.particles) {
            const Vec3 r = v.position[i];
            const Vec3 u = v.velocity[i];
#if defined(__SSE2__)
            // Non-temporal: the line goes out without first being fetched from the reader's
            // cache, where last step's copy sits.
            _mm_stream_pd(out, _mm_set_pd(r.y, r.x));
            _mm_stream_pd(out + 2, _mm_set_pd(u.x, r.z));
            _mm_stream_pd(out + 4, _mm_set_pd(u.z, u.y));
#else
            out[0] = r.x, out[1] = r.y, out[2] = r.z, out[3] = u.x, out[4] = u.y, out[5] = u.z;
#endif
            out += 6;
        }
    }
#if defined(__SSE2__)
    _mm_sfence();  // the stores are seen by the others before the barrier is
#endif
}

void ThreadViews::receive(int thread) {
    View& v = views_[static_cast<std::size_t>(thread)];
    for (int from = 0; from < threads_; ++from) {
        if (from == thread) continue;
        const Channel& c = channel(from, thread);
        const Vec3* in = c.data.data();
        for (const Index i : c.particles) {
            v.position[i] = in[0];
            v.velocity[i] = in[1];
            in += 2;
        }
    }
}

}  // namespace jamdem

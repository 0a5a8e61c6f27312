#pragma once
/// Subnormal doubles (below 2.2e-308) cost about a hundred cycles per operation on x86. They
/// appear where the background drag lets a rattler's velocity decay for thousands of steps,
/// which makes packings with many rattlers (peer case (a)) markedly slower. Flushing them to
/// zero moves no particle: such a velocity times dt lies far below the last bit of any position.
/// ScopedFlushDenormals sets flush-to-zero and denormals-are-zero for the calling thread and
/// restores the caller's mode on exit, so the library never changes a caller's arithmetic.
/// Elsewhere than on x86 it does nothing (subnormals stay: slower, same physics).
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace jamdem {

class ScopedFlushDenormals {
public:
#if defined(__SSE2__)
    static constexpr bool kFlushes = true;
    ScopedFlushDenormals() : saved_(_mm_getcsr()) {
        _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero);
    }
    ~ScopedFlushDenormals() { _mm_setcsr(saved_); }
#else
    static constexpr bool kFlushes = false;
#endif
    ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
    ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

private:
#if defined(__SSE2__)
    static constexpr unsigned kFlushToZero = 0x8000;       // MXCSR.FZ
    static constexpr unsigned kDenormalsAreZero = 0x0040;  // MXCSR.DAZ
    unsigned saved_;
#endif
};

}  // namespace jamdem

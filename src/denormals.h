#pragma once
// Denormal floats read and written as zero while the engine works. A cloth coming to rest drives the
// small differences of its positions and velocities into the denormal range, where x86 arithmetic
// takes a slow path: the hanging seed scene's step grew from 0.111 to 0.276 ms over 200,000 steps.
// Every thread that runs the engine's arithmetic uses the same mode, so results stay the same bytes
// for any thread count; the caller's own mode is restored when a step ends.

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace drape {

// Sets flush-to-zero and denormals-are-zero for the calling thread while it lives.
class DenormalsAsZero {
 public:
  DenormalsAsZero() {
#if defined(__x86_64__) || defined(__i386__)
    saved_ = _mm_getcsr();
    _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero);
#endif
  }
  ~DenormalsAsZero() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_setcsr(saved_);
#endif
  }
  DenormalsAsZero(const DenormalsAsZero&) = delete;
  DenormalsAsZero& operator=(const DenormalsAsZero&) = delete;

 private:
  static constexpr unsigned kFlushToZero = 0x8000;     // MXCSR.FTZ: denormal results become zero
  static constexpr unsigned kDenormalsAreZero = 0x40;  // MXCSR.DAZ: denormal inputs read as zero
  unsigned saved_ = 0;
};

}  // namespace drape

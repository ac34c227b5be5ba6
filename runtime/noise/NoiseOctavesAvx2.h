// Four noise octaves side by side with AVX2 (one octave per lane), for
// img_noise_octaves (Noise.cpp). Internal to runtime/noise.
#pragma once

#include <stdint.h>

namespace imagin::noise_avx2 {

// Whether this CPU runs the AVX2 code (and IMAGIN_NO_AVX2 is not set).
bool available();

// Octaves first … first+3 of an unblurred noise at X[i], Y[i], Z[i] (already
// scaled by each octave's frequency), into e[0..3] and, when grad is not null,
// grad[3 i …]: the bits of img_noise_octave. Returns false, writing nothing,
// when a coordinate is not finite (the caller takes the scalar path, which
// defines that case). Call only when available().
bool octaves4(const double X[4], const double Y[4], const double Z[4], uint32_t first, bool cosine, double e[4],
              double grad[12]);

} // namespace imagin::noise_avx2

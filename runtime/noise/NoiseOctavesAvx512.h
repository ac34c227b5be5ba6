// Eight noise octaves side by side with AVX-512 (one octave per lane), for
// img_noise_octaves (Noise.cpp) when a noise has more than four octaves.
// Internal to runtime/noise.
//
// Why a second kernel: the common noises of 5 to 8 octaves took two calls of
// the four-lane AVX2 kernel (NoiseOctavesAvx2.h). Eight lanes do them in one:
// the 32-bit lattice hash runs on eight lanes in one AVX2 register, the
// doubles on eight lanes in one AVX-512 register, and the 32 vector registers
// keep the eight corner values out of memory.
#pragma once

#include <stdint.h>

namespace imagin::noise_avx512 {

// Whether this CPU runs the AVX-512 code (and neither IMAGIN_NO_AVX512 nor
// IMAGIN_NO_AVX2 is set).
bool available();

// Octaves first … first+7 of an unblurred noise at X[i], Y[i], Z[i] (already
// scaled by each octave's frequency), into e[0..7] and, when grad is not null,
// grad[3 i …]: the bits of img_noise_octave. Returns false, writing nothing,
// when a coordinate is not finite (the caller takes the scalar path, which
// defines that case). Call only when available().
bool octaves8(const double X[8], const double Y[8], const double Z[8], uint32_t first, bool cosine, double e[8],
              double grad[24]);

} // namespace imagin::noise_avx512

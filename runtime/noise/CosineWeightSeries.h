// The coefficients of the cosine weight's Taylor polynomial (CosineWeight.cpp
// explains them), shared by the scalar and the SIMD evaluations so that both
// use the very same doubles. Internal to runtime/noise.
#pragma once

namespace imagin {

// kCosineA: a_n, n = 1 … 10.
inline constexpr double kCosineA[10] = {
    0x1.3bd3cc9be45dep+1,  -0x1.03c1f081b5ac4p+1, 0x1.55d3c7e3cbffap-1, -0x1.e1f506891babbp-4,
    0x1.a6d1f2a204a8cp-7,  -0x1.f9d38a3763cc3p-11, 0x1.b6e24f44b128fp-15, -0x1.20c62c2f2d7f5p-19,
    0x1.2a0c591af8314p-24, -0x1.ef6e308d6d1c4p-30,
};
// kCosineB: b_n = 2 n a_n (rounded from the exact value, not from a_n): ds/dt = t * sum b_n t^(2n-2).
inline constexpr double kCosineB[10] = {
    0x1.3bd3cc9be45dep+2,  -0x1.03c1f081b5ac4p+3, 0x1.005ed5ead8ffbp+2, -0x1.e1f506891babbp-1,
    0x1.084337a542e97p-3,  -0x1.7b5ea7a98ad92p-7, 0x1.8006055c1b03dp-11, -0x1.20c62c2f2d7f5p-15,
    0x1.4f4de43e57377p-20, -0x1.35a4de586431ap-25,
};

} // namespace imagin

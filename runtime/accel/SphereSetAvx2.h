// The sphere set's 8-wide traversal with AVX2 (SphereSetAvx2.cpp): compiled
// for AVX2 function by function (target attributes), so the rest of the
// product stays baseline x86-64 and runs this only where available() says the
// CPU has AVX2. No intrinsics here: any file may include it.
#pragma once

#include "runtime/accel/SphereSet.h"

namespace imagin::avx2 {

// Whether this build has the AVX2 path and the CPU runs it.
bool available();

// As SphereSet::nearest / any over the records in leaf order (a = |dir|^2 > 0):
// the slot of the nearest sphere crossed and its t.
bool sphereNearest(const WideBvh8 &bvh, const SphereSet::Record *records, const Ray &ray, double a, double tMin,
                   double tMax, uint32_t &slot, double &t);
bool sphereAny(const WideBvh8 &bvh, const SphereSet::Record *records, const Ray &ray, double a, double tMin,
               double tMax);
// sphereNearest, adding its work to `counts`.
bool sphereNearestCounted(const WideBvh8 &bvh, const SphereSet::Record *records, const Ray &ray, double a,
                          double tMin, double tMax, uint32_t &slot, double &t, TraversalCounts &counts);

// The AVX2 float slab test of one node's eight children against [tMin, tMax]
// (bit k: child k may be entered, tEnter[k] its entry), for tests. Requires
// available() and r.floatSafe.
int boxMask(const WideBvhNode8 &node, const WideRay &r, float tMin, float tMax, float tEnter[8]);

} // namespace imagin::avx2

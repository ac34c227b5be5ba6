// A compact binary form of an evaluated scene: what the code generator
// embeds in a render executable for a scene that does not depend on clock.
//
// Versioned ("IMGS" then a format version); doubles are stored as their
// exact bits, so a scene reads back identical to the one written.
// deserializeScene checks every length against the bytes left and the
// nesting of objects, so a damaged or foreign blob gives an error, never a
// crash or an unbounded allocation.
#pragma once

#include "runtime/scene/Scene.h"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace imagin {

inline constexpr uint32_t kSceneFormatVersion = 3;

std::string serializeScene(const Scene &scene);

// Receives serialised bytes in order, a piece at a time; false: the bytes
// could not be taken (a failed write), and the rest is not offered.
using SceneByteSink = std::function<bool(std::string_view)>;

// The bytes of serializeScene(scene), handed to `sink` in pieces of about a
// megabyte (at most a megabyte plus one object's bytes), so that they need
// never be held whole: the render executable's data object is written
// straight from the scene. `written` gets their count. False when the sink
// refused a piece.
bool serializeScene(const Scene &scene, const SceneByteSink &sink, uint64_t &written);

// The fingerprint (runtime/math/Fingerprint.h, 32 hex digits) of exactly
// what serializeScene writes, without building the bytes.
std::string fingerprintScene(const Scene &scene);

// What deserializeScene may do with the bytes behind it as it reads.
enum class ReadBytes {
  Keep,
  // Give their pages back to the system every few megabytes
  // (runtime/platform/FilePages.h): for the render executable's embedded
  // scene, whose pages would otherwise stay resident beside the objects
  // decoded from them. Honoured only where the bytes lie in a read-only
  // file mapping, so that nothing is lost (elsewhere: Keep).
  DropPages,
};

bool deserializeScene(std::string_view data, Scene &scene, std::string &error, ReadBytes read = ReadBytes::Keep);

} // namespace imagin

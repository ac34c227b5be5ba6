// What the back end changes in a static scene when it compiles it: each
// leaf's texture and bumps shader index (Object::textureShader,
// bumpsShader) and the user function each texture and bumps layer calls
// (TextureFunction::userFunction, moved to a variant with its captures
// folded in). compiler/codegen/ShaderEmitter.cpp makes these changes; the
// scene cache keeps them in this compact form instead of the whole scene (72
// MB at 10^5 spheres), and applies them to the scene the driver evaluated,
// which equals the one compiled since its fingerprint is part of the key.
#pragma once

#include "runtime/scene/Scene.h"

#include <string>
#include <string_view>

namespace imagin {

// The fields above for every object, depth first, run-length encoded.
std::string encodeShaderBindings(const Scene &scene);

// Writes them into `scene`; false (scene unchanged) when they do not fit its
// objects and layers exactly.
bool applyShaderBindings(std::string_view encoded, Scene &scene);

} // namespace imagin

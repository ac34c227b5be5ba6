// The static scene as bytes to embed in a render executable, in the format
// of runtime/scene/SceneSerialize.h (read back by the runner at start-up).
#pragma once

#include "runtime/scene/Scene.h"

#include <functional>
#include <string>
#include <string_view>

namespace imagin::codegen {

// Whether this build can write (and render executables read) scene data.
bool canEmbedScenes();

// False with a message when this build cannot serialize scenes.
bool serializeSceneForEmbedding(const Scene &scene, std::string &bytes, std::string &error);

// The same bytes handed to `sink` a piece at a time (SceneSerialize.h), for
// a data object written as they come (the sink counts them). False with a
// message when this build cannot serialize scenes or the sink refused.
bool serializeSceneForEmbedding(const Scene &scene, const std::function<bool(std::string_view)> &sink,
                                std::string &error);

} // namespace imagin::codegen

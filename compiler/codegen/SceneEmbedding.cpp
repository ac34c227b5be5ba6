#include "compiler/codegen/SceneEmbedding.h"

#if __has_include("runtime/scene/SceneSerialize.h")
#include "runtime/scene/SceneSerialize.h"
#define IMAGIN_HAVE_SCENE_SERIALIZE 1
#endif

namespace imagin::codegen {

bool canEmbedScenes() {
#ifdef IMAGIN_HAVE_SCENE_SERIALIZE
  return true;
#else
  return false;
#endif
}

bool serializeSceneForEmbedding(const Scene &scene, std::string &bytes, std::string &error) {
#ifdef IMAGIN_HAVE_SCENE_SERIALIZE
  bytes = serializeScene(scene);
  return true;
#else
  (void)scene;
  bytes.clear();
  error = "scene serialization is not available in this build";
  return false;
#endif
}

bool serializeSceneForEmbedding(const Scene &scene, const std::function<bool(std::string_view)> &sink,
                                std::string &error) {
#ifdef IMAGIN_HAVE_SCENE_SERIALIZE
  uint64_t written = 0;
  if (serializeScene(scene, sink, written)) return true;
  error = "cannot write the scene's bytes";
  return false;
#else
  (void)scene;
  (void)sink;
  error = "scene serialization is not available in this build";
  return false;
#endif
}

} // namespace imagin::codegen

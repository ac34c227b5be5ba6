// The C interface between a compiled scene (the object file that imaginc
// generates, or the same module loaded by the JIT) and the runtime code that
// builds and renders it (SceneRunner).
//
// The generated module defines one constant `imagin_compiled_scene` of this
// type. Everything the runner needs is reachable from it: the scene evaluated
// at compile time (when the script never reads clock), or the script function
// to run per frame; the shader callbacks; the tables that turn a location id
// back into FILE:LINE:COL for error messages.
//
// The layout is mirrored by the code generator (compiler/codegen/
// DescriptorEmitter.cpp): change both together and bump the version.
#pragma once

#include "runtime/abi/ScriptABI.h"
#include "runtime/abi/ShaderABI.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define IMG_COMPILED_SCENE_VERSION 3u

// A variant of the tracer (runtime/render/Integrator.h), opaque here.
typedef struct ImgTracerVariant ImgTracerVariant;

typedef struct ImgSourceLocation {
  uint32_t file, line, column, length;
} ImgSourceLocation;

typedef struct ImgCompiledScene {
  uint32_t version;                   // IMG_COMPILED_SCENE_VERSION
  uint32_t flags;                     // IMG_SCENE_* below
  const char *scene_name;
  // The scene evaluated at compile time (runtime/scene/SceneSerialize.h
  // format), or null. `static_seed` is the seed it was evaluated with.
  const uint8_t *static_scene;
  uint64_t static_scene_size;
  uint64_t static_seed;
  // The scene program (null when the scene is static and does not use rnd):
  // returns 0, or non-zero after an error was reported through the context.
  int (*script)(ImgContext *ctx);
  const ShaderTable *shaders;
  // The tracer variant the scene needs (img_tracer_none, img_tracer_fog, …),
  // chosen by the compiler for a static scene; img_tracer_dispatch (chosen per
  // frame) for a scene that reads clock or draws random numbers. The module
  // names no other, so an executable links only this one.
  const ImgTracerVariant *tracer;
  // Names of the module's globals by GlobalId (array messages).
  uint32_t global_count;
  const char *const *global_names;
  // The module's location table (index = LocId) and source files.
  uint32_t file_count;
  const char *const *files;
  uint32_t location_count;
  const ImgSourceLocation *locations;
  // Directories searched for fonts and bitmaps when the script runs.
  uint32_t search_path_count;
  const char *const *search_path;
  // Animations (ir/FrameSlice.h): the script with each top-level construct
  // that does not depend on clock replaced by a replay of what the full
  // script built there in the first frame (img_scene_replay), or null. Site
  // S's construct opens at location frame_site_locs[S].
  int (*frame_script)(ImgContext *ctx);
  uint32_t frame_site_count;
  const uint32_t *frame_site_locs;
} ImgCompiledScene;

// The static scene was built with rnd/irnd: it is valid only for `static_seed`;
// with another seed the runner runs `script` instead.
#define IMG_SCENE_STATIC_DEPENDS_ON_SEED 1u

// What a render executable's main() calls (ExecutableMain.cpp).
int imagin_executable_main(int argc, char **argv, const ImgCompiledScene *scene);

#ifdef __cplusplus
}
#endif

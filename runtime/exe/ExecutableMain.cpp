// The body of a render executable's main(): the generated object file
// defines main() as a call to imagin_executable_main with its descriptor, so
// this library holds no main() of its own and can be linked into imaginc and
// tests too. Nothing here may reference LLVM: executables run without it.
#include "runtime/exe/CompiledScene.h"
#include "runtime/exe/RenderArgs.h"
#include "runtime/exe/SceneRunner.h"
#include "runtime/platform/HugePages.h"

#include <filesystem>
#include <iostream>
#include <new>

namespace {

int runExecutable(int argc, char **argv, const ImgCompiledScene *scene) {
  using namespace imagin;
  preferHugePages();   // big scenes: one page fault per 2 MiB of heap, not per 4 KiB
  const ImgCompiledScene &compiled = *scene;
  std::string program = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "scene";
  RenderArgs args;
  std::string error;
  if (!parseRenderArgs(argc, argv, args, error)) {
    std::cerr << program << ": error: " << error << "\n";
    return 1;
  }
  if (args.help) {
    std::cout << renderArgsUsage(program);
    return 0;
  }
  SceneRunSettings settings = sceneRunSettings(args);
  if (settings.render.output.empty()) {
    // Default picture name: the scene's name with .png, in the current directory.
    settings.render.output =
        defaultPictureName(compiled.scene_name ? compiled.scene_name : program, settings.frames);
  }
  return runCompiledScene(compiled, settings);
}

} // namespace

extern "C" int imagin_executable_main(int argc, char **argv, const ImgCompiledScene *scene) {
  // As in imaginc: a scene too large for the machine ends with a message.
  try {
    return runExecutable(argc, argv, scene);
  } catch (const std::bad_alloc &) {
    std::cerr << (argc > 0 ? std::filesystem::path(argv[0]).filename().string() : std::string("scene"))
              << ": error: out of memory\n";
    return 1;
  }
}

#include "compiler/driver/DriverOptions.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

namespace imagin {
namespace {

bool parseInt(std::string_view text, long long lo, long long hi, long long &out) {
  const char *end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && p == end && out >= lo && out <= hi;
}

} // namespace

const char *driverUsage() {
  return R"(usage: imaginc [options] SCENE.img

  imaginc SCENE.img [-o EXE]              compile a standalone render executable
  imaginc --jit SCENE.img [-o PICTURE]    compile in memory and render now
  imaginc --jit --watch SCENE.img [-o PICTURE]
                                          render, then render again on every change
  imaginc --eval SCENE.img                run the script (prints), build the scene, render nothing
  imaginc --emit=ast|ir|scene|llvm SCENE.img   print that form on stdout and stop
  imaginc --syntax-only SCENE.img         parse and check only
  imaginc merge-tiles -o PICTURE.png TILE.png...     assemble --tile renders
  imaginc encode-frames -o MOVIE.mp4 [--fps F] [--codec NAME] [--frames N] PATTERN
  imaginc video-info MOVIE                size, frame rate, codec, frame count

Compiler options:
  -I DIR            add an import directory (repeatable)
  --clock T         value of clock (default 0)
  --max-loop N      pass limit for loops (default 100000000)
  --seed N          seed of rnd/irnd and of sampling (default 0)
  -O0 .. -O3        optimisation level (default -O2)
  --no-specialize   compile against the generic, feature-complete shading path
  --no-cache        neither use nor keep compiled code: the module cache, and
                    --jit's scene cache, which renders a scene compiled before
                    without loading LLVM (IMAGINC_CACHE_DIR, default
                    ~/.cache/imaginc; "off" disables both,
                    IMAGINC_SCENE_CACHE=off the scene cache alone)
  --help, --version

Rendering options (--jit, and the compiled executable):
  -o PICTURE        .png or .bmp (default: the scene's name with .png)
  --size WxH        picture size (default 640x480)
  --spp N           samples per pixel (default 1)
  --spp-max N       adaptive sampling: up to N samples per pixel, more only
                    where the estimated error is above --error (--spp ignored)
  --spp-min N       adaptive sampling's first round: N samples in every pixel
                    before any decision, a power of two >= 2 (default 2)
  --error E         adaptive sampling's error target (default 0.01)
  --aa-depth D      antialiasing by subdivision instead: pixel corners shared,
                    a square split in four while its corners differ by more
                    than --aa-threshold, down to D levels (1 to 6)
  --aa-threshold T  the contrast that splits a square (default 0.1)
  --depth 8|16      PNG channel depth (default 8)
  --threads N       render threads (default: every core)
  --max-depth N     reflection/refraction depth limit (default 10)
  --quiet           no progress display
  --stats           print the run's figures on stderr, one a line
                    ("imaginc: stats: NAME: VALUE"): the compiler's stages
                    (parse, lower, evaluate, optimise, codegen, ...), then the
                    render's (BVH build, render, output, samples per pixel,
                    rays, rays per second, peak memory); also when compiling
                    an executable (its stages, link included)

Animations and split renders (--jit, and the compiled executable; docs/distributed.md):
  --frames N        render N frames, clock stepping from --clock-from to --clock-to
  --clock-from A    clock of the first frame (default 0)
  --clock-to B      clock of the last frame (default 1)
  -o NAME           with --frames: numbered pictures (frames/f%04d.png, default
                    SCENE-%04d.png) or a video (.mp4, .mkv, .webm)
  --fps F           video frames a second (default 25)
  --codec NAME      FFmpeg encoder to use (default: H.264 where the container takes it)
  --frame-range A-B render only frames A to B (numbered from 0)
  --tile I/N        render tile I of N of the still (merge with merge-tiles)

Motion blur (--jit, and the compiled executable; docs/animation.md):
  --shutter S       each picture's exposure: S units of clock, centred on its
                    clock (default 0: none); samples see the scene at one of
                    --motion-steps instants spread over it
  --motion-steps K  instants of the exposure, each a scene built (default 16)

Watch mode (--jit --watch):
  --watch           re-render whenever the scene or a file it imports changes:
                    first at a quarter of the size with 1 sample, then as asked;
                    the picture is replaced atomically each time; errors are
                    reported and watching goes on; Ctrl-C stops
  --watch-count K   stop after K rebuilds (for tests and benchmarks)
)";
}

bool parseDriverOptions(int argc, char **argv, DriverOptions &o, std::string &error) {
  auto value = [&](int &i, const char *name) -> const char * {
    if (i + 1 >= argc) {
      error = std::string("option ") + name + " needs a value";
      return nullptr;
    }
    return argv[++i];
  };
  bool actionGiven = false;
  auto setAction = [&](Action a, std::string_view flag) {
    if (actionGiven && o.action != a) {
      error = "option " + std::string(flag) + " conflicts with an earlier mode option";
      return false;
    }
    o.action = a;
    actionGiven = true;
    return true;
  };
  bool renderOnlyGiven = false;   // an option that only --jit can use

  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    const char *v = nullptr;
    long long n = 0;
    if (a == "--help" || a == "-h") {
      o.action = Action::Help;
      return true;
    } else if (a == "--version") {
      o.action = Action::Version;
      return true;
    } else if (a == "--jit") {
      if (!setAction(Action::Jit, a)) return false;
    } else if (a == "--eval") {
      if (!setAction(Action::Eval, a)) return false;
    } else if (a == "--syntax-only") {
      if (!setAction(Action::SyntaxOnly, a)) return false;
    } else if (a.starts_with("--emit=")) {
      std::string_view form = a.substr(7);
      Action act = form == "ast" ? Action::EmitAst
                   : form == "ir" ? Action::EmitIr
                   : form == "scene" ? Action::EmitScene
                   : form == "llvm" ? Action::EmitLlvm
                                    : Action::Help;
      if (act == Action::Help) {
        error = "unknown form '" + std::string(form) + "' for --emit (expected ast, ir, scene or llvm)";
        return false;
      }
      if (!setAction(act, a)) return false;
    } else if (a == "-I") {
      if (!(v = value(i, "-I"))) return false;
      o.includeDirs.emplace_back(v);
    } else if (a.starts_with("-I") && a.size() > 2) {
      o.includeDirs.emplace_back(a.substr(2));
    } else if (a.size() == 3 && a[0] == '-' && a[1] == 'O' && a[2] >= '0' && a[2] <= '3') {
      o.codegen.optLevel = a[2] - '0';
    } else if (a == "--no-specialize") {
      o.codegen.specialize = false;
    } else if (a == "--no-cache") {
      o.codegen.moduleCache = false;
    } else if (a == "--watch") {
      o.watch = true;
    } else if (a == "--watch-count") {
      if (!(v = value(i, "--watch-count"))) return false;
      if (!parseInt(v, 1, 1LL << 40, n)) {
        error = std::string("--watch-count expects a positive whole number, not '") + v + "'";
        return false;
      }
      o.watchCount = n;
    } else {
      // -o, --size, --spp, --clock, --seed, --frames, --tile, ...: shared
      // with render executables.
      bool animation = a == "--frames" || a == "--clock-from" || a == "--clock-to" ||
                       a == "--frame-range" || a == "--fps" || a == "--codec" || a == "--tile";
      switch (parseRenderArg(argc, argv, i, o.run, error)) {
      case RenderArgStatus::Consumed:
        renderOnlyGiven = renderOnlyGiven || animation;
        continue;
      case RenderArgStatus::Error:
        return false;
      case RenderArgStatus::NotARenderOption:
        break;
      }
      if (a.size() > 1 && a[0] == '-') {
        error = "unknown option '" + std::string(a) + "' (see imaginc --help)";
        return false;
      }
      if (!o.scene.empty()) {
        error = "more than one scene file given ('" + o.scene + "' and '" + std::string(a) + "')";
        return false;
      }
      o.scene = a;
    }
  }
  if (o.watch) {
    // --watch is a way of rendering: it implies --jit.
    if (actionGiven && o.action != Action::Jit) {
      error = "--watch renders in memory: it goes with --jit only";
      return false;
    }
    o.action = Action::Jit;
    if (o.run.frames > 0 || o.run.tile) {
      error = "--watch previews a still: it does not take --frames or --tile";
      return false;
    }
  } else if (o.watchCount > 0) {
    error = "--watch-count needs --watch";
    return false;
  }
  if (renderOnlyGiven && o.action != Action::Jit) {
    error = "--frames, --tile and the other animation options render: give --jit, or pass "
            "them to the compiled executable";
    return false;
  }
  if (!checkRenderArgs(o.run, error)) return false;
  if (o.scene.empty()) {
    error = "no scene file given (see imaginc --help)";
    return false;
  }
  return true;
}

} // namespace imagin

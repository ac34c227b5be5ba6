// The rendering options shared by `imaginc --jit` and render executables
// (issue 3, "Command line"): -o, --size, --spp, --depth, --threads, --clock,
// --seed, --quiet, --stats, --max-depth, --max-loop; and those of animations and
// split renders (issue 8, docs/distributed.md): --frames, --clock-from,
// --clock-to, --fps, --codec, --frame-range, --tile; and motion blur's
// --shutter and --motion-steps.
//
// parseRenderArg handles one option so that a program with options of its own
// (imaginc) can offer these in the same loop; parseRenderArgs is the whole
// command line of a render executable.
#pragma once

#include "runtime/render/Renderer.h"
#include "runtime/video/FramePattern.h"
#include "runtime/video/Tiles.h"

#include <cstdint>
#include <optional>
#include <string>

namespace imagin {

struct RenderArgs {
  RenderOptions render;                 // output empty: the caller's default
  double clock = 0;
  bool clockGiven = false;
  uint64_t seed = 0;                    // also copied into render.seed
  bool seedGiven = false;
  uint64_t loopLimit = 100000000;
  bool help = false;
  bool stats = false;                   // --stats: print the run's figures (StatsReport.h)

  // Animation: frames > 0 renders that many frames, clock stepping from
  // clockFrom to clockTo (frameClock); 0 renders a still at `clock`.
  int64_t frames = 0;
  double clockFrom = 0, clockTo = 1;
  bool clockRangeGiven = false;          // --clock-from or --clock-to seen
  std::string frameRangeText;            // --frame-range, checked by checkRenderArgs
  std::optional<FrameRange> frameRange;  // set by checkRenderArgs (empty: every frame)
  double fps = 25;                       // video frames a second
  bool fpsGiven = false;
  std::string codec;                     // --codec: FFmpeg encoder to force
  std::optional<TileSpec> tile;          // --tile I/N: one tile of a still

  // Motion blur (render/Exposure.h): each picture's exposure lasts `shutter`
  // (clock units, centred on its clock), seen at `motionSteps` instants.
  // shutter 0: no motion blur.
  double shutter = 0;
  int motionSteps = kDefaultMotionSteps;
  bool motionStepsGiven = false;
  static constexpr int kDefaultMotionSteps = 16;
  static constexpr int kMaxMotionSteps = 1024;
};

enum class RenderArgStatus { Consumed, NotARenderOption, Error };

// Looks at argv[i]; when it is a rendering option, stores it (advancing i past
// its value) and returns Consumed. On a bad value: Error with a message.
RenderArgStatus parseRenderArg(int argc, char **argv, int &i, RenderArgs &args,
                               std::string &error);

// A render executable's command line: only rendering options (and --help).
// Ends with checkRenderArgs.
bool parseRenderArgs(int argc, char **argv, RenderArgs &args, std::string &error);

// The checks that need the whole command line: --frame-range against
// --frames, options of animations without --frames, --tile with --frames.
bool checkRenderArgs(RenderArgs &args, std::string &error);

// Usage text of a render executable named `program`.
std::string renderArgsUsage(const std::string &program);

} // namespace imagin

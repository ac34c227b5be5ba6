#include "runtime/exe/RenderArgs.h"

#include <charconv>
#include <cmath>
#include <string_view>

namespace imagin {
namespace {

bool parseNumber(std::string_view text, double &out) {
  const char *end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && p == end && std::isfinite(out);
}

bool parseWhole(std::string_view text, long long lo, long long hi, long long &out) {
  const char *end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && p == end && out >= lo && out <= hi;
}

bool parseSize(std::string_view text, int &w, int &h) {
  size_t x = text.find('x');
  long long a = 0, b = 0;
  if (x == std::string_view::npos || !parseWhole(text.substr(0, x), 1, 65536, a) ||
      !parseWhole(text.substr(x + 1), 1, 65536, b))
    return false;
  w = static_cast<int>(a);
  h = static_cast<int>(b);
  return true;
}

} // namespace

RenderArgStatus parseRenderArg(int argc, char **argv, int &i, RenderArgs &args,
                               std::string &error) {
  std::string_view a = argv[i];
  // Every option below but --quiet and --stats takes one value.
  auto value = [&](const char *&v) {
    if (i + 1 >= argc) {
      error = "option " + std::string(a) + " needs a value";
      return false;
    }
    v = argv[++i];
    return true;
  };
  auto bad = [&](const char *what, const char *v) {
    error = std::string(a) + " expects " + what + ", not '" + v + "'";
    return RenderArgStatus::Error;
  };
  const char *v = nullptr;
  long long n = 0;
  if (a == "--quiet" || a == "-q") {
    args.render.quiet = true;
  } else if (a == "--stats") {
    args.stats = true;
  } else if (a == "-o") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!*v) return bad("a file name", v);
    args.render.output = v;
  } else if (a == "--size") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseSize(v, args.render.width, args.render.height))
      return bad("WIDTHxHEIGHT (each 1 to 65536)", v);
  } else if (a == "--spp") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 1, 1 << 20, n)) return bad("a positive whole number", v);
    args.render.spp = static_cast<int>(n);
  } else if (a == "--spp-max") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 1, 1 << 20, n)) return bad("a positive whole number", v);
    args.render.sppMax = static_cast<int>(n);
  } else if (a == "--spp-min") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 2, 1 << 20, n) || (n & (n - 1)) != 0)
      return bad("a power of two from 2 to 1048576", v);
    args.render.sppMin = static_cast<int>(n);
  } else if (a == "--error") {
    if (!value(v)) return RenderArgStatus::Error;
    double e = 0;
    if (!parseNumber(v, e) || !(e > 0)) return bad("a positive number", v);
    args.render.adaptiveError = e;
  } else if (a == "--aa-depth") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 1, 6, n)) return bad("a whole number from 1 to 6", v);
    args.render.aaDepth = static_cast<int>(n);
  } else if (a == "--aa-threshold") {
    if (!value(v)) return RenderArgStatus::Error;
    double t = 0;
    if (!parseNumber(v, t) || !(t > 0) || !std::isfinite(t)) return bad("a positive number", v);
    args.render.aaThreshold = t;
  } else if (a == "--depth") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 8, 16, n) || (n != 8 && n != 16)) return bad("8 or 16", v);
    args.render.pngDepth = static_cast<int>(n);
  } else if (a == "--threads") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 1, 4096, n)) return bad("a positive whole number", v);
    args.render.threads = static_cast<int>(n);
  } else if (a == "--max-depth") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 0, 1000, n)) return bad("a whole number in [0, 1000]", v);
    args.render.maxDepth = static_cast<int>(n);
  } else if (a == "--clock") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseNumber(v, args.clock)) return bad("a number", v);
    args.clockGiven = true;
  } else if (a == "--seed") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 0, 1LL << 62, n)) return bad("a whole number", v);
    args.seed = static_cast<uint64_t>(n);
    args.render.seed = args.seed;
    args.seedGiven = true;
  } else if (a == "--max-loop") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 1, 1LL << 62, n)) return bad("a positive whole number", v);
    args.loopLimit = static_cast<uint64_t>(n);
  } else if (a == "--frames") {
    if (!value(v)) return RenderArgStatus::Error;
    auto count = parseFrameCount(v, error);   // the message names --frames and the value
    if (!count) return RenderArgStatus::Error;
    args.frames = *count;
  } else if (a == "--clock-from" || a == "--clock-to") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseNumber(v, a == "--clock-from" ? args.clockFrom : args.clockTo))
      return bad("a number", v);
    args.clockRangeGiven = true;
  } else if (a == "--frame-range") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!*v) return bad("A-B or A", v);
    args.frameRangeText = v;
  } else if (a == "--fps") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseNumber(v, args.fps) || !(args.fps > 0) || args.fps > 1000)
      return bad("a number of frames a second in (0, 1000]", v);
    args.fpsGiven = true;
  } else if (a == "--codec") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!*v) return bad("an FFmpeg encoder name", v);
    args.codec = v;
  } else if (a == "--shutter") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseNumber(v, args.shutter) || args.shutter < 0) return bad("a duration of clock, 0 or more", v);
  } else if (a == "--motion-steps") {
    if (!value(v)) return RenderArgStatus::Error;
    if (!parseWhole(v, 1, RenderArgs::kMaxMotionSteps, n))
      return bad("a whole number from 1 to 1024", v);
    args.motionSteps = static_cast<int>(n);
    args.motionStepsGiven = true;
  } else if (a == "--tile") {
    if (!value(v)) return RenderArgStatus::Error;
    std::string why;
    args.tile = parseTileSpec(v, why);
    if (!args.tile) {
      error = why;   // names --tile and the value
      return RenderArgStatus::Error;
    }
  } else {
    return RenderArgStatus::NotARenderOption;
  }
  return RenderArgStatus::Consumed;
}

bool checkRenderArgs(RenderArgs &args, std::string &error) {
  if (args.render.aaDepth > 0 && args.render.sppMax > 0) {
    error = RenderOptions::kTwoAntialiasingModes;
    return false;
  }
  if (args.motionStepsGiven && !(args.shutter > 0)) {
    error = "--motion-steps belongs to motion blur: give --shutter S too (the exposure, in clock units)";
    return false;
  }
  if (args.frames == 0) {
    const char *needsFrames = args.clockRangeGiven        ? "--clock-from/--clock-to"
                              : !args.frameRangeText.empty() ? "--frame-range"
                              : args.fpsGiven                ? "--fps"
                                                             : nullptr;
    if (needsFrames) {
      error = std::string(needsFrames) + " belongs to an animation: give --frames N too";
      return false;
    }
    args.frameRange.reset();
    return true;
  }
  if (args.clockGiven) {
    error = "--clock sets the clock of a still; an animation's clock goes from --clock-from to --clock-to";
    return false;
  }
  if (args.tile) {
    error = "--tile renders a tile of a still, not of an animation (split an animation with --frame-range)";
    return false;
  }
  args.frameRange.reset();
  if (!args.frameRangeText.empty()) {
    std::string why;
    args.frameRange = parseFrameRange(args.frameRangeText, args.frames, why);
    if (!args.frameRange) {
      error = why;
      return false;
    }
  }
  return true;
}

bool parseRenderArgs(int argc, char **argv, RenderArgs &args, std::string &error) {
  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    if (a == "--help" || a == "-h") {
      args.help = true;
      return true;
    }
    switch (parseRenderArg(argc, argv, i, args, error)) {
    case RenderArgStatus::Consumed: break;
    case RenderArgStatus::Error: return false;
    case RenderArgStatus::NotARenderOption:
      error = "unknown option '" + std::string(a) + "' (see --help)";
      return false;
    }
  }
  return checkRenderArgs(args, error);
}

std::string renderArgsUsage(const std::string &program) {
  return "usage: " + program + R"( [options]

Renders the scene compiled into this program.
  -o PICTURE        .png (8 or 16 bits a channel) or .bmp (24 bits); default SCENE.png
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
  --clock T         value of clock for a still picture (default 0)
  --seed N          seed of rnd/irnd and of sampling (default 0)
  --max-depth N     reflection/refraction depth limit (default 10)
  --max-loop N      pass limit for script loops (default 100000000)
  --quiet           no progress display
  --stats           print the run's figures, one a line: scene, BVH build,
                    render, output, samples per pixel, rays, rays per second,
                    peak memory ("imaginc: stats: NAME: VALUE", on stderr)

Animations and split renders (docs/distributed.md):
  --frames N        render N frames, clock from --clock-from to --clock-to
  --clock-from A    clock of frame 0 (default 0)
  --clock-to B      clock of frame N-1 (default 1)
  -o NAME           with --frames: numbered pictures (frames/f%04d.png) or a
                    video (.mp4, .mkv, .webm)
  --fps F           video frames a second (default 25)
  --codec NAME      FFmpeg encoder to use (default: H.264 where possible)
  --frame-range A-B only frames A to B (numbered from 0), e.g. one machine's part
  --tile I/N        only tile I of N of the still (a PNG tile for merge-tiles)

Motion blur (docs/animation.md):
  --shutter S       each picture's exposure: S units of clock, centred on its
                    clock (default 0: none); samples see the scene at one of
                    --motion-steps instants spread over it
  --motion-steps K  instants of the exposure, each a scene built (default 16)
)";
}

} // namespace imagin

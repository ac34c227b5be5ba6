// merge-tiles, encode-frames and video-info as command lines.
#include "runtime/video/VideoCommands.h"

#include "runtime/image/Image.h"
#include "runtime/image/PngStrips.h"
#include "runtime/video/FramePattern.h"
#include "runtime/video/Tiles.h"
#include "runtime/video/VideoEncoder.h"
#include "runtime/video/VideoReader.h"

#include <cstdlib>
#include <memory>
#include <sys/stat.h>

namespace imagin {

namespace {

bool fileExists(const std::string &path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

int mergeTilesCommand(const std::vector<std::string> &args, std::ostream &err) {
  std::string output;
  std::vector<std::string> tiles;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) {
      output = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-') {
      err << "merge-tiles: unknown option '" << args[i] << "'\n";
      return 2;
    } else {
      tiles.push_back(args[i]);
    }
  }
  if (output.empty() || tiles.empty()) {
    err << "usage: imaginc merge-tiles -o PICTURE.png TILE.png...\n";
    return 2;
  }
  std::string error;
  // The tiles are merged row by row into a PNG, whatever the name says.
  if (!checkPicturePath(output, error)) {
    err << "merge-tiles: " << error << "\n";
    return 1;
  }
  if (!isPngPath(output)) {
    err << "merge-tiles: cannot write '" << output << "': the merged picture is a .png\n";
    return 1;
  }
  if (!mergeTiles(tiles, output, error)) {
    err << "merge-tiles: " << error << "\n";
    return 1;
  }
  return 0;
}

int encodeFramesCommand(const std::vector<std::string> &args, std::ostream &err) {
  std::string output, patternText;
  VideoEncoderOptions options;
  int64_t frames = -1;
  std::string error;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string &a = args[i];
    bool hasValue = i + 1 < args.size();
    if (a == "-o" && hasValue) {
      output = args[++i];
    } else if (a == "--fps" && hasValue) {
      char *end = nullptr;
      options.fps = std::strtod(args[++i].c_str(), &end);
      if (!end || *end || !(options.fps > 0) || !(options.fps <= 1000)) {
        err << "encode-frames: --fps '" << args[i] << "': expected a number in (0, 1000]\n";
        return 2;
      }
    } else if (a == "--codec" && hasValue) {
      options.codec = args[++i];
    } else if (a == "--frames" && hasValue) {
      auto n = parseFrameCount(args[++i], error);
      if (!n) {
        err << "encode-frames: " << error << "\n";
        return 2;
      }
      frames = *n;
    } else if (!a.empty() && a[0] == '-') {
      err << "encode-frames: unknown option '" << a << "'\n";
      return 2;
    } else if (patternText.empty()) {
      patternText = a;
    } else {
      err << "encode-frames: one frame pattern only\n";
      return 2;
    }
  }
  if (output.empty() || patternText.empty()) {
    err << "usage: imaginc encode-frames -o MOVIE.mp4 [--fps F] [--codec NAME] [--frames N] "
           "PATTERN\n";
    return 2;
  }
  auto pattern = parseFramePattern(patternText, error);
  if (!pattern) {
    err << "encode-frames: " << error << "\n";
    return 2;
  }
  std::unique_ptr<VideoEncoder> encoder;
  for (int64_t k = 0; frames < 0 ? k < kMaxFrames : k < frames; ++k) {
    std::string path = pattern->name(k);
    if (frames < 0 && !fileExists(path)) break;
    Image image;
    if (!readImage(path, image, error)) {
      err << "encode-frames: " << error << "\n";
      return 1;
    }
    if (!encoder) {
      encoder = VideoEncoder::open(output, image.width, image.height, options, error);
      if (!encoder) {
        err << "encode-frames: " << error << "\n";
        return 1;
      }
    }
    if (!encoder->addFrame(image, error)) {
      err << "encode-frames: '" << path << "': " << error << "\n";
      return 1;
    }
  }
  if (!encoder) {
    err << "encode-frames: no frame '" << pattern->name(0) << "'\n";
    return 1;
  }
  if (!encoder->finish(error)) {
    err << "encode-frames: " << error << "\n";
    return 1;
  }
  return 0;
}

int videoInfoCommand(const std::vector<std::string> &args, std::ostream &out,
                     std::ostream &err) {
  if (args.size() != 2) {
    err << "usage: imaginc video-info MOVIE\n";
    return 2;
  }
  std::string error;
  auto reader = VideoReader::open(args[1], error);
  if (!reader) {
    err << "video-info: " << error << "\n";
    return 1;
  }
  std::vector<uint8_t> rgb;
  int64_t frames = 0;
  while (reader->nextFrame(rgb, error)) ++frames;
  if (!error.empty()) {
    err << "video-info: " << error << "\n";
    return 1;
  }
  const VideoInfo &info = reader->info();
  out << "size " << info.width << "x" << info.height << "\nfps " << info.fps << "\ncodec "
      << info.codec << "\nframes " << frames << "\n";
  return 0;
}

} // namespace

bool isVideoCommand(const std::string &name) {
  return name == "merge-tiles" || name == "encode-frames" || name == "video-info";
}

int runVideoCommand(const std::vector<std::string> &args, std::ostream &out, std::ostream &err) {
  if (args.empty()) return 2;
  if (args[0] == "merge-tiles") return mergeTilesCommand(args, err);
  if (args[0] == "encode-frames") return encodeFramesCommand(args, err);
  if (args[0] == "video-info") return videoInfoCommand(args, out, err);
  err << "unknown command '" << args[0] << "'\n";
  return 2;
}

} // namespace imagin

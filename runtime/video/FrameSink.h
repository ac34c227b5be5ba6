// Where the frames of an animation go: numbered pictures (`-o f%04d.png`) or
// a video (`-o movie.mp4`). The driver and render executables render frame
// after frame and hand each one here.
#pragma once

#include "runtime/image/Image.h"
#include "runtime/video/FramePattern.h"
#include "runtime/video/VideoEncoder.h"

#include <cstdint>
#include <memory>
#include <string>

namespace imagin {

struct FrameSinkOptions {
  VideoEncoderOptions video;   // fps, codec
  int pngDepth = 8;            // numbered pictures: 8 or 16 bits a channel
  int threads = 1;             // numbered pictures: PNG compression threads
};

class FrameSink {
public:
  // `output` is a video path (isVideoPath), a frame pattern, or, only when
  // frameCount is 1, a plain picture name. Any other name with frameCount > 1
  // is refused with a message suggesting a pattern or a video.
  static std::unique_ptr<FrameSink> open(const std::string &output, int64_t frameCount,
                                         int width, int height, const FrameSinkOptions &options,
                                         std::string &error);
  ~FrameSink();   // an unfinished video is removed (see VideoEncoder)

  // Frame `index` (its number in the whole animation). Pictures are written
  // at once, atomically, each; a video needs consecutive increasing indices.
  bool add(int64_t index, const Image &frame, std::string &error);
  // Completes the video (renames it into place); nothing to do for pictures.
  bool finish(std::string &error);

  bool isVideo() const { return encoder_ != nullptr; }
  const VideoEncoder *encoder() const { return encoder_.get(); }
  // The file frame `index` goes to (the video itself for a video).
  std::string pathOf(int64_t index) const;

private:
  FrameSink() = default;
  std::string output_;
  std::optional<FramePattern> pattern_;
  std::unique_ptr<VideoEncoder> encoder_;
  int width_ = 0, height_ = 0, pngDepth_ = 8, threads_ = 1;
  int64_t nextVideoIndex_ = -1;
};

} // namespace imagin

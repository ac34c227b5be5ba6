// Frames of an animation to numbered pictures or a video.
#include "runtime/video/FrameSink.h"

#include "runtime/image/Image.h"
#include "runtime/video/TemporaryOutput.h"

#include <cctype>
#include <filesystem>
#include <system_error>

namespace imagin {

std::unique_ptr<FrameSink> FrameSink::open(const std::string &output, int64_t frameCount,
                                           int width, int height,
                                           const FrameSinkOptions &options, std::string &error) {
  std::unique_ptr<FrameSink> sink(new FrameSink());
  sink->output_ = output;
  sink->width_ = width;
  sink->height_ = height;
  sink->pngDepth_ = options.pngDepth == 16 ? 16 : 8;
  sink->threads_ = options.threads;
  if (isVideoPath(output)) {
    sink->encoder_ = VideoEncoder::open(output, width, height, options.video, error);
    if (!sink->encoder_) return nullptr;
    return sink;
  }
  if (looksLikeFramePattern(output)) {
    sink->pattern_ = parseFramePattern(output, error);
    if (!sink->pattern_) return nullptr;
    if (!checkPicturePath(sink->pattern_->name(0), error)) return nullptr;
    // `-o frames/f%04d.png` creates frames/ when it is missing.
    std::filesystem::path dir = std::filesystem::path(sink->pattern_->name(0)).parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec) &&
        !std::filesystem::create_directories(dir, ec)) {
      error = "cannot create the folder '" + dir.string() + "' for frames: " + ec.message();
      return nullptr;
    }
    return sink;
  }
  if (frameCount > 1) {
    error = "-o '" + output + "' names one picture but " + std::to_string(frameCount) +
            " frames are rendered: use a numbered name such as frames/f%04d.png or a video "
            "(.mp4, .mkv, .webm)";
    return nullptr;
  }
  if (!checkPicturePath(output, error)) return nullptr;
  return sink;
}

FrameSink::~FrameSink() = default;

std::string FrameSink::pathOf(int64_t index) const {
  if (pattern_) return pattern_->name(index);
  return output_;
}

bool FrameSink::add(int64_t index, const Image &frame, std::string &error) {
  if (frame.width != width_ || frame.height != height_) {
    error = "frame " + std::to_string(index) + " is " + std::to_string(frame.width) + "x" +
            std::to_string(frame.height) + ", not " + std::to_string(width_) + "x" +
            std::to_string(height_);
    return false;
  }
  if (encoder_) {
    if (nextVideoIndex_ >= 0 && index != nextVideoIndex_) {
      error = "video frames must come in order: got frame " + std::to_string(index) +
              " after " + std::to_string(nextVideoIndex_ - 1);
      return false;
    }
    nextVideoIndex_ = index + 1;
    return encoder_->addFrame(frame, error);
  }
  // Written under a temporary name and renamed (TemporaryOutput), so that a
  // render stopped by SIGINT/SIGTERM mid-picture leaves neither half a frame
  // nor its temporary file.
  const std::string path = pathOf(index);
  TemporaryOutput out(path);
  std::string ext = std::filesystem::path(path).extension().string();
  for (char &c : ext) c = char(std::tolower((unsigned char)c));
  bool ok = ext == ".bmp" ? writeBmp(frame, out.path(), error)
                          : writePng(frame, out.path(), pngDepth_, error, threads_);
  return ok && out.commit(error);
}

bool FrameSink::finish(std::string &error) {
  if (!encoder_) return true;
  return encoder_->finish(error);
}

} // namespace imagin

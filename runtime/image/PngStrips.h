// A PNG picture encoded strip by strip while it is still being rendered.
//
// The writer cuts a picture into strips of rows, each filtered and deflated
// on its own (PngWrite.cpp). A strip needs only its rows and the row above
// it, so it can be encoded as soon as those are final: the renderer reports
// rows as their tiles are finished (RenderOptions::rowsFinal), and the thread
// that completes a strip encodes it there, between tiles. What is left when
// the render ends is encoded then, and the strips are joined into the file.
// The file's bytes are those of writePng, whatever the order and the threads
// the strips were encoded in (they depend on nothing but the picture).
#pragma once

#include <memory>
#include <string>

namespace imagin {

struct Image;

class PngStrips {
public:
  // `image` is the picture to come, of width x height pixels: it may still be
  // empty or being drawn; only rows reported final are read.
  PngStrips(const Image &image, int width, int height, int bits);
  ~PngStrips();
  PngStrips(const PngStrips &) = delete;
  PngStrips &operator=(const PngStrips &) = delete;

  // Rows [y0, y1) of the picture are final: encodes, on the calling thread,
  // every strip this makes ready. Safe to call from several threads.
  void rowsFinal(int y0, int y1);
  // How many strips are encoded so far (tests).
  int encodedStrips() const;
  // Once every row is final (the picture drawn and of the announced size):
  // encodes the strips not yet encoded, on up to `threads` threads, and
  // writes the PNG file at `path`.
  bool write(const std::string &path, std::string &error, int threads);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What writeImage does for a PNG, from strips: PngStrips::write to a
// temporary file beside `path`, renamed over it.
bool writePngStrips(PngStrips &strips, const std::string &path, std::string &error, int threads);
// Whether writeImage writes `path` as a PNG (it does unless the name ends in .bmp).
bool isPngPath(const std::string &path);

} // namespace imagin

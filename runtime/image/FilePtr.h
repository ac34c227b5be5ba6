// An owned C FILE, closed when it goes out of scope (the picture readers and
// writers, which report errno).
#pragma once

#include <cstdio>
#include <memory>

namespace imagin {

struct FileCloser {
  void operator()(std::FILE *f) const {
    if (f) std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

} // namespace imagin

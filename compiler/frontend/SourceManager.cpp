// The table of source files: their text and where each line starts.
#include "compiler/frontend/SourceLocation.h"

#include <algorithm>

namespace imagin {

FileId SourceManager::addFile(std::string path, std::string text, FileId includedFrom,
                              SourceLoc includeLoc) {
  auto f = std::make_unique<File>();
  f->path = std::move(path);
  f->text = std::move(text);
  f->includedFrom = includedFrom;
  f->includeLoc = includeLoc;
  f->lineStarts.push_back(0);
  const std::string &t = f->text;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] == '\n') f->lineStarts.push_back(static_cast<uint32_t>(i + 1));
  files_.push_back(std::move(f));
  return static_cast<FileId>(files_.size() - 1);
}

SourceLoc SourceManager::locate(FileId id, uint32_t offset) const {
  size_t hint = 0;
  return locate(id, offset, hint);
}

SourceLoc SourceManager::locate(FileId id, uint32_t offset, size_t &hint) const {
  SourceLoc loc;
  if (id >= files_.size()) return loc;
  const File &f = *files_[id];
  const std::vector<uint32_t> &starts = f.lineStarts;
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(f.text.size()));
  // The last line start not after the offset: forward from the hint, or by
  // binary search when the offset lies before it.
  if (hint < starts.size() && starts[hint] <= offset) {
    while (hint + 1 < starts.size() && starts[hint + 1] <= offset) ++hint;
  } else {
    hint = static_cast<size_t>(std::upper_bound(starts.begin(), starts.end(), offset) - starts.begin()) - 1;
  }
  loc.file = id;
  loc.offset = offset;
  loc.line = static_cast<uint32_t>(hint + 1);
  loc.column = offset - starts[hint] + 1;
  return loc;
}

std::string_view SourceManager::lineText(FileId id, uint32_t line) const {
  if (id >= files_.size()) return {};
  const File &f = *files_[id];
  if (line == 0 || line > f.lineStarts.size()) return {};
  size_t begin = f.lineStarts[line - 1];
  size_t end = line < f.lineStarts.size() ? f.lineStarts[line] - 1 : f.text.size();
  std::string_view text(f.text);
  std::string_view l = text.substr(begin, end - begin);
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  return l;
}

} // namespace imagin

// Positions in scene source files, and the table of the files read.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace imagin {

using FileId = uint32_t;
inline constexpr FileId kNoFile = ~0u;

// A point in a source file: byte offset, plus 1-based line and column.
struct SourceLoc {
  FileId file = kNoFile;
  uint32_t offset = 0;
  uint32_t line = 0;
  uint32_t column = 0;
  bool valid() const { return file != kNoFile; }
};

// [begin, end) within one file.
struct SourceRange {
  SourceLoc begin;
  SourceLoc end;
};

// Owns the text of every file of a scene; hands out FileIds.
class SourceManager {
public:
  struct File {
    std::string path;          // as opened (absolute or relative to the current directory)
    std::string text;
    std::vector<uint32_t> lineStarts;   // offsets of the first byte of each line
    FileId includedFrom = kNoFile;      // the file whose #import read this one
    SourceLoc includeLoc;               // where that #import is
  };

  FileId addFile(std::string path, std::string text, FileId includedFrom = kNoFile,
                 SourceLoc includeLoc = {});
  const File &file(FileId id) const { return *files_[id]; }
  size_t fileCount() const { return files_.size(); }
  // Line and column of a byte offset.
  SourceLoc locate(FileId id, uint32_t offset) const;
  // The same, searching forward from the line `hint` (a 0-based index,
  // updated to the line found) when the offset is not before it: offsets met
  // in order, a lexer's tokens, find their line in a step or two instead of
  // a binary search over the file's lines each.
  SourceLoc locate(FileId id, uint32_t offset, size_t &hint) const;
  // The text of a 1-based line, without its line break.
  std::string_view lineText(FileId id, uint32_t line) const;

private:
  std::vector<std::unique_ptr<File>> files_;
};

} // namespace imagin

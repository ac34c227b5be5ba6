// Diagnostics: the message format, caret lines, the error cap, suggestions.
#include "compiler/frontend/Diagnostics.h"

#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <string>

namespace imagin {
namespace {

SourceRange rangeAt(const SourceManager &sm, FileId f, uint32_t begin, uint32_t end) {
  return {sm.locate(f, begin), sm.locate(f, end)};
}

TEST(SourceManager, LinesAndColumns) {
  SourceManager sm;
  FileId f = sm.addFile("a.img", "ab\ncd\r\n\nxyz");
  SourceLoc l = sm.locate(f, 4);
  EXPECT_EQ(l.line, 2u);
  EXPECT_EQ(l.column, 2u);
  EXPECT_EQ(sm.locate(f, 8).line, 4u);
  EXPECT_EQ(sm.lineText(f, 2), "cd");
  EXPECT_EQ(sm.lineText(f, 3), "");
  EXPECT_EQ(sm.lineText(f, 4), "xyz");
  EXPECT_EQ(sm.lineText(f, 5), "");
}

// The hinted lookup (the lexer's) finds what the binary search finds, for
// offsets in order, out of order, past the end, and from any stale hint.
TEST(SourceManager, HintedLocateEqualsTheSearch) {
  SourceManager sm;
  const std::string text = "ab\ncd\r\n\n\nxyz\n";
  FileId f = sm.addFile("a.img", text);
  auto same = [](SourceLoc a, SourceLoc b) {
    return a.file == b.file && a.offset == b.offset && a.line == b.line && a.column == b.column;
  };
  size_t hint = 0;
  for (uint32_t o = 0; o <= text.size() + 3; ++o) EXPECT_TRUE(same(sm.locate(f, o, hint), sm.locate(f, o))) << o;
  for (uint32_t o = uint32_t(text.size()) + 3; o-- > 0;) EXPECT_TRUE(same(sm.locate(f, o, hint), sm.locate(f, o))) << o;
  for (size_t start : {size_t(0), size_t(2), size_t(5), size_t(99)})
    for (uint32_t o = 0; o <= text.size(); ++o) {
      size_t h = start;
      EXPECT_TRUE(same(sm.locate(f, o, h), sm.locate(f, o))) << start << " " << o;
      EXPECT_EQ(h + 1, sm.locate(f, o).line);
    }
}

TEST(Diagnostics, ErrorFormatWithCaret) {
  SourceManager sm;
  FileId f = sm.addFile("scene.img", "x = 1\nsphere { [0, 0, 0] }\n");
  std::ostringstream out;
  Diagnostics d(sm, out);
  d.error(rangeAt(sm, f, 15, 24), "bad vector");
  EXPECT_EQ(out.str(), "scene.img:2:10: error: bad vector\n"
                       "sphere { [0, 0, 0] }\n"
                       "         ^~~~~~~~~\n");
  EXPECT_EQ(d.errorCount(), 1u);
}

TEST(Diagnostics, CaretFollowsTabs) {
  SourceManager sm;
  FileId f = sm.addFile("t.img", "\t\tfoo");
  std::ostringstream out;
  Diagnostics d(sm, out);
  d.warning(rangeAt(sm, f, 2, 5), "w");
  EXPECT_EQ(out.str(), "t.img:1:3: warning: w\n\t\tfoo\n\t\t^~~\n");
  EXPECT_EQ(d.errorCount(), 0u);
}

TEST(Diagnostics, NotesAndImportChain) {
  SourceManager sm;
  FileId main = sm.addFile("main.img", "#import \"a.i\"\n");
  FileId a = sm.addFile("a.i", "oops", main, sm.locate(main, 0));
  std::ostringstream out;
  Diagnostics d(sm, out);
  d.error(rangeAt(sm, a, 0, 4), "bad");
  d.note(rangeAt(sm, a, 0, 1), "see here");
  std::string s = out.str();
  EXPECT_NE(s.find("a.i:1:1: error: bad\n"), std::string::npos) << s;
  EXPECT_NE(s.find("main.img:1:1: note: in file imported from here\n"), std::string::npos) << s;
  EXPECT_NE(s.find("a.i:1:1: note: see here\n"), std::string::npos) << s;
}

TEST(Diagnostics, CapsErrorsAndDropsTheirNotes) {
  SourceManager sm;
  FileId f = sm.addFile("c.img", "x");
  std::ostringstream out;
  Diagnostics d(sm, out);
  for (int i = 0; i < 30; ++i) {
    d.error(rangeAt(sm, f, 0, 1), "e" + std::to_string(i));
    d.note(rangeAt(sm, f, 0, 1), "n" + std::to_string(i));
  }
  std::string s = out.str();
  EXPECT_EQ(d.errorCount(), Diagnostics::kMaxErrors);
  EXPECT_TRUE(d.tooManyErrors());
  EXPECT_NE(s.find("error: e19\n"), std::string::npos);
  EXPECT_EQ(s.find("error: e20\n"), std::string::npos);
  EXPECT_EQ(s.find("note: n20\n"), std::string::npos);
  EXPECT_NE(s.find("too many errors"), std::string::npos);
}

TEST(Diagnostics, LongLinesAreWindowed) {
  SourceManager sm;
  std::string line(10000, 'a');
  FileId f = sm.addFile("l.img", line);
  std::ostringstream out;
  Diagnostics d(sm, out);
  d.error(rangeAt(sm, f, 5000, 5001), "here");
  EXPECT_LT(out.str().size(), 500u);
  EXPECT_NE(out.str().find("l.img:1:5001: error: here"), std::string::npos);
}

TEST(Diagnostics, ClosestMatch) {
  std::array<std::string_view, 5> words = {"material", "texture", "sphere", "interpolation", "box"};
  EXPECT_EQ(closestMatch("materiel", words), "material");
  EXPECT_EQ(closestMatch("sphear", words), "sphere");
  EXPECT_EQ(closestMatch("interpolaton", words), "interpolation");
  EXPECT_EQ(closestMatch("bx", words), "box");
  EXPECT_EQ(closestMatch("zzzzzz", words), "");
  EXPECT_EQ(didYouMean("texure", words), " (did you mean 'texture'?)");
  EXPECT_EQ(didYouMean("qqqq", words), "");
  EXPECT_EQ(closestMatch("box", words), "");   // the word itself is no suggestion
}

} // namespace
} // namespace imagin

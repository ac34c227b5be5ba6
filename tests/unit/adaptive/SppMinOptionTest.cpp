// --spp-min on the command line of render executables and imaginc --jit
// (both parse it with parseRenderArg): the value lands in RenderOptions, the
// default is the first round of before, and bad values are refused by name.
#include "runtime/exe/RenderArgs.h"
#include "runtime/render/AdaptiveSampler.h"

#include <gtest/gtest.h>

#include <vector>

using namespace imagin;

namespace {

bool parse(std::vector<const char *> words, RenderArgs &args, std::string &error) {
  words.insert(words.begin(), "scene");
  return parseRenderArgs(static_cast<int>(words.size()), const_cast<char **>(words.data()), args, error);
}

} // namespace

TEST(SppMinOption, LandsInTheRenderOptions) {
  RenderArgs a;
  std::string error;
  EXPECT_EQ(a.render.sppMin, kAdaptiveDefaultFirstRound);
  ASSERT_TRUE(parse({"--spp-min", "4", "--spp-max", "64", "--error", "0.02"}, a, error)) << error;
  EXPECT_EQ(a.render.sppMin, 4);
  EXPECT_EQ(a.render.sppMax, 64);
  EXPECT_EQ(a.render.adaptiveError, 0.02);
  RenderArgs b;
  ASSERT_TRUE(parse({"--spp-min", "1048576"}, b, error)) << error;
  EXPECT_EQ(b.render.sppMin, 1 << 20);
}

TEST(SppMinOption, RefusesWhatIsNotAPowerOfTwoFromTwo) {
  for (const char *bad : {"0", "1", "3", "6", "-2", "2097152", "two", "2.0", ""}) {
    RenderArgs a;
    std::string error;
    EXPECT_FALSE(parse({"--spp-min", bad}, a, error)) << bad;
    EXPECT_EQ(error, std::string("--spp-min expects a power of two from 2 to 1048576, not '") + bad + "'");
  }
  RenderArgs a;
  std::string error;
  EXPECT_FALSE(parse({"--spp-min"}, a, error));
  EXPECT_EQ(error, "option --spp-min needs a value");
}

TEST(SppMinOption, IsInTheUsage) {
  EXPECT_NE(renderArgsUsage("scene").find("--spp-min N"), std::string::npos);
}

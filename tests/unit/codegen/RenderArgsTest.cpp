#include "runtime/exe/RenderArgs.h"
#include "runtime/exe/SceneRunner.h"

#include <gtest/gtest.h>

#include <vector>

namespace imagin {
namespace {

bool parse(std::vector<const char *> words, RenderArgs &args, std::string &error) {
  words.insert(words.begin(), "scene");
  return parseRenderArgs(static_cast<int>(words.size()), const_cast<char **>(words.data()), args, error);
}

TEST(RenderArgs, EveryOptionLandsWhereItBelongs) {
  RenderArgs a;
  std::string error;
  ASSERT_TRUE(parse({"-o", "p.bmp", "--size", "320x200", "--spp", "4", "--depth", "16", "--threads",
                     "3", "--clock", "2.5", "--seed", "7", "--quiet", "--max-depth", "5", "--max-loop", "99",
                     "--stats"},
                    a, error))
      << error;
  EXPECT_EQ(a.render.output, "p.bmp");
  EXPECT_EQ(a.render.width, 320);
  EXPECT_EQ(a.render.height, 200);
  EXPECT_EQ(a.render.spp, 4);
  EXPECT_EQ(a.render.pngDepth, 16);
  EXPECT_EQ(a.render.threads, 3);
  EXPECT_EQ(a.clock, 2.5);
  EXPECT_TRUE(a.clockGiven);
  EXPECT_EQ(a.seed, 7u);
  EXPECT_EQ(a.render.seed, 7u);
  EXPECT_TRUE(a.render.quiet);
  EXPECT_EQ(a.render.maxDepth, 5);
  EXPECT_EQ(a.loopLimit, 99u);
  EXPECT_TRUE(a.stats);
  EXPECT_TRUE(sceneRunSettings(a).stats);
}

TEST(RenderArgs, DefaultsAreTheIssuesDefaults) {
  RenderArgs a;
  std::string error;
  ASSERT_TRUE(parse({}, a, error));
  EXPECT_EQ(a.render.width, 640);
  EXPECT_EQ(a.render.height, 480);
  EXPECT_EQ(a.render.spp, 1);
  EXPECT_EQ(a.render.pngDepth, 8);
  EXPECT_EQ(a.render.threads, 0);
  EXPECT_EQ(a.clock, 0);
  EXPECT_FALSE(a.help);
}

TEST(RenderArgs, BadValuesAreRefusedWithTheirOption) {
  for (std::vector<const char *> bad :
       {std::vector<const char *>{"--size", "640"}, {"--size", "0x10"}, {"--size", "10x99999"},
        {"--depth", "12"}, {"--spp", "0"}, {"--spp"}, {"--clock", "nan"}, {"--clock", "1e999"},
        {"--threads", "-1"}, {"--seed", "x"}, {"--frobnicate"}, {"-o", ""}}) {
    RenderArgs a;
    std::string error;
    EXPECT_FALSE(parse(bad, a, error)) << bad[0];
    EXPECT_NE(error.find(bad[0]), std::string::npos) << error;
  }
}

TEST(RenderArgs, HelpStopsParsing) {
  RenderArgs a;
  std::string error;
  ASSERT_TRUE(parse({"--help", "--bogus"}, a, error));
  EXPECT_TRUE(a.help);
  EXPECT_NE(renderArgsUsage("scene").find("--spp"), std::string::npos);
}

} // namespace
} // namespace imagin

// Text: glyph outlines against FreeType's own rasteriser (an independent
// judge of the nonzero fill), layout (advances, spacing, kerning,
// alignments, dimension), overlapping glyphs merged without inner walls,
// the conic convergence point, and the factory's errors.
#include "runtime/shapes/GlyphOutline.h"
#include "runtime/shapes/TextShape.h"

#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>

namespace imagin {
namespace {

const char *kFont = IMAGIN_TEST_FONT;

Object textObject(const std::string &text, double dimension = 1, uint8_t h = 0, uint8_t v = 0,
                  double spacing = 0, double conic = 1) {
  Object o{};
  o.kind = Object::Kind::Text;
  Sweep &sweep = o.sweep.edit();
  sweep.text = text;
  sweep.font = kFont;
  // From z = 1 down to z = 0: read from above, glyph (x, y) is world (x, y).
  o.points = {{0, 0, 1}, {0, 0, 0}};
  o.scalars = {dimension};
  sweep.hAlignment = h;
  sweep.vAlignment = v;
  sweep.spacing = spacing;
  sweep.conicFactor = conic;
  return o;
}

std::unique_ptr<Shape> makeText(const Object &o) {
  std::string why;
  auto s = makeTextShape(o, why);
  EXPECT_NE(s, nullptr) << why;
  return s;
}

// FreeType's anti-aliased coverage of one character at `ppem` pixels per em,
// with the pixel centres' positions in em.
struct Coverage {
  int width = 0, rows = 0;
  std::vector<unsigned char> gray;
  double left = 0, top = 0, ppem = 0;
  double x(int i) const { return (left + i + 0.5) / ppem; }
  double y(int j) const { return (top - j - 0.5) / ppem; }
};

Coverage rasterise(char c, int ppem) {
  Coverage cov;
  FT_Library lib;
  FT_Face face;
  EXPECT_EQ(FT_Init_FreeType(&lib), 0);
  EXPECT_EQ(FT_New_Face(lib, kFont, 0, &face), 0);
  FT_Set_Pixel_Sizes(face, 0, ppem);
  FT_Load_Char(face, static_cast<unsigned char>(c), FT_LOAD_NO_HINTING | FT_LOAD_RENDER);
  const FT_Bitmap &b = face->glyph->bitmap;
  cov.width = int(b.width);
  cov.rows = int(b.rows);
  cov.left = face->glyph->bitmap_left;
  cov.top = face->glyph->bitmap_top;
  cov.ppem = ppem;
  for (int j = 0; j < cov.rows; ++j)
    for (int i = 0; i < cov.width; ++i) cov.gray.push_back(b.buffer[j * b.pitch + i]);
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
  return cov;
}

// The font's advance width of a character, em.
double advanceOf(char c) {
  FT_Library lib;
  FT_Face face;
  EXPECT_EQ(FT_Init_FreeType(&lib), 0);
  EXPECT_EQ(FT_New_Face(lib, kFont, 0, &face), 0);
  FT_Load_Char(face, static_cast<unsigned char>(c), FT_LOAD_NO_SCALE);
  double a = double(face->glyph->metrics.horiAdvance) / face->units_per_EM;
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
  return a;
}

TEST(Text, GlyphPathsAreClosedAndContinuous) {
  GlyphLayout layout;
  std::string why;
  ASSERT_TRUE(layoutGlyphs(kFont, "Ag8%@&B", 0, layout, why)) << why;
  ASSERT_EQ(layout.glyphs.size(), 7u);
  for (const auto &g : layout.glyphs) {
    ASSERT_FALSE(g.curves.empty());
    size_t bad = 0;
    EXPECT_EQ(checkPrismPaths(g.curves, bad), "");
  }
  // TrueType outlines are quadratic: the layout must carry conic arcs.
  int quadratics = 0;
  for (const auto &c : layout.glyphs[1].curves) quadratics += c.kind == Curve2D::Kind::Quadratic;
  EXPECT_GT(quadratics, 4);
}

TEST(Text, FillMatchesFreeTypesRasteriser) {
  for (char c : {'A', 'g', '8', '%', '@', '&', 'B', 'e', 'Q'}) {
    Coverage cov = rasterise(c, 48);
    auto text = makeText(textObject(std::string(1, c)));
    int checked = 0, wrong = 0;
    for (int j = 0; j < cov.rows; ++j)
      for (int i = 0; i < cov.width; ++i) {
        unsigned char g = cov.gray[j * cov.width + i];
        if (g != 0 && g != 255) continue;   // an edge pixel: no verdict at its centre
        double x = cov.x(i), y = cov.y(j);
        bool solid = g == 255;
        bool inside = text->inside({x, y, 0.5});
        // Down the axis from above the cap: a hit on the cap exactly there.
        Hit h;
        bool hit = text->intersect({{x, y, 2}, {0, 0, -1}}, 0, 10, h);
        wrong += inside != solid;
        wrong += hit != solid;
        if (hit) {
          EXPECT_NEAR(h.t, 1, 1e-12);
        }
        ++checked;
      }
    EXPECT_GT(checked, 300) << c;
    EXPECT_EQ(wrong, 0) << "character " << c;
  }
}

TEST(Text, AdvancesSpacingAndDimension) {
  GlyphLayout one, two, spaced;
  std::string why;
  ASSERT_TRUE(layoutGlyphs(kFont, "H", 0, one, why));
  ASSERT_TRUE(layoutGlyphs(kFont, "HH", 0, two, why));
  ASSERT_TRUE(layoutGlyphs(kFont, "HH", 0.25, spaced, why));
  double advance = two.glyphs[1].minX - two.glyphs[0].minX;
  EXPECT_NEAR(advance, advanceOf('H'), 1e-15);
  EXPECT_NEAR(spaced.glyphs[1].minX - spaced.glyphs[0].minX, advance + 0.25, 1e-15);
  EXPECT_NEAR(two.maxX - one.maxX, advance, 1e-15);
  // dimension scales the whole layout.
  auto a = makeText(textObject("HH", 1, 1, 2)), b = makeText(textObject("HH", 3, 1, 2));
  EXPECT_NEAR(b->bounds().hi.x, 3 * a->bounds().hi.x, 1e-5);
  EXPECT_NEAR(b->bounds().hi.y, 3 * a->bounds().hi.y, 1e-5);
}

TEST(Text, KerningFromTheFont) {
  // Kerning moves the second glyph of a kerned pair relative to an unkerned
  // layout of the same glyphs: compare "AV" with the advance of "A" alone.
  FT_Library lib;
  FT_Face face;
  ASSERT_EQ(FT_Init_FreeType(&lib), 0);
  ASSERT_EQ(FT_New_Face(lib, kFont, 0, &face), 0);
  bool hasKern = FT_HAS_KERNING(face);
  FT_Vector delta{};
  FT_Get_Kerning(face, FT_Get_Char_Index(face, 'A'), FT_Get_Char_Index(face, 'V'), FT_KERNING_UNSCALED, &delta);
  FT_Load_Char(face, 'A', FT_LOAD_NO_SCALE);
  double advanceA = double(face->glyph->metrics.horiAdvance) / face->units_per_EM;
  double kern = double(delta.x) / face->units_per_EM;
  FT_Done_Face(face);
  FT_Done_FreeType(lib);

  GlyphLayout av, v;
  std::string why;
  ASSERT_TRUE(layoutGlyphs(kFont, "AV", 0, av, why));
  ASSERT_TRUE(layoutGlyphs(kFont, "V", 0, v, why));
  EXPECT_NEAR(av.glyphs[1].minX - v.glyphs[0].minX, advanceA + kern, 1e-15);
  // DejaVu Sans (the test font) has a kern table: A and V are pulled together.
  ASSERT_TRUE(hasKern);
  EXPECT_LT(kern, 0);
  EXPECT_TRUE(av.kerned);
  GlyphLayout hh;
  ASSERT_TRUE(layoutGlyphs(kFont, "HH", 0, hh, why));
  EXPECT_FALSE(hh.kerned);
}

TEST(Text, Alignments) {
  const double pad = 1e-5;   // the prisms' box padding
  auto centred = makeText(textObject("Hello", 1, 3, 3));
  Bounds3 c = centred->bounds();
  EXPECT_NEAR(c.lo.x, -c.hi.x, pad);
  EXPECT_NEAR(c.lo.y, -c.hi.y, pad);
  auto leftBottom = makeText(textObject("Hello", 1, 1, 2));
  EXPECT_NEAR(leftBottom->bounds().lo.x, 0, pad);
  EXPECT_NEAR(leftBottom->bounds().lo.y, 0, pad);
  auto rightTop = makeText(textObject("Hello", 1, 2, 1));
  EXPECT_NEAR(rightTop->bounds().hi.x, 0, pad);
  EXPECT_NEAR(rightTop->bounds().hi.y, 0, pad);
  // No alignment: the first character's origin on the axis; H has a positive
  // left side bearing and these capitals sit on the baseline.
  auto none = makeText(textObject("HELL"));
  EXPECT_GT(none->bounds().lo.x, 0.05);
  EXPECT_NEAR(none->bounds().lo.y, 0, pad);
}

TEST(Text, OverlappingGlyphsMergeWithoutInnerWalls) {
  // Two O's pulled into each other by a negative spacing: one cluster, and
  // along any line the solid is the union of the two O's alone.
  const double spacing = -0.35;
  GlyphLayout oo;
  std::string why;
  ASSERT_TRUE(layoutGlyphs(kFont, "OO", spacing, oo, why));
  ASSERT_LT(oo.glyphs[1].minX + 0.1, oo.glyphs[0].maxX);   // they do overlap
  Object both = textObject("OO", 1, 0, 0, spacing);
  std::vector<std::vector<Curve2D>> clusters;
  ASSERT_TRUE(textClusters(both, clusters, why));
  EXPECT_EQ(clusters.size(), 1u);
  auto merged = makeText(both);
  // Each O alone, as a prism of its own laid-out curves.
  PrismShape first({0, 0, 0}, {0, 0, 1}, oo.glyphs[0].curves, 1, true, false);
  PrismShape second({0, 0, 0}, {0, 0, 1}, oo.glyphs[1].curves, 1, true, false);
  int lines = 0;
  for (double y = 0.02; y < 0.74; y += 0.013) {
    Ray ray{{-1, y, 0.5}, {1, 0, 0}};
    IntervalList a, b, m;
    first.intervals(ray, a);
    second.intervals(ray, b);
    merged->intervals(ray, m);
    // Union of a and b, by sampling.
    for (double x = -0.5; x < 2.5; x += 0.0007) {
      double t = x + 1;
      auto in = [&](const IntervalList &l) {
        for (const Interval &s : l)
          if (t > s.enter.t && t < s.leave.t) return true;
        return false;
      };
      bool expect = in(a) || in(b);
      bool got = in(m);
      // Within rounding of a boundary the sampled verdict may go either way.
      bool nearEdge = false;
      for (const IntervalList *l : {&a, &b, &m})
        for (const Interval &s : *l) nearEdge |= std::fabs(t - s.enter.t) < 1e-9 || std::fabs(t - s.leave.t) < 1e-9;
      if (!nearEdge) {
        ASSERT_EQ(got, expect) << "y " << y << " x " << x;
      }
    }
    ++lines;
  }
  EXPECT_GT(lines, 40);
}

TEST(Text, ConicConvergesOnTheAlignmentPoint) {
  // conic_factor k: at the cap the section is the base section scaled by k
  // about the axis (the alignment point, here the ink box's centre).
  const double k = 0.5;
  auto straight = makeText(textObject("ABC", 1, 3, 3, 0, 1));
  auto conic = makeText(textObject("ABC", 1, 3, 3, 0, k));
  int agree = 0;
  for (double x = -1.1; x < 1.1; x += 0.0137)
    for (double y = -0.4; y < 0.4; y += 0.0131) {
      bool base = straight->inside({x, y, 1 - 1e-9});   // the first point's end
      bool top = conic->inside({x * k, y * k, 1e-9});
      bool mid = conic->inside({x * 0.75, y * 0.75, 0.5});
      agree += base == top && base == mid;
    }
  // 160 x 61 samples; only those within rounding of an edge may disagree.
  EXPECT_GE(agree, 160 * 61 - 20);
}

TEST(Text, ThicknessIsTheFirstToSecondPoint) {
  Object o = textObject("I", 1);
  o.points = {{0, 0, 0.3}, {0, 0, 0.1}};   // extruded downwards, thickness 0.2
  auto text = makeText(o);
  GlyphLayout layout;
  std::string why;
  ASSERT_TRUE(layoutGlyphs(kFont, "I", 0, layout, why));
  // Read from above (the first point's side): glyph (x, y) is world (x, y).
  // Probe the middle of the I's stem.
  double x = 0.5 * (layout.minX + layout.maxX), y = 0.5 * (layout.minY + layout.maxY);
  Hit h;
  ASSERT_TRUE(text->intersect({{x, y, 5}, {0, 0, -1}}, 0, 10, h));
  EXPECT_NEAR(h.t, 4.7, 1e-12);
  EXPECT_EQ(h.part, 1u);
  SurfacePoint sp = text->surface({x, y, 0.3}, h);
  EXPECT_GT(normalize(sp.normal).z, 0.999);   // the base cap faces away from the second point
  EXPECT_TRUE(text->inside({x, y, 0.2}));
  EXPECT_FALSE(text->inside({x, y, 0.35}));
}

TEST(Text, FactoryErrors) {
  std::string why;
  Object missing = textObject("A");
  missing.sweep.edit().font = "/nonexistent/font.ttf";
  EXPECT_EQ(makeTextShape(missing, why), nullptr);
  EXPECT_NE(why.find("font"), std::string::npos) << why;
  EXPECT_EQ(makeTextShape(textObject("   "), why), nullptr);
  EXPECT_NE(why.find("no visible"), std::string::npos) << why;
  EXPECT_EQ(makeTextShape(textObject("A", 0), why), nullptr);
  EXPECT_NE(why.find("dimension"), std::string::npos) << why;
  Object notAFont = textObject("A");
  notAFont.sweep.edit().font = __FILE__;
  EXPECT_EQ(makeTextShape(notAFont, why), nullptr);
  // Characters 128 … 255 (from \ddd codes) map through Latin-1: \351 is é.
  GlyphLayout layout;
  ASSERT_TRUE(layoutGlyphs(kFont, std::string(1, char(0xE9)), 0, layout, why));
  EXPECT_TRUE(layout.hasInk);
  GlyphLayout plainE;
  ASSERT_TRUE(layoutGlyphs(kFont, "e", 0, plainE, why));
  EXPECT_GT(layout.maxY, plainE.maxY + 0.1);   // the accent
}

} // namespace
} // namespace imagin

namespace imagin {
namespace {

TEST(Text, ReadsCorrectlyFromTheFirstPointsSide) {
  // An "L": stem on the left, foot to the right at the bottom. Lying on the
  // floor from [0,0,0.1] to [0,0,0] (the reference's later examples), seen
  // from above with x to the right and y up: the foot is at low y.
  GlyphLayout layout;
  std::string why;
  ASSERT_TRUE(layoutGlyphs(kFont, "L", 0, layout, why));
  double left = layout.minX + 0.03, right = layout.maxX - 0.03;
  double low = layout.minY + 0.03, high = layout.maxY - 0.03;
  Object flat = textObject("L");
  flat.points = {{0, 0, 0.1}, {0, 0, 0}};
  auto f = makeText(flat);
  EXPECT_TRUE(f->inside({left, high, 0.05}));
  EXPECT_TRUE(f->inside({right, low, 0.05}));
  EXPECT_FALSE(f->inside({right, high, 0.05}));
  // Standing from [0,0,0] to [0,0.2,0] (the reference's first example), seen
  // from the -y side with z up: glyph up is +z, glyph right is +x.
  Object standing = textObject("L");
  standing.points = {{0, 0, 0}, {0, 0.2, 0}};
  auto s = makeText(standing);
  EXPECT_TRUE(s->inside({left, 0.1, high}));
  EXPECT_TRUE(s->inside({right, 0.1, low}));
  EXPECT_FALSE(s->inside({right, 0.1, high}));
  EXPECT_FALSE(s->inside({left, 0.1, -high}));
}

} // namespace
} // namespace imagin

// FreeType -> closed Curve2D paths in em units (see GlyphOutline.h).
#include "runtime/shapes/GlyphOutline.h"

#include "runtime/shapes/FreeTypeLibrary.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace imagin {

namespace {

// Owns the library and the face for the length of one layout.
struct FontHandle {
  const FreeTypeFunctions &ft;
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FontHandle() {
    if (face) ft.FT_Done_Face(face);
    if (library) ft.FT_Done_FreeType(library);
  }
};

// Collects one glyph's contours. Points arrive in font units (integers, the
// glyph loaded unscaled); every point is converted by the same expression,
// so the point closing a contour equals its first point exactly.
struct OutlineSink {
  double penX;       // the character's origin, em
  double unitsPerEm;
  std::vector<Curve2D> *curves;
  double cx = 0, cy = 0;   // current point, em
  double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;

  double x(const FT_Vector *v) const { return penX + double(v->x) / unitsPerEm; }
  double y(const FT_Vector *v) const { return double(v->y) / unitsPerEm; }
  void grow(double px, double py) {
    minX = std::fmin(minX, px), maxX = std::fmax(maxX, px);
    minY = std::fmin(minY, py), maxY = std::fmax(maxY, py);
  }
};

int moveTo(const FT_Vector *to, void *user) {
  auto *s = static_cast<OutlineSink *>(user);
  s->cx = s->x(to);
  s->cy = s->y(to);
  s->grow(s->cx, s->cy);
  return 0;
}

int lineTo(const FT_Vector *to, void *user) {
  auto *s = static_cast<OutlineSink *>(user);
  double x = s->x(to), y = s->y(to);
  if (x == s->cx && y == s->cy) return 0;   // FreeType's closing line of a closed contour
  Curve2D c{};
  c.kind = Curve2D::Kind::Segment;
  c.x[0] = s->cx, c.y[0] = s->cy, c.x[1] = x, c.y[1] = y;
  s->curves->push_back(c);
  s->cx = x, s->cy = y;
  s->grow(x, y);
  return 0;
}

int conicTo(const FT_Vector *control, const FT_Vector *to, void *user) {
  auto *s = static_cast<OutlineSink *>(user);
  Curve2D c{};
  c.kind = Curve2D::Kind::Quadratic;
  c.x[0] = s->cx, c.y[0] = s->cy;
  c.x[1] = s->x(control), c.y[1] = s->y(control);
  c.x[2] = s->x(to), c.y[2] = s->y(to);
  s->curves->push_back(c);
  s->cx = c.x[2], s->cy = c.y[2];
  // The control points bound the curve (convex hull): a conservative ink box.
  s->grow(c.x[1], c.y[1]);
  s->grow(c.x[2], c.y[2]);
  return 0;
}

int cubicTo(const FT_Vector *c1, const FT_Vector *c2, const FT_Vector *to, void *user) {
  auto *s = static_cast<OutlineSink *>(user);
  Curve2D c{};
  c.kind = Curve2D::Kind::Bezier;
  c.x[0] = s->cx, c.y[0] = s->cy;
  c.x[1] = s->x(c1), c.y[1] = s->y(c1);
  c.x[2] = s->x(c2), c.y[2] = s->y(c2);
  c.x[3] = s->x(to), c.y[3] = s->y(to);
  s->curves->push_back(c);
  s->cx = c.x[3], s->cy = c.y[3];
  for (int k = 1; k < 4; ++k) s->grow(c.x[k], c.y[k]);
  return 0;
}

// Drops the paths of a glyph that do not close on their first point (a
// malformed font); PrismShape needs closed, continuous paths.
void keepClosedPaths(std::vector<Curve2D> &curves) {
  std::vector<Curve2D> kept;
  size_t start = 0;
  auto startOf = [](const Curve2D &c, double &x, double &y) { x = c.x[0], y = c.y[0]; };
  auto endOf = [](const Curve2D &c, double &x, double &y) {
    int last = c.kind == Curve2D::Kind::Segment ? 1 : c.kind == Curve2D::Kind::Quadratic ? 2 : 3;
    x = c.x[last], y = c.y[last];
  };
  while (start < curves.size()) {
    double sx, sy;
    startOf(curves[start], sx, sy);
    size_t end = start;
    bool closed = false;
    for (; end < curves.size(); ++end) {
      double ex, ey;
      endOf(curves[end], ex, ey);
      if (ex == sx && ey == sy) {
        closed = true;
        break;
      }
    }
    if (closed) kept.insert(kept.end(), curves.begin() + start, curves.begin() + end + 1);
    start = end + 1;
  }
  curves.swap(kept);
}

} // namespace

bool layoutGlyphs(const std::string &fontPath, const std::string &text, double spacing, GlyphLayout &out,
                  std::string &why) {
  out = {};
  std::string unavailable;
  const FreeTypeFunctions *loaded = freeType(unavailable);
  if (!loaded) {
    why = "text: " + unavailable;
    return false;
  }
  const FreeTypeFunctions &ft = *loaded;
  FontHandle font{ft};
  if (ft.FT_Init_FreeType(&font.library) != 0) {
    why = "text: FreeType could not start";
    return false;
  }
  if (fontPath.empty() || ft.FT_New_Face(font.library, fontPath.c_str(), 0, &font.face) != 0) {
    why = "text: cannot read the font file '" + fontPath + "'";
    return false;
  }
  FT_Face face = font.face;
  if (!FT_IS_SCALABLE(face) || face->units_per_EM == 0) {
    why = "text: '" + fontPath + "' has no outlines (not a TrueType or OpenType font)";
    return false;
  }
  if (ft.FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0 && face->num_charmaps > 0)
    ft.FT_Set_Charmap(face, face->charmaps[0]);
  const double upem = face->units_per_EM;
  const bool kerning = FT_HAS_KERNING(face);

  FT_Outline_Funcs funcs{};
  funcs.move_to = moveTo;
  funcs.line_to = lineTo;
  funcs.conic_to = conicTo;
  funcs.cubic_to = cubicTo;

  long penUnits = 0;     // advances and kerning, font units (exact integers)
  FT_UInt previous = 0;
  out.minX = out.minY = INFINITY;
  out.maxX = out.maxY = -INFINITY;
  for (size_t i = 0; i < text.size(); ++i) {
    FT_ULong code = static_cast<unsigned char>(text[i]);
    FT_UInt index = ft.FT_Get_Char_Index(face, code);
    if (kerning && previous != 0 && index != 0) {
      FT_Vector delta{};
      if (ft.FT_Get_Kerning(face, previous, index, FT_KERNING_UNSCALED, &delta) == 0 && delta.x != 0) {
        penUnits += delta.x;
        out.kerned = true;
      }
    }
    GlyphLayout::Glyph glyph;
    if (ft.FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0 &&
        face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
      OutlineSink sink{double(penUnits) / upem + double(i) * spacing, upem, &glyph.curves};
      ft.FT_Outline_Decompose(&face->glyph->outline, &funcs, &sink);
      keepClosedPaths(glyph.curves);
      if (!glyph.curves.empty()) {
        glyph.minX = sink.minX, glyph.maxX = sink.maxX, glyph.minY = sink.minY, glyph.maxY = sink.maxY;
        // The string's ink box (for the alignments) is the exact box of the
        // outlines, not of their control points.
        FT_BBox box{};
        ft.FT_Outline_Get_BBox(&face->glyph->outline, &box);
        out.minX = std::fmin(out.minX, sink.penX + double(box.xMin) / upem);
        out.maxX = std::fmax(out.maxX, sink.penX + double(box.xMax) / upem);
        out.minY = std::fmin(out.minY, double(box.yMin) / upem);
        out.maxY = std::fmax(out.maxY, double(box.yMax) / upem);
        out.hasInk = true;
      }
      penUnits += face->glyph->metrics.horiAdvance;
    }
    out.glyphs.push_back(std::move(glyph));
    previous = index;
  }
  if (!out.hasInk) out.minX = out.maxX = out.minY = out.maxY = 0;
  return true;
}

} // namespace imagin

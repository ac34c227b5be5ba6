// FreeType, loaded when a text object is first laid out.
//
// Only text objects need FreeType, and its library with the two of Brotli it
// depends on cost every command their mapping and relocation at start (a
// page fault is slow on the benchmark machine), so the runtime opens it with
// dlopen on first use, by the soname of the headers it was compiled against,
// and calls it through the table below. A command that meets no text runs
// without FreeType installed at all. Internal to runtime/shapes.
#pragma once

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_BBOX_H

#include <string>

namespace imagin {

// X(function): every FreeType function GlyphOutline.cpp calls.
#define IMG_FREETYPE_FUNCTIONS(X)                                                                  \
  X(FT_Init_FreeType) X(FT_Done_FreeType) X(FT_New_Face) X(FT_Done_Face) X(FT_Select_Charmap)     \
  X(FT_Set_Charmap) X(FT_Get_Char_Index) X(FT_Get_Kerning) X(FT_Load_Glyph)                       \
  X(FT_Outline_Decompose) X(FT_Outline_Get_BBox)

struct FreeTypeFunctions {
#define IMG_FREETYPE_POINTER(name) decltype(&::name) name = nullptr;
  IMG_FREETYPE_FUNCTIONS(IMG_FREETYPE_POINTER)
#undef IMG_FREETYPE_POINTER
};

// The functions, opened once for the process; null with the reason in `why`
// when the library or one of them cannot be found.
const FreeTypeFunctions *freeType(std::string &why);

} // namespace imagin

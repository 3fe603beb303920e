// A 5x7 bitmap font for labels burnt into sample images (tier names, sphere
// radii, attribution), so the samples need no font library. Upper-case letters,
// digits and a little punctuation; lower case is drawn as upper case.
#pragma once

#include <cctype>
#include <cstdint>
#include <string_view>
#include <vector>

namespace glim::samples {

// Each glyph: 7 rows of 5 bits (bit 4 = leftmost column).
struct Glyph {
  char c;
  uint8_t rows[7];
};

inline const Glyph* findGlyph(char c) {
  static const Glyph kGlyphs[] = {
      {'A', {14, 17, 17, 31, 17, 17, 17}}, {'B', {30, 17, 17, 30, 17, 17, 30}}, {'C', {14, 17, 16, 16, 16, 17, 14}},
      {'D', {30, 17, 17, 17, 17, 17, 30}}, {'E', {31, 16, 16, 30, 16, 16, 31}}, {'F', {31, 16, 16, 30, 16, 16, 16}},
      {'G', {14, 17, 16, 23, 17, 17, 15}}, {'H', {17, 17, 17, 31, 17, 17, 17}}, {'I', {14, 4, 4, 4, 4, 4, 14}},
      {'J', {7, 2, 2, 2, 2, 18, 12}},      {'K', {17, 18, 20, 24, 20, 18, 17}}, {'L', {16, 16, 16, 16, 16, 16, 31}},
      {'M', {17, 27, 21, 21, 17, 17, 17}}, {'N', {17, 17, 25, 21, 19, 17, 17}}, {'O', {14, 17, 17, 17, 17, 17, 14}},
      {'P', {30, 17, 17, 30, 16, 16, 16}}, {'Q', {14, 17, 17, 17, 21, 18, 13}}, {'R', {30, 17, 17, 30, 20, 18, 17}},
      {'S', {15, 16, 16, 14, 1, 1, 30}},   {'T', {31, 4, 4, 4, 4, 4, 4}},       {'U', {17, 17, 17, 17, 17, 17, 14}},
      {'V', {17, 17, 17, 17, 17, 10, 4}},  {'W', {17, 17, 17, 21, 21, 21, 10}}, {'X', {17, 17, 10, 4, 10, 17, 17}},
      {'Y', {17, 17, 10, 4, 4, 4, 4}},     {'Z', {31, 1, 2, 4, 8, 16, 31}},     {'0', {14, 17, 19, 21, 25, 17, 14}},
      {'1', {4, 12, 4, 4, 4, 4, 14}},      {'2', {14, 17, 1, 2, 4, 8, 31}},     {'3', {31, 2, 4, 2, 1, 17, 14}},
      {'4', {2, 6, 10, 18, 31, 2, 2}},     {'5', {31, 16, 30, 1, 1, 17, 14}},   {'6', {6, 8, 16, 30, 17, 17, 14}},
      {'7', {31, 1, 2, 4, 8, 8, 8}},       {'8', {14, 17, 17, 14, 17, 17, 14}}, {'9', {14, 17, 17, 15, 1, 2, 12}},
      {'+', {0, 4, 4, 31, 4, 4, 0}},       {'-', {0, 0, 0, 31, 0, 0, 0}},       {'.', {0, 0, 0, 0, 0, 12, 12}},
      {':', {0, 12, 12, 0, 12, 12, 0}},    {'/', {1, 1, 2, 4, 8, 16, 16}},      {'=', {0, 0, 31, 0, 31, 0, 0}},
      {'(', {2, 4, 8, 8, 8, 4, 2}},        {')', {8, 4, 2, 2, 2, 4, 8}},        {',', {0, 0, 0, 0, 12, 4, 8}},
      {'%', {24, 25, 2, 4, 8, 19, 3}},     {'\'', {4, 4, 8, 0, 0, 0, 0}},       {'_', {0, 0, 0, 0, 0, 0, 31}},
      {'|', {4, 4, 4, 4, 4, 4, 4}},        {'>', {8, 4, 2, 1, 2, 4, 8}},
  };
  char u = char(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& g : kGlyphs)
    if (g.c == u) return &g;
  return nullptr;  // space and unknown characters draw nothing
}

// Pixel width of `text` at `scale` (6 columns per character incl. spacing).
inline int labelWidth(std::string_view text, int scale) { return int(text.size()) * 6 * scale; }

// Draws `text` into an RGBA8 image (rows top-down) at (x, y) = top-left, on a dark
// box so it reads on any background.
inline void drawLabel(std::vector<uint8_t>& rgba, int width, int height, int x, int y, std::string_view text,
                      int scale = 2, uint8_t r = 255, uint8_t g = 255, uint8_t b = 255) {
  auto put = [&](int px, int py, uint8_t cr, uint8_t cg, uint8_t cb) {
    if (px < 0 || py < 0 || px >= width || py >= height) return;
    uint8_t* p = &rgba[(size_t(py) * size_t(width) + size_t(px)) * 4];
    p[0] = cr;
    p[1] = cg;
    p[2] = cb;
    p[3] = 255;
  };
  const int w = labelWidth(text, scale) + 2 * scale, h = 9 * scale;
  for (int py = y; py < y + h; ++py)
    for (int px = x; px < x + w; ++px) put(px, py, 0, 0, 0);
  for (size_t i = 0; i < text.size(); ++i) {
    const Glyph* gl = findGlyph(text[i]);
    if (!gl) continue;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (gl->rows[row] & (16 >> col))
          for (int sy = 0; sy < scale; ++sy)
            for (int sx = 0; sx < scale; ++sx)
              put(x + scale + (int(i) * 6 + col) * scale + sx, y + scale + row * scale + sy, r, g, b);
  }
}

}  // namespace glim::samples

// bitmap_font.hpp — a tiny 5×7 bitmap font for the text overlay (FPS, steps/s, messages), drawn
// for viper: digits, capitals and common punctuation; lower case is shown as capitals.
#pragma once

#include <array>
#include <cstdint>

namespace viper::viewer::detail {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

// Rows top to bottom, bit 4 = the leftmost column. Characters without a glyph give '?'.
std::array<std::uint8_t, kGlyphHeight> glyph(char c);

}  // namespace viper::viewer::detail

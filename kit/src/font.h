// A TrueType font through stb_truetype, with a cache of glyph textures per pixel size (kit-private).
#pragma once

#include "stb_headers.h"

#include <SDL.h>

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tumble::kit {

class Font {
  public:
    Font() = default;
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    /// Loads the font file; false (and a message in `error`) when it cannot.
    bool Load(const std::string& file, std::string& error);
    bool Loaded() const { return !data_.empty(); }

    /// Ascent above the baseline at pixel height `size`.
    float Ascent(float size) const;
    /// Advance width of the UTF-8 text.
    float Width(std::string_view text, float size) const;
    /// Draws the text with its baseline-left at (x, y) in screen pixels (y down), tinted.
    void Draw(SDL_Renderer* renderer, std::string_view text, float x, float y, float size, SDL_Color color);
    /// Frees the cached glyph textures (before the renderer goes).
    void Clear();

  private:
    struct Glyph {
        SDL_Texture* texture = nullptr;
        int width = 0, height = 0, xoff = 0, yoff = 0;
    };
    const Glyph& GetGlyph(SDL_Renderer* renderer, int codepoint, int size);

    std::vector<unsigned char> data_;
    stbtt_fontinfo info_{};
    std::map<std::pair<int, int>, Glyph> glyphs_;
};

/// Decodes the next UTF-8 code point of `text` from `i` (advancing i); invalid bytes read as '?'.
int NextCodepoint(std::string_view text, std::size_t& i);

} // namespace tumble::kit

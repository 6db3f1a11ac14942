// Text with stb_truetype (font.h).
#include "font.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace tumble::kit {

int NextCodepoint(std::string_view text, std::size_t& i) {
    const auto c = static_cast<unsigned char>(text[i++]);
    if (c < 0x80) return c;
    int extra = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) > text.size()) return '?';
    int cp = c & (0x3f >> extra);
    for (int k = 0; k < extra; ++k)
        cp = (cp << 6) | (static_cast<unsigned char>(text[i++]) & 0x3f);
    return cp;
}

Font::~Font() {
    Clear();
}

void Font::Clear() {
    for (auto& entry : glyphs_)
        if (entry.second.texture) SDL_DestroyTexture(entry.second.texture);
    glyphs_.clear();
}

bool Font::Load(const std::string& file, std::string& error) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = file + ": cannot read the font (install Debian's fonts-dejavu-core)";
        return false;
    }
    std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.empty() || !stbtt_InitFont(&info_, data.data(), stbtt_GetFontOffsetForIndex(data.data(), 0))) {
        error = file + ": not a TrueType font";
        return false;
    }
    data_ = std::move(data);
    // stbtt keeps a pointer into the buffer: re-init now that it has moved.
    stbtt_InitFont(&info_, data_.data(), stbtt_GetFontOffsetForIndex(data_.data(), 0));
    return true;
}

float Font::Ascent(float size) const {
    if (!Loaded()) return 0.0f;
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info_, &ascent, &descent, &gap);
    return static_cast<float>(ascent) * stbtt_ScaleForPixelHeight(&info_, size);
}

float Font::Width(std::string_view text, float size) const {
    if (!Loaded()) return 0.0f;
    const float scale = stbtt_ScaleForPixelHeight(&info_, size);
    float x = 0.0f;
    int previous = 0;
    for (std::size_t i = 0; i < text.size();) {
        const int cp = NextCodepoint(text, i);
        if (previous) x += scale * static_cast<float>(stbtt_GetCodepointKernAdvance(&info_, previous, cp));
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&info_, cp, &advance, &lsb);
        x += scale * static_cast<float>(advance);
        previous = cp;
    }
    return x;
}

const Font::Glyph& Font::GetGlyph(SDL_Renderer* renderer, int codepoint, int size) {
    auto key = std::make_pair(codepoint, size);
    auto it = glyphs_.find(key);
    if (it != glyphs_.end()) return it->second;
    Glyph glyph;
    const float scale = stbtt_ScaleForPixelHeight(&info_, static_cast<float>(size));
    unsigned char* bitmap =
        stbtt_GetCodepointBitmap(&info_, 0, scale, codepoint, &glyph.width, &glyph.height, &glyph.xoff, &glyph.yoff);
    if (bitmap && glyph.width > 0 && glyph.height > 0) {
        SDL_Surface* surface =
            SDL_CreateRGBSurfaceWithFormat(0, glyph.width, glyph.height, 32, SDL_PIXELFORMAT_ABGR8888);
        if (surface) {
            for (int y = 0; y < glyph.height; ++y) {
                auto* row = reinterpret_cast<std::uint8_t*>(surface->pixels) + y * surface->pitch;
                for (int x = 0; x < glyph.width; ++x) {
                    row[4 * x + 0] = row[4 * x + 1] = row[4 * x + 2] = 255;
                    row[4 * x + 3] = bitmap[y * glyph.width + x];
                }
            }
            glyph.texture = SDL_CreateTextureFromSurface(renderer, surface);
            if (glyph.texture) SDL_SetTextureBlendMode(glyph.texture, SDL_BLENDMODE_BLEND);
            SDL_FreeSurface(surface);
        }
    }
    if (bitmap) stbtt_FreeBitmap(bitmap, nullptr);
    return glyphs_.emplace(key, glyph).first->second;
}

void Font::Draw(SDL_Renderer* renderer, std::string_view text, float x, float y, float size, SDL_Color color) {
    if (!Loaded()) return;
    const int pixelSize = static_cast<int>(std::lround(size));
    const float scale = stbtt_ScaleForPixelHeight(&info_, static_cast<float>(pixelSize));
    int previous = 0;
    for (std::size_t i = 0; i < text.size();) {
        const int cp = NextCodepoint(text, i);
        if (previous) x += scale * static_cast<float>(stbtt_GetCodepointKernAdvance(&info_, previous, cp));
        const Glyph& g = GetGlyph(renderer, cp, pixelSize);
        if (g.texture) {
            SDL_SetTextureColorMod(g.texture, color.r, color.g, color.b);
            SDL_SetTextureAlphaMod(g.texture, color.a);
            // Whole-pixel placement keeps glyphs crisp (and pictures identical across machines).
            SDL_Rect dst{static_cast<int>(std::lround(x)) + g.xoff, static_cast<int>(std::lround(y)) + g.yoff, g.width,
                         g.height};
            SDL_RenderCopy(renderer, g.texture, nullptr, &dst);
        }
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&info_, cp, &advance, &lsb);
        x += scale * static_cast<float>(advance);
        previous = cp;
    }
}

} // namespace tumble::kit

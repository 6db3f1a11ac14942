// A game's settings.xml (the book's GameSettings.xml, read with tinyxml2): window title, screen size, the
// sprites it draws (each painted by code, see art.h) and the sounds it plays with their copies.
//
//   <settings>
//     <game name="Eight-Ball Pool End Game" width="1024" height="531"/>
//     <sprites> <sprite name="cueball" art="ball" size="50" color="#f4f1e6"/> ... </sprites>
//     <sounds> <sound name="ballclick" copies="4"/> ... </sounds>
//   </settings>
#pragma once

#include <string>
#include <vector>

namespace tumble::kit {

/// A sprite: its name in the game's code, and how the kit paints it.
struct SpriteSetting {
    std::string name;  ///< the name the game draws it by
    std::string art;   ///< the painter (art.h); defaults to `name`
    int width = 0;     ///< px; 0 = the painter's own size
    int height = 0;    ///< px; 0 = the painter's own size (or `width` when only that is given)
    std::string color; ///< "#rrggbb" tint the painter may use; "" = its own colour
    int line = 0;      ///< line in the settings file, for messages
};

/// A sound: its name (the games' names: cue, ballclick, thump, pocket, boing, ow, ...) and copies.
struct SoundSetting {
    std::string name;    ///< name the game plays it by
    std::string synth;   ///< the synthesiser voice (synth.h); defaults to `name`
    int copies = 1;      ///< how many may play at once (the book's "copies")
    float volume = 1.0f; ///< 0..1
    int line = 0;        ///< line in the settings file, for messages
};

/// The contents of a settings file.
struct GameSettings {
    std::string name = "Tumble"; ///< game name, the window title
    int width = 1024;            ///< Render World width, px
    int height = 768;            ///< Render World height, px
    std::vector<SpriteSetting> sprites;
    std::vector<SoundSetting> sounds;
};

/// Reads `file`. On failure returns false, leaves `settings` unchanged, and sets `error` to one line
/// "FILE:LINE: problem" (LINE omitted when the file cannot be read at all).
bool LoadSettings(const std::string& file, GameSettings& settings, std::string& error);

/// The same from text in memory; `file` only names it in messages.
bool ParseSettings(const std::string& text, const std::string& file, GameSettings& settings, std::string& error);

} // namespace tumble::kit

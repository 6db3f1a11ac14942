// The launcher's list: a card per program with its title, chapter and keys.
#include "launcher.h"

#include <algorithm>

namespace tumble::games {

void LauncherObjects::Draw(kit::RenderWorld& render) {
    const float w = static_cast<float>(render.Width()), h = static_cast<float>(render.Height());
    render.DrawTextTop("Tumble", {60.0f, 40.0f}, {56.0f, {255, 236, 170, 255}, kit::Align::Left, true, true});
    render.DrawTextTop("The programs of Introduction to Game Physics with Box2D (Ian Parberry)", {62.0f, 108.0f},
                       {20.0f, {210, 218, 240, 255}, kit::Align::Left, false, true});
    // Rows of 88 px while they fit above the status line; closer when the list grows.
    const float top = 160.0f;
    const float row = std::min(88.0f, (h - top - 56.0f) / static_cast<float>(std::max<std::size_t>(items_.size(), 1)));
    for (std::size_t i = 0; i < items_.size(); ++i) {
        const Item& item = items_[i];
        const bool built = !item.path.empty(), chosen = static_cast<int>(i) == selected_;
        const float y = top + row * static_cast<float>(i); // from the top
        if (chosen) render.FillRect({40.0f, h - y - row + 8.0f}, {w - 40.0f, h - y}, kit::Color{255, 255, 255, 38});
        const std::string icon = item.entry->program == "pool"         ? "icon-pool"
                                 : item.entry->program == "ballspring" ? "icon-ballspring"
                                                                       : "icon-later";
        render.DrawTop(icon, {90.0f, y + 0.5f * (row - 8.0f)}, 0.0f, 1.0f, 1.0f, built ? 1.0f : 0.5f);
        const kit::Color titleColour = built ? kit::Color{255, 255, 255, 255} : kit::Color{150, 156, 176, 255};
        render.DrawTextTop(std::to_string(i + 1) + ".  " + item.entry->title, {140.0f, y + 10.0f},
                           {26.0f, titleColour, kit::Align::Left, true, true});
        render.DrawTextTop(item.entry->chapter + (built ? "" : "  \u2014  coming later"), {w - 60.0f, y + 16.0f},
                           {17.0f, {200, 206, 226, 255}, kit::Align::Right, false, true});
        render.DrawTextTop(item.entry->keys, {142.0f, y + 46.0f},
                           {17.0f, built ? kit::Color{220, 226, 240, 255} : kit::Color{140, 146, 166, 255},
                            kit::Align::Left, false, true});
    }
    render.DrawText(status_, {0.5f * w, 30.0f}, {20.0f, {255, 236, 170, 255}, kit::Align::Center, false, true});
}

} // namespace tumble::games

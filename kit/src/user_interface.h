// Dear ImGui on the Render World's SDL_Renderer (kit-private, seen by the frame loop only): Debian's libimgui
// with its SDL2 platform backend in a window, its SDL_Renderer backend (built from the package's own source file)
// for drawing. In a headless run there is no window for the platform backend, so the scripted mouse is fed to
// ImGui directly and the frame time is the fixed tick: the interface is drawn by the same software renderer as
// the rest of the frame, and screenshots are byte-identical between runs.
#pragma once

#include <tumble/kit/mouse.h>

#include <SDL.h>

#include <string>

namespace tumble::kit {

class UserInterface {
  public:
    UserInterface() = default;
    ~UserInterface();
    UserInterface(const UserInterface&) = delete;
    UserInterface& operator=(const UserInterface&) = delete;

    /// Creates the ImGui context for the window (or, when `window` is null, for a headless run of w x h px) and
    /// the renderer backend on `renderer`. False with `error` when a backend refuses.
    bool Open(SDL_Window* window, SDL_Renderer* renderer, int w, int h, std::string& error);
    void Close();
    bool IsOpen() const { return open_; }

    /// Window: hands an SDL event to the platform backend.
    void ProcessEvent(const SDL_Event& event);
    /// Headless: applies a scripted event to ImGui's mouse state (read at the next BeginFrame).
    void ApplyScripted(const MouseEvent& event);

    /// ImGui::NewFrame, after the backends' NewFrame (window) or with the fixed tick (headless).
    void BeginFrame();
    /// ImGui::Render: the frame's draw lists are ready.
    void EndFrame();
    /// Draws the last frame's draw lists into the renderer.
    void Draw();

    /// True when the interface takes the mouse (the pointer over one of its windows, or a drag that began there).
    bool WantsMouse() const;
    /// True when the interface takes the keyboard (a text field has focus).
    bool WantsKeyboard() const;

  private:
    bool open_ = false;
    bool platform_ = false; // the SDL2 platform backend is in use (window runs)
    bool framed_ = false;   // a frame has been ended since BeginFrame: there is something to draw
    int width_ = 0;
    int height_ = 0;
};

} // namespace tumble::kit

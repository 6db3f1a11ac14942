// Dear ImGui on the Render World's renderer (user_interface.h).
#include "user_interface.h"

#include <imgui.h>
#include <imgui_impl_sdl.h>
#include <imgui_impl_sdlrenderer.h>

#include <filesystem>

namespace tumble::kit {

UserInterface::~UserInterface() {
    Close();
}

bool UserInterface::Open(SDL_Window* window, SDL_Renderer* renderer, int w, int h, std::string& error) {
    Close();
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini: every run starts from the same layout, and writes no file
    io.LogFilename = nullptr;
    io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
    width_ = w;
    height_ = h;
    io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;
    // The kit's own font, so that the interface reads like the rest of the frame; ImGui's built-in one otherwise.
    std::error_code ec;
    if (!std::filesystem::exists(TUMBLE_KIT_FONT, ec) || !io.Fonts->AddFontFromFileTTF(TUMBLE_KIT_FONT, 15.0f))
        io.Fonts->AddFontDefault();
    if (window) {
        if (!ImGui_ImplSDL2_InitForSDLRenderer(window)) {
            error = "Dear ImGui's SDL2 backend would not start";
            ImGui::DestroyContext();
            return false;
        }
        platform_ = true;
    }
    if (!ImGui_ImplSDLRenderer_Init(renderer)) {
        error = "Dear ImGui's SDL_Renderer backend would not start";
        if (platform_) ImGui_ImplSDL2_Shutdown();
        platform_ = false;
        ImGui::DestroyContext();
        return false;
    }
    open_ = true;
    return true;
}

void UserInterface::Close() {
    if (!open_) return;
    ImGui_ImplSDLRenderer_Shutdown();
    if (platform_) ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    open_ = false;
    platform_ = false;
    framed_ = false;
}

void UserInterface::ProcessEvent(const SDL_Event& event) {
    if (open_ && platform_) ImGui_ImplSDL2_ProcessEvent(&event);
}

void UserInterface::ApplyScripted(const MouseEvent& event) {
    if (!open_) return;
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(event.x, event.y);
    const int button = event.button == MouseButton::Left ? 0 : event.button == MouseButton::Right ? 1 : 2;
    if (event.action == MouseAction::Down) io.MouseDown[button] = true;
    if (event.action == MouseAction::Up) io.MouseDown[button] = false;
    if (event.action == MouseAction::Wheel) io.MouseWheel += static_cast<float>(event.wheel);
}

void UserInterface::BeginFrame() {
    if (!open_) return;
    ImGui_ImplSDLRenderer_NewFrame();
    if (platform_) {
        ImGui_ImplSDL2_NewFrame();
    } else {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
        io.DeltaTime = 1.0f / 60.0f; // the fixed tick: the same animation in every run
    }
    ImGui::NewFrame();
    framed_ = false;
}

void UserInterface::EndFrame() {
    if (!open_) return;
    ImGui::Render();
    framed_ = true;
}

void UserInterface::Draw() {
    if (!open_ || !framed_) return;
    ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
}

bool UserInterface::WantsMouse() const {
    return open_ && ImGui::GetIO().WantCaptureMouse;
}

bool UserInterface::WantsKeyboard() const {
    return open_ && ImGui::GetIO().WantCaptureKeyboard;
}

} // namespace tumble::kit

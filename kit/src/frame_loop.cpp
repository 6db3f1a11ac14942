// The frame loop and the headless runner (game.h): parse the command line, read settings, paint the
// sprites, synthesise the sounds, then run the game at a fixed 1/60 s tick.
#include "render_world_impl.h"
#include "user_interface.h"

#include <tumble/kit/art.h>
#include <tumble/kit/command_line.h>
#include <tumble/kit/game.h>
#include <tumble/kit/synth.h>

#include <SDL.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>

namespace tumble::kit {

namespace {

Key FromSdl(SDL_Keycode code) {
    switch (code) {
        case SDLK_LEFT:
            return Key::Left;
        case SDLK_RIGHT:
            return Key::Right;
        case SDLK_UP:
            return Key::Up;
        case SDLK_DOWN:
            return Key::Down;
        case SDLK_SPACE:
            return Key::Space;
        case SDLK_RETURN:
        case SDLK_KP_ENTER:
            return Key::Enter;
        case SDLK_BACKSPACE:
            return Key::Backspace;
        case SDLK_ESCAPE:
            return Key::Escape;
        default:
            break;
    }
    if (code >= SDLK_a && code <= SDLK_z) return static_cast<Key>('a' + (code - SDLK_a));
    if (code >= SDLK_0 && code <= SDLK_9) return static_cast<Key>('0' + (code - SDLK_0));
    return Key::None;
}

// A window's mouse event as the game sees it; false for events that are not the mouse's.
bool FromSdl(const SDL_Event& event, MouseEvent& out) {
    auto button = [](Uint8 b) {
        return b == SDL_BUTTON_RIGHT    ? MouseButton::Right
               : b == SDL_BUTTON_MIDDLE ? MouseButton::Middle
                                        : MouseButton::Left;
    };
    switch (event.type) {
        case SDL_MOUSEBUTTONDOWN:
        case SDL_MOUSEBUTTONUP:
            if (event.button.button != SDL_BUTTON_LEFT && event.button.button != SDL_BUTTON_RIGHT &&
                event.button.button != SDL_BUTTON_MIDDLE)
                return false;
            out.action = event.type == SDL_MOUSEBUTTONDOWN ? MouseAction::Down : MouseAction::Up;
            out.button = button(event.button.button);
            out.x = static_cast<float>(event.button.x);
            out.y = static_cast<float>(event.button.y);
            return true;
        case SDL_MOUSEMOTION:
            out.action = MouseAction::Move;
            out.x = static_cast<float>(event.motion.x);
            out.y = static_cast<float>(event.motion.y);
            return true;
        case SDL_MOUSEWHEEL: {
            if (event.wheel.y == 0) return false;
            out.action = MouseAction::Wheel;
            out.wheel = event.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -event.wheel.y : event.wheel.y;
            int x = 0, y = 0;
            SDL_GetMouseState(&x, &y);
            out.x = static_cast<float>(x);
            out.y = static_cast<float>(y);
            return true;
        }
        default:
            return false;
    }
}

int Fail(const std::string& program, const std::string& message) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), message.c_str());
    return 2;
}

// Audio through SDL's queue: each tick's mix is queued as it is made, with the queue kept short.
class AudioOut {
  public:
    bool Open() {
        if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) return false;
        SDL_AudioSpec want{};
        want.freq = SoundManager::sampleRate;
        want.format = AUDIO_S16SYS;
        want.channels = 1;
        want.samples = 512;
        device_ = SDL_OpenAudioDevice(nullptr, 0, &want, nullptr, 0);
        if (device_ == 0) return false;
        SDL_PauseAudioDevice(device_, 0);
        return true;
    }
    void Queue(const std::int16_t* samples, int count) {
        if (device_ == 0) return;
        // More than ~100 ms queued means the loop fell behind: drop rather than lag.
        if (SDL_GetQueuedAudioSize(device_) > SoundManager::sampleRate / 10 * 2) return;
        SDL_QueueAudio(device_, samples, static_cast<Uint32>(count) * 2u);
    }
    void Close() {
        if (device_) SDL_CloseAudioDevice(device_);
        device_ = 0;
    }
    ~AudioOut() { Close(); }

  private:
    SDL_AudioDeviceID device_ = 0;
};

} // namespace

std::string ExecutableDirectory() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : exe.parent_path().string();
}

std::string FindSettingsFile(const std::string& program, const std::string& fallback) {
    const std::filesystem::path beside = std::filesystem::path(ExecutableDirectory()) / "settings" / (program + ".xml");
    std::error_code ec;
    if (std::filesystem::exists(beside, ec)) return beside.string();
    return fallback;
}

int RunGame(int argc, const char* const* argv, const GameInfo& info) {
    const std::string& program = info.program;
    RunOptions run;
    std::string error;
    if (!ParseCommandLine(argc, argv, run, error)) return Fail(program, error);
    Options options(info.options);
    if (run.help) {
        std::printf("%s%s", Usage(program).c_str(), options.Help().c_str());
        return 0;
    }
    if (!options.Apply(run.sets, error)) return Fail(program, error);

    GameSettings settings;
    const std::string settingsFile =
        run.settingsFile.empty() ? FindSettingsFile(program, info.settingsFile) : run.settingsFile;
    if (!LoadSettings(settingsFile, settings, error)) return Fail(program, error);

    // Every sprite and sound is checked before anything opens, so that bad settings fail fast. Sprites are
    // painted when the first frame is drawn (headless runs without screenshots never paint).
    struct Picture {
        std::string name, painter;
        ArtRequest request;
    };
    std::vector<Picture> pictures;
    for (const SpriteSetting& sprite : settings.sprites) {
        ArtRequest request;
        request.width = sprite.width;
        request.height = sprite.height;
        if (!sprite.color.empty()) {
            if (!ParseColor(sprite.color, request.color))
                return Fail(program, settingsFile + ":" + std::to_string(sprite.line) + ": sprite '" + sprite.name +
                                         "' has colour '" + sprite.color + "' (want #rrggbb)");
            request.hasColor = true;
        }
        if (!HasPainter(sprite.art))
            return Fail(program, settingsFile + ":" + std::to_string(sprite.line) + ": sprite '" + sprite.name +
                                     "' has no painter '" + sprite.art + "'");
        pictures.push_back({sprite.name, sprite.art, request});
    }
    SoundManager sound;
    for (const SoundSetting& s : settings.sounds) {
        std::vector<float> samples;
        if (!Synthesize(s.synth, samples))
            return Fail(program, settingsFile + ":" + std::to_string(s.line) + ": sound '" + s.name +
                                     "' has no synthesiser voice '" + s.synth + "'");
        sound.Load(s.name, std::move(samples), s.copies, s.volume);
    }

    // A window, unless told otherwise or there is no display to put one on.
    bool headless = run.headless;
    RenderWorld render;
    RenderWorld::Impl& rw = render.GetImpl();
    if (!headless) {
        // SDL falls back to its offscreen or dummy driver when there is no display: that is no window either.
        // With no X11 or Wayland display named (and no driver chosen), do not even ask SDL to probe.
        const bool named = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY") || std::getenv("SDL_VIDEODRIVER");
        if (!named) error = "DISPLAY and WAYLAND_DISPLAY are not set";
        const bool video = named && SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS) == 0;
        const char* driver = video ? SDL_GetCurrentVideoDriver() : nullptr;
        const bool invisible = driver && (std::strcmp(driver, "offscreen") == 0 || std::strcmp(driver, "dummy") == 0);
        if (invisible) error = std::string("SDL's video driver is '") + driver + "'";
        if (!video || invisible || !rw.Create(settings.name, settings.width, settings.height, false, error)) {
            const std::string why = error.empty() ? SDL_GetError() : error;
            const int ticks = run.ticks >= 0 ? run.ticks : info.defaultHeadlessTicks;
            if (!info.headlessNote.empty())
                std::fprintf(stderr, "%s: no display (%s); %s\n", program.c_str(), why.c_str(),
                             info.headlessNote.c_str());
            else
                std::fprintf(stderr, "%s: no display (%s); running headless (%d ticks)%s\n", program.c_str(),
                             why.c_str(), ticks,
                             run.screenshots.empty() ? "; use --screenshot TICK:FILE to see frames" : "");
            SDL_QuitSubSystem(SDL_INIT_VIDEO);
            headless = true;
            if (run.keys.Events().empty() && !info.demoKeys.empty()) run.keys.Parse(info.demoKeys, error);
        }
    }
    if (headless && !rw.Create(settings.name, settings.width, settings.height, true, error))
        return Fail(program, error);
    if (run.mouse.MaxX() >= settings.width || run.mouse.MaxY() >= settings.height)
        return Fail(program, "--mouse: the script goes to (" + std::to_string(run.mouse.MaxX()) + ", " +
                                 std::to_string(run.mouse.MaxY()) + "), outside the " + std::to_string(settings.width) +
                                 " x " + std::to_string(settings.height) + " window");
    UserInterface ui;
    if (info.userInterface &&
        !ui.Open(headless ? nullptr : rw.window, rw.renderer, settings.width, settings.height, error))
        return Fail(program, error);
    bool painted = false;
    auto paintSprites = [&]() {
        if (painted) return;
        painted = true;
        for (const Picture& picture : pictures) {
            Canvas canvas;
            Paint(picture.painter, picture.request, canvas);
            render.AddSprite(picture.name, canvas);
        }
    };
    if (!headless) paintSprites();

    AudioOut audio;
    if (!headless) {
        if (audio.Open())
            sound.SetSink([&audio](const std::int16_t* s, int n) { audio.Queue(s, n); });
        else
            std::fprintf(stderr, "%s: no audio device (%s); playing silently\n", program.c_str(), SDL_GetError());
    }

    Timer timer;
    Random random(run.seed);
    bool quit = false;
    Context context{settings,
                    options,
                    sound,
                    timer,
                    random,
                    run.seed,
                    headless,
                    [&quit] { quit = true; },
                    [&rw](bool show) {
                        if (rw.window) show ? SDL_ShowWindow(rw.window) : SDL_HideWindow(rw.window);
                    }};
    std::unique_ptr<Game> game = info.create(context);
    if (!game) return Fail(program, "the game could not start");

    const int ticks = run.ticks >= 0 ? run.ticks : (headless ? info.defaultHeadlessTicks : -1);
    for (const ScreenshotRequest& shot : run.screenshots)
        if (ticks >= 0 && shot.tick >= ticks)
            return Fail(program, "--screenshot tick " + std::to_string(shot.tick) + " is not before --ticks " +
                                     std::to_string(ticks));

    int tick = 0;
    std::deque<Key> pressed;            // keys from the keyboard, delivered at the next tick
    std::deque<MouseEvent> mouseEvents; // the window's mouse, delivered at the next tick
    int exitCode = 0;
    auto runTick = [&]() {
        sound.BeginFrame();
        std::vector<Key> keys = run.keys.PressesAt(tick);
        keys.insert(keys.end(), pressed.begin(), pressed.end());
        pressed.clear();
        std::vector<MouseEvent> mouse = run.mouse.EventsAt(tick);
        bool mouseToGame = true;
        if (headless && ui.IsOpen()) {
            // No displayed frames headless: the interface runs once a tick, seeing the tick's scripted mouse, and
            // takes the events that land on it.
            for (const MouseEvent& event : mouse)
                ui.ApplyScripted(event);
            ui.BeginFrame();
            mouseToGame = !ui.WantsMouse();
            game->Interface();
            ui.EndFrame();
        }
        if (!mouseToGame) mouse.clear();
        mouse.insert(mouse.end(), mouseEvents.begin(), mouseEvents.end());
        mouseEvents.clear();
        for (Key key : keys) {
            game->KeyPressed(key);
            if (key == Key::Escape) quit = true;
        }
        for (const MouseEvent& event : mouse)
            game->MouseChanged(event);
        game->Update();
        timer.Tick();
        for (const ScreenshotRequest& shot : run.screenshots)
            if (shot.tick == tick) {
                paintSprites();
                rw.BeginFrame();
                game->Draw(render);
                ui.Draw();
                std::string why;
                if (!render.SaveScreenshot(shot.file, why)) {
                    std::fprintf(stderr, "%s: %s\n", program.c_str(), why.c_str());
                    exitCode = 2;
                }
            }
        ++tick;
    };

    if (headless) {
        while (tick < ticks && !quit)
            runTick();
    } else {
        const Uint64 frequency = SDL_GetPerformanceFrequency();
        Uint64 last = SDL_GetPerformanceCounter();
        double owed = 0.0; // seconds of simulation owed to the wall clock
        while (!quit && (ticks < 0 || tick < ticks)) {
            SDL_Event event;
            while (SDL_PollEvent(&event)) {
                ui.ProcessEvent(event);
                if (event.type == SDL_QUIT) quit = true;
                if (event.type == SDL_KEYDOWN && !ui.WantsKeyboard()) { // repeats included: the book's auto-repeat
                    const Key key = FromSdl(event.key.keysym.sym);
                    if (key != Key::None) pressed.push_back(key);
                }
                MouseEvent mouseEvent;
                if (FromSdl(event, mouseEvent) && !ui.WantsMouse()) mouseEvents.push_back(mouseEvent);
            }
            const Uint64 now = SDL_GetPerformanceCounter();
            owed += static_cast<double>(now - last) / static_cast<double>(frequency);
            last = now;
            if (owed > 0.25) owed = 0.25; // after a stall, catch up a little, not all of it
            while (owed >= 1.0 / 60.0 && !quit && (ticks < 0 || tick < ticks)) {
                runTick();
                owed -= 1.0 / 60.0;
            }
            if (ui.IsOpen()) {
                ui.BeginFrame();
                game->Interface();
                ui.EndFrame();
            }
            rw.BeginFrame();
            game->Draw(render);
            ui.Draw();
            rw.Present();
            SDL_Delay(1); // vsync paces the loop; this keeps it polite without vsync
        }
    }

    if (!run.summaryFile.empty()) {
        Json summary = Json::Object();
        summary.Set("game", program);
        summary.Set("ticks", tick);
        summary.Set("state", game->State());
        Json sounds = Json::Object();
        for (const auto& [name, count] : sound.PlayCounts())
            sounds.Set(name, count);
        summary.Set("sounds", std::move(sounds));
        summary.Set("seed", static_cast<double>(run.seed));
        game->Summary(summary);
        const std::string text = summary.Dump();
        if (run.summaryFile == "-") {
            std::fputs(text.c_str(), stdout);
        } else {
            std::ofstream out(run.summaryFile);
            out << text;
            if (!out) exitCode = Fail(program, run.summaryFile + ": cannot write the summary");
        }
    }
    game.reset();
    ui.Close();
    sound.SetSink(nullptr);
    audio.Close();
    rw.Destroy();
    SDL_Quit();
    return exitCode;
}

} // namespace tumble::kit

// The testbed as a kit game: the chosen sample stepped once a tick (unless paused), the mouse dragging bodies
// (left button), panning (right button) and zooming (wheel), keys for pause, single step, restart and the draw
// toggles, the debug draw through the camera, and the Dear ImGui panels: the sample picker, the settings, the
// draw toggles, the sample's own controls, and the profile overlay.
#pragma once

#include "camera.h"
#include "profile_stats.h"
#include "sample.h"
#include "step_settings.h"

#include <tumble/kit/game.h>

#include <memory>
#include <optional>
#include <string>

namespace tumble::testbed {

class SampleDraw;

/// What the debug draw shows (keys 1-9 and 0 toggle them in this order).
struct DrawToggles {
    bool shapes = true;         ///< 1
    bool joints = true;         ///< 2
    bool aabbs = false;         ///< 3: the fat AABBs of the broad-phase
    bool centres = false;       ///< 4: centres of mass (body frames)
    bool contactPoints = false; ///< 5
    bool normals = false;       ///< 6: contact normals
    bool impulses = false;      ///< 7: normal impulses at the contact points
    bool tree = false;          ///< 8: the broad-phase's dynamic tree (internal nodes by height)
    bool profile = false;       ///< 9: the profile overlay (wall-clock times: pictures with it differ run to run)
    bool panels = true;         ///< 0: the sample picker and the settings panel
};

class TestbedGame : public kit::Game {
  public:
    /// Starts sample `sampleIndex` of Samples(), with the settings the options give.
    TestbedGame(kit::Context& context, int sampleIndex);

    void KeyPressed(kit::Key key) override;
    void MouseChanged(const kit::MouseEvent& event) override;
    void Update() override;
    void Draw(kit::RenderWorld& render) override;
    void Interface() override;
    std::string State() const override { return m_paused ? "paused" : "running"; }
    void Summary(kit::Json& summary) const override;

    Sample& CurrentSample() { return *m_sample; }
    int SampleIndex() const { return m_sampleIndex; }
    bool Paused() const { return m_paused; }
    const Camera& GetCamera() const { return m_camera; }
    const ProfileStats& Stats() const { return m_stats; }
    StepSettings& Settings() { return m_settings; }
    DrawToggles& Toggles() { return m_toggles; }

    /// Builds sample `index` afresh (the picker, N and B); the camera goes to the sample's home.
    void Select(int index);
    /// Builds the current sample afresh, keeping the camera (R).
    void Restart();

  private:
    void DrawTree(SampleDraw& draw);
    void DrawImpulses(SampleDraw& draw);
    void DrawStatus(kit::RenderWorld& render);
    // The panels (testbed_interface.cpp).
    void SamplePicker();
    void ControlsPanel();
    void ProfileOverlay();

    kit::Context& m_context;
    std::unique_ptr<Sample> m_sample;
    int m_sampleIndex = 0;
    SampleContext m_sampleContext;
    StepSettings m_settings;
    DrawToggles m_toggles;
    Camera m_camera;
    ProfileStats m_stats;
    bool m_paused = false;
    bool m_singleStep = false;
    bool m_panning = false;
    float m_panX = 0.0f, m_panY = 0.0f; // window px where the last pan move was
    std::optional<int> m_pendingSelect; // a choice made in the panel or by key, applied before the next step
    bool m_pendingRestart = false;
};

} // namespace tumble::testbed

// The testbed's Dear ImGui panels (testbed_game.h): the sample picker on the left, the controls on the right
// (run, settings, draw toggles, the sample's own controls) and the profile overlay at the top.
#include "sample_registry.h"
#include "testbed_game.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace tumble::testbed {

namespace {

constexpr float panelWidth = 228.0f;
constexpr float margin = 8.0f;
constexpr ImGuiWindowFlags panelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;

} // namespace

void TestbedGame::Interface() {
    if (m_toggles.panels) {
        SamplePicker();
        ControlsPanel();
    }
    if (m_toggles.profile) ProfileOverlay();
}

void TestbedGame::SamplePicker() {
    ImGui::SetNextWindowPos(ImVec2(margin, margin));
    ImGui::SetNextWindowSize(ImVec2(panelWidth, m_camera.height - 2.0f * margin));
    ImGui::Begin("Samples", nullptr, panelFlags);
    const std::vector<SampleEntry>& samples = Samples();
    const std::string& current = samples[static_cast<std::size_t>(m_sampleIndex)].category;
    for (std::size_t i = 0; i < samples.size();) {
        const std::string& category = samples[i].category;
        std::size_t end = i;
        while (end < samples.size() && samples[end].category == category)
            ++end;
        // The current sample's category starts open, so that what runs is in view.
        ImGui::SetNextItemOpen(category == current, ImGuiCond_Appearing);
        if (ImGui::TreeNode(category.c_str())) {
            for (std::size_t k = i; k < end; ++k)
                if (ImGui::Selectable(samples[k].name.c_str(), static_cast<int>(k) == m_sampleIndex))
                    m_pendingSelect = static_cast<int>(k);
            ImGui::TreePop();
        }
        i = end;
    }
    ImGui::End();
}

void TestbedGame::ControlsPanel() {
    ImGui::SetNextWindowPos(ImVec2(m_camera.width - panelWidth - margin, margin));
    ImGui::SetNextWindowSize(ImVec2(panelWidth, m_camera.height - 2.0f * margin));
    ImGui::Begin("Controls", nullptr, panelFlags);
    ImGui::PushItemWidth(100.0f);
    if (ImGui::Button(m_paused ? "Run (P)" : "Pause (P)", ImVec2(100.0f, 0.0f))) m_paused = !m_paused;
    ImGui::SameLine();
    if (ImGui::Button("Step (O)", ImVec2(100.0f, 0.0f))) {
        m_paused = true;
        m_singleStep = true;
    }
    if (ImGui::Button("Restart (R)", ImVec2(100.0f, 0.0f))) m_pendingRestart = true;
    ImGui::SameLine();
    if (ImGui::Button("Home (H)", ImVec2(100.0f, 0.0f))) {
        m_camera.centre = m_sample->HomeCamera().centre;
        m_camera.zoom = m_sample->HomeCamera().zoom;
    }
    // The sample's own controls first: they are what a sample is about.
    if (ImGui::CollapsingHeader("Sample", ImGuiTreeNodeFlags_DefaultOpen)) m_sample->UpdateInterface();
    if (ImGui::CollapsingHeader("Settings", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::SliderFloat("Hertz", &m_settings.hertz, 5.0f, 240.0f, "%.0f");
        ImGui::SliderInt("Substeps", &m_settings.subSteps, 1, 16);
        ImGui::SliderFloat("Contact Hz", &m_settings.contactHertz, 1.0f, 120.0f, "%.0f");
        ImGui::SliderFloat("Contact damp.", &m_settings.contactDamping, 0.0f, 20.0f, "%.1f");
        ImGui::SliderFloat("Push speed", &m_settings.pushSpeed, 0.1f, 10.0f, "%.1f m/s");
        ImGui::SliderFloat("Joint Hz", &m_settings.jointHertz, 1.0f, 120.0f, "%.0f");
        ImGui::SliderFloat("Joint damp.", &m_settings.jointDamping, 0.0f, 10.0f, "%.1f");
        ImGui::Checkbox("Sleep", &m_settings.sleep);
        ImGui::Checkbox("Warm starting", &m_settings.warmStarting);
        ImGui::Checkbox("Continuous", &m_settings.continuous);
        bool full = m_sampleContext.fullSize;
        if (ImGui::Checkbox("Full-size benchmarks", &full)) {
            m_sampleContext.fullSize = full;
            m_pendingRestart = true;
        }
    }
    if (ImGui::CollapsingHeader("Draw (keys 1-9, 0)", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Checkbox("Shapes", &m_toggles.shapes);
        ImGui::Checkbox("Joints", &m_toggles.joints);
        ImGui::Checkbox("AABBs", &m_toggles.aabbs);
        ImGui::Checkbox("Centres of mass", &m_toggles.centres);
        ImGui::Checkbox("Contact points", &m_toggles.contactPoints);
        ImGui::Checkbox("Contact normals", &m_toggles.normals);
        ImGui::Checkbox("Contact impulses", &m_toggles.impulses);
        ImGui::Checkbox("Broad-phase tree", &m_toggles.tree);
        ImGui::Checkbox("Profile", &m_toggles.profile);
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

void TestbedGame::ProfileOverlay() {
    const float left = m_toggles.panels ? panelWidth + 2.0f * margin : margin;
    ImGui::SetNextWindowPos(ImVec2(left, 96.0f), ImGuiCond_Appearing); // under the status lines
    ImGui::SetNextWindowSize(ImVec2(420.0f, 0.0f), ImGuiCond_Appearing);
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("Profile (ms)", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    const World& world = m_sample->GetWorld();
    int awake = 0;
    for (const Body* b = world.GetBodyList(); b; b = b->GetNext())
        awake += b->GetType() != staticBody && b->IsAwake();
    ImGui::Text("bodies %d (awake %d)  contacts %d  joints %d  proxies %d", world.GetBodyCount(), awake,
                world.GetContactCount(), world.GetJointCount(), world.GetProxyCount());
    ImGui::Text("tree height %d  balance %d  quality %.2f", world.GetTreeHeight(), world.GetTreeBalance(),
                static_cast<double>(world.GetTreeQuality()));
    const Profile& last = m_stats.Last();
    const Profile average = m_stats.Average();
    const Profile& max = m_stats.Max();
    if (ImGui::BeginTable("phases", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("phase", ImGuiTableColumnFlags_WidthFixed, 170.0f);
        ImGui::TableSetupColumn("last");
        ImGui::TableSetupColumn("average");
        ImGui::TableSetupColumn("max");
        ImGui::TableHeadersRow();
        for (const ProfileStats::Phase& phase : ProfileStats::Phases()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(phase.name);
            ImGui::TableNextColumn();
            ImGui::Text("%6.3f", static_cast<double>(last.*phase.field));
            ImGui::TableNextColumn();
            ImGui::Text("%6.3f", static_cast<double>(average.*phase.field));
            ImGui::TableNextColumn();
            ImGui::Text("%6.3f", static_cast<double>(max.*phase.field));
        }
        ImGui::EndTable();
    }
    // The graph: the whole step, and its two big parts, over the last steps on one scale: that of the steps shown
    // (the all-time maximum is usually the first step, which allocates, and would flatten the rest).
    float shown = 0.0f;
    for (float ms : m_stats.StepHistory())
        shown = std::max(shown, ms);
    const float top = std::max(0.01f, 1.25f * shown);
    auto plot = [top](const char* label, const std::vector<float>& history) {
        if (history.empty()) return;
        ImGui::PlotLines(label, history.data(), static_cast<int>(history.size()), 0, nullptr, 0.0f, top,
                         ImVec2(320.0f, 44.0f));
    };
    plot("step", m_stats.StepHistory());
    plot("collide", m_stats.CollideHistory());
    plot("solve", m_stats.SolveHistory());
    ImGui::Text("%d steps; scale 0 .. %.2f ms", m_stats.Count(), static_cast<double>(top));
    ImGui::End();
}

} // namespace tumble::testbed

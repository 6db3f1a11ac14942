// The testbed's input, stepping, drawing and summary (testbed_game.h); the panels are in testbed_interface.cpp.
#include "testbed_game.h"

#include "sample_draw.h"
#include "sample_registry.h"

#include <tumble/kit/options.h>

#include <cmath>
#include <cstdio>

namespace tumble::testbed {

namespace {

bool IsFinite(const Body& body) {
    const Vec2 p = body.GetPosition(), v = body.GetLinearVelocity();
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(body.GetAngle()) && std::isfinite(v.x) &&
           std::isfinite(v.y) && std::isfinite(body.GetAngularVelocity());
}

} // namespace

TestbedGame::TestbedGame(kit::Context& context, int sampleIndex) : m_context(context) {
    const kit::Options& o = context.options;
    m_settings.hertz = o.GetFloat("hertz");
    m_settings.subSteps = o.GetInt("substeps");
    m_settings.sleep = o.GetBool("sleep");
    m_settings.warmStarting = o.GetBool("warm_starting");
    m_settings.continuous = o.GetBool("continuous");
    m_sampleContext.fullSize = o.GetBool("full_size");
    m_toggles.panels = o.GetBool("panels");
    m_paused = o.GetBool("paused");
    m_camera.width = static_cast<float>(context.settings.width);
    m_camera.height = static_cast<float>(context.settings.height);
    Select(sampleIndex);
}

void TestbedGame::Select(int index) {
    const std::vector<SampleEntry>& samples = Samples();
    if (samples.empty()) return;
    const int n = static_cast<int>(samples.size());
    m_sampleIndex = ((index % n) + n) % n;
    m_sample.reset(); // the old world goes before the new one is built
    m_sample = samples[static_cast<std::size_t>(m_sampleIndex)].create(m_sampleContext);
    const Camera home = m_sample->HomeCamera();
    m_camera.centre = home.centre;
    m_camera.zoom = home.zoom;
    m_stats.Reset();
    m_panning = false;
}

void TestbedGame::Restart() {
    const Camera keep = m_camera;
    Select(m_sampleIndex);
    m_camera = keep;
}

void TestbedGame::StepOnce() {
    // One step, then stay paused (Box2D testbed's single step).
    m_paused = true;
    m_singleStep = true;
}

void TestbedGame::GoHome() {
    m_camera.centre = m_sample->HomeCamera().centre;
    m_camera.zoom = m_sample->HomeCamera().zoom;
}

void TestbedGame::SetFullSize(bool fullSize) {
    if (fullSize == m_sampleContext.fullSize) return;
    m_sampleContext.fullSize = fullSize;
    m_pendingRestart = true;
}

bool TestbedGame::SetSetting(std::string_view name, double value) {
    const PanelSetting* setting = FindPanelSetting(name);
    return setting && setting->Set(m_settings, value);
}

bool TestbedGame::SetToggle(std::string_view name, bool on) {
    const DrawToggle* toggle = FindDrawToggle(name);
    if (!toggle) return false;
    m_toggles.*toggle->field = on;
    return true;
}

void TestbedGame::KeyPressed(kit::Key key) {
    using kit::Key;
    const float pan = 40.0f / m_camera.zoom; // 40 px, whatever the zoom
    switch (key) {
        case Key::P:
            m_paused = !m_paused;
            return;
        case Key::O:
            StepOnce();
            return;
        case Key::R:
            RequestRestart();
            return;
        case Key::N:
            RequestSelect(m_sampleIndex + 1);
            return;
        case Key::B:
            RequestSelect(m_sampleIndex - 1);
            return;
        case Key::Z:
            m_camera.ZoomAt(0.5f * m_camera.width, 0.5f * m_camera.height, 1.25f);
            return;
        case Key::X:
            m_camera.ZoomAt(0.5f * m_camera.width, 0.5f * m_camera.height, 0.8f);
            return;
        case Key::H:
            GoHome();
            return;
        case Key::Left:
            m_camera.centre.x -= pan;
            return;
        case Key::Right:
            m_camera.centre.x += pan;
            return;
        case Key::Up:
            m_camera.centre.y += pan;
            return;
        case Key::Down:
            m_camera.centre.y -= pan;
            return;
        default:
            break;
    }
    for (const DrawToggle& toggle : DrawToggleList())
        if (key == toggle.key) {
            m_toggles.*toggle.field = !(m_toggles.*toggle.field);
            return;
        }
    m_sample->Keyboard(key);
}

void TestbedGame::MouseChanged(const kit::MouseEvent& event) {
    using kit::MouseAction;
    using kit::MouseButton;
    const Vec2 p = m_camera.FromWindow(event.x, event.y);
    switch (event.action) {
        case MouseAction::Down:
            if (event.button == MouseButton::Left) m_sample->MouseDown(p);
            if (event.button == MouseButton::Right) {
                m_panning = true;
                m_panX = event.x;
                m_panY = event.y;
            }
            break;
        case MouseAction::Up:
            if (event.button == MouseButton::Left) m_sample->MouseUp();
            if (event.button == MouseButton::Right) m_panning = false;
            break;
        case MouseAction::Move:
            if (m_panning) {
                // The world point under the cursor stays under it: the view moves against the drag.
                m_camera.centre.x -= (event.x - m_panX) / m_camera.zoom;
                m_camera.centre.y += (event.y - m_panY) / m_camera.zoom;
                m_panX = event.x;
                m_panY = event.y;
            }
            m_sample->MouseMove(m_camera.FromWindow(event.x, event.y));
            break;
        case MouseAction::Wheel:
            m_camera.ZoomAt(event.x, event.y, std::pow(1.1f, static_cast<float>(event.wheel)));
            break;
    }
}

void TestbedGame::Update() {
    if (m_pendingSelect) {
        Select(*m_pendingSelect);
        m_pendingSelect.reset();
    }
    if (m_pendingRestart) {
        Restart();
        m_pendingRestart = false;
    }
    if (m_paused && !m_singleStep) return;
    m_singleStep = false;
    m_sample->Step(m_settings);
    m_stats.Add(m_sample->GetWorld().GetProfile());
    if (const Body* followed = m_sample->FollowedBody()) m_camera.centre.x = followed->GetPosition().x;
}

void TestbedGame::Draw(kit::RenderWorld& render) {
    // The frame was cleared before Draw with the kit's colour; the testbed's own is laid over the whole window.
    render.SetBackground("");
    render.FillRect({0.0f, 0.0f}, {m_camera.width, m_camera.height}, {22, 24, 30, 255});
    SampleDraw draw(render, m_camera);
    std::uint32_t flags = 0;
    if (m_toggles.shapes) flags |= tumble::Draw::e_shapeBit;
    if (m_toggles.joints) flags |= tumble::Draw::e_jointBit;
    if (m_toggles.aabbs) flags |= tumble::Draw::e_aabbBit;
    if (m_toggles.centres) flags |= tumble::Draw::e_centerOfMassBit;
    if (m_toggles.contactPoints) flags |= tumble::Draw::e_contactPointBit;
    if (m_toggles.normals) flags |= tumble::Draw::e_contactNormalBit;
    draw.SetFlags(flags);
    World& world = m_sample->GetWorld();
    world.SetDebugDraw(&draw);
    world.DebugDraw();
    world.SetDebugDraw(nullptr);
    if (m_toggles.tree) DrawTree(draw);
    if (m_toggles.impulses) DrawImpulses(draw);
    if (const MouseJoint* joint = m_sample->GetMouseJoint()) {
        // The drag: the grabbed point, the target and the line between them.
        const Color green(0.0f, 1.0f, 0.0f), cyan(0.3f, 0.9f, 0.9f);
        draw.DrawPoint(joint->GetAnchorB(), 6.0f, green);
        draw.DrawPoint(joint->GetTarget(), 6.0f, green);
        draw.DrawSegment(joint->GetAnchorB(), joint->GetTarget(), cyan);
    }
    m_sample->DrawExtras(draw);
    DrawStatus(render);
}

void TestbedGame::DrawTree(SampleDraw& draw) {
    // Both broad-phase trees: the moving bodies' and the static bodies'.
    const BroadPhase& broadPhase = m_sample->GetWorld().GetContactManager().m_broadPhase;
    for (const ProxyTree kind : {ProxyTree::moving, ProxyTree::fixed}) {
        const DynamicTree& tree = broadPhase.GetTree(kind);
        const int32_t root = tree.GetRoot();
        if (root == nullNode) continue;
        const int height = std::max(1, static_cast<int>(tree.GetNode(root).height));
        // Internal nodes only (the leaves are the fat AABBs of toggle 3), from blue at the bottom to red at the root.
        std::vector<int32_t> stack{root};
        while (!stack.empty()) {
            const int32_t id = stack.back();
            stack.pop_back();
            const TreeNode& node = tree.GetNode(id);
            if (node.IsLeaf()) continue;
            const float t = static_cast<float>(node.height) / static_cast<float>(height);
            draw.DrawAABB(node.aabb, Color(0.2f + 0.8f * t, 0.4f, 1.0f - 0.8f * t, 0.8f));
            stack.push_back(node.child1);
            stack.push_back(node.child2);
        }
    }
}

void TestbedGame::DrawImpulses(SampleDraw& draw) {
    // The normal impulse at each point, as a line along the normal: 0.1 m per N s, as Box2D's testbed scales it.
    const Color yellow(0.9f, 0.9f, 0.3f);
    for (const Contact* c = m_sample->GetWorld().GetContactList(); c; c = c->GetNext()) {
        if (!c->IsTouching()) continue;
        WorldManifold wm;
        c->GetWorldManifold(&wm);
        const Manifold* m = c->GetManifold();
        for (int32_t i = 0; i < m->pointCount; ++i) {
            const Vec2 p = wm.points[i];
            draw.DrawSegment(p, p + 0.1f * m->points[i].normalImpulse * wm.normal, yellow);
        }
    }
}

void TestbedGame::DrawStatus(kit::RenderWorld& render) {
    const WorldFigures figures = CountWorld(m_sample->GetWorld());
    kit::TextStyle title;
    title.size = 18.0f;
    title.bold = true;
    kit::TextStyle line;
    line.size = 14.0f;
    line.color = {210, 214, 222, 255};
    const float x = m_toggles.panels && !m_panelsBesideWindow ? 244.0f : 12.0f;
    float y = 36.0f; // the top of the scene, between the panels
    const SampleEntry& entry = Samples()[static_cast<std::size_t>(m_sampleIndex)];
    std::string heading = entry.FullName();
    if (m_paused) heading += "   (paused: O steps, P runs)";
    render.DrawTextTop(heading, {x, 10.0f}, title);
    for (const std::string& text : m_sample->TextLines()) {
        render.DrawTextTop(text, {x, y}, line);
        y += 18.0f;
    }
    char counts[160];
    std::snprintf(counts, sizeof counts, "bodies %d   awake %d   contacts %d (touching %d)   joints %d   step %d",
                  figures.bodies, figures.awake, figures.contacts, figures.touching, figures.joints,
                  m_sample->StepCount());
    render.DrawTextTop(counts, {x, y}, line);
}

void TestbedGame::Summary(kit::Json& summary) const {
    const Sample& sample = *m_sample;
    const World& world = sample.GetWorld();
    const WorldFigures figures = CountWorld(world);
    int nonFinite = 0, lost = 0;
    const AABB& bounds = sample.Bounds();
    for (const Body* b = world.GetBodyList(); b; b = b->GetNext()) {
        if (b->GetType() == staticBody) continue;
        if (!IsFinite(*b)) {
            ++nonFinite;
            continue;
        }
        const Vec2 p = b->GetPosition();
        lost += p.x < bounds.lowerBound.x || p.y < bounds.lowerBound.y || p.x > bounds.upperBound.x ||
                p.y > bounds.upperBound.y;
    }
    char hash[24];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(world.Hash()));
    summary.Set("sample", Samples()[static_cast<std::size_t>(m_sampleIndex)].FullName());
    summary.Set("steps", sample.StepCount());
    summary.Set("bodies", figures.bodies);
    summary.Set("awake", figures.awake);
    summary.Set("contacts", figures.touching);
    summary.Set("joints", figures.joints);
    summary.Set("hash", std::string(hash));
    summary.Set("step_ms_mean", m_stats.Average().step);
    summary.Set("step_ms_max", m_stats.Max().step);
    summary.Set("nonfinite", nonFinite);
    summary.Set("lost", lost);
    if (const MouseJoint* drag = sample.GetMouseJoint()) {
        // A drag still held at the end: where the grabbed point is and where the cursor holds it (m).
        summary.Set("drag_x", drag->GetAnchorB().x);
        summary.Set("drag_y", drag->GetAnchorB().y);
        summary.Set("target_x", drag->GetTarget().x);
        summary.Set("target_y", drag->GetTarget().y);
    }
    kit::Json own = kit::Json::Object();
    sample.Summary(own);
    summary.Set("sample_fields", std::move(own));
}

} // namespace tumble::testbed

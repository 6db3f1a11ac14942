// manifold-experiment: the book's Appendix C experiment as a command-line tool (games.md section 6).
//   manifold-experiment [--csv | --latex] [--tilt RAD] [--height PX] [--restitution R] [--screenshots DIR]
//                       [--ticks N] [--summary FILE|-] [--headless] [--seed N]
// The last four are the kit's common flags, so that the launcher's headless demo run can start it like a game:
// the tool is always headless and deterministic, so --headless and --seed change nothing.
#include "manifold_experiment.h"

#include <tumble/kit/canvas.h>
#include <tumble/kit/json.h>
#include <tumble/kit/render_world.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace tumble;

namespace {

// A picture of the book on the ground at one logged tick, the contact points marked (x right, y down).
void Snapshot(const std::string& dir, int tick, const World& world, const Body* book) {
    const int w = 320, h = 200;
    const float scale = 20.0f; // px per metre in the picture
    kit::Canvas c(w, h);
    c.Fill(kit::Color{232, 238, 246, 255});
    const float groundY = 170.0f;
    const auto toImage = [&](Vec2 p) {
        return Vec2(0.5f * static_cast<float>(w) + scale * p.x, groundY - scale * p.y);
    };
    c.FillRect(0.0f, groundY, static_cast<float>(w), static_cast<float>(h), kit::Color{120, 96, 70, 255});
    const auto* box = static_cast<const PolygonShape*>(book->GetFixtureList()->GetShape());
    std::vector<float> xy;
    for (int i = 0; i < box->m_count; ++i) {
        const Vec2 p = toImage(book->GetWorldPoint(box->m_vertices[i]));
        xy.push_back(p.x);
        xy.push_back(p.y);
    }
    c.FillPolygon(xy, kit::Color{184, 50, 44, 255});
    for (const Contact* ct = world.GetContactList(); ct != nullptr; ct = ct->GetNext()) {
        if (!ct->IsTouching()) continue;
        WorldManifold wm;
        ct->GetWorldManifold(&wm);
        for (int i = 0; i < ct->GetManifold()->pointCount; ++i) {
            const Vec2 p = toImage(wm.points[i]);
            c.FillCircle(p.x, p.y, 4.0f, kit::Color{255, 220, 0, 255});
        }
    }
    char name[64];
    std::snprintf(name, sizeof name, "/tick%04d.png", tick);
    if (!kit::WritePng(dir + name, c))
        std::fprintf(stderr, "manifold-experiment: cannot write %s%s\n", dir.c_str(), name);
}

int Usage() {
    std::fprintf(stderr,
                 "usage: manifold-experiment [--csv | --latex] [--tilt RAD] [--height PX] "
                 "[--restitution R] [--screenshots DIR] [--ticks N] [--summary FILE|-] [--headless] [--seed N]\n");
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    games::ManifoldExperimentSetup setup;
    enum { Text, Csv, Latex } format = Text;
    std::string shots, summaryFile;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--csv")
            format = Csv;
        else if (a == "--latex")
            format = Latex;
        else if (a == "--tilt" && hasValue)
            setup.tilt = std::strtof(argv[++i], nullptr);
        else if (a == "--height" && hasValue)
            setup.height = std::strtof(argv[++i], nullptr);
        else if (a == "--restitution" && hasValue)
            setup.restitution = std::strtof(argv[++i], nullptr);
        else if (a == "--screenshots" && hasValue)
            shots = argv[++i];
        else if (a == "--ticks" && hasValue)
            setup.maxTicks = std::atoi(argv[++i]);
        else if (a == "--summary" && hasValue)
            summaryFile = argv[++i];
        else if (a == "--seed" && hasValue)
            ++i;
        else if (a == "--headless")
            continue;
        else
            return Usage();
    }
    if (setup.height < 60.0f || setup.restitution < 0.0f || setup.restitution > 1.0f || setup.tilt < 0.0f ||
        setup.tilt > 1.5f || setup.maxTicks < 1) {
        std::fprintf(
            stderr,
            "manifold-experiment: height must be >= 60 px, restitution in [0, 1], tilt in [0, 1.5], ticks >= 1\n");
        return 2;
    }
    games::ManifoldSnapshot snapshot;
    if (!shots.empty())
        snapshot = [&shots](int tick, const World& world, const Body* book) { Snapshot(shots, tick, world, book); };
    const games::ManifoldExperimentResult result = games::RunManifoldExperiment(setup, snapshot);
    const std::string out = format == Csv     ? games::FormatCsv(result)
                            : format == Latex ? games::FormatLatex(result)
                                              : games::FormatText(result);
    std::fputs(out.c_str(), stdout);
    if (!summaryFile.empty()) {
        kit::Json summary = kit::Json::Object();
        summary.Set("game", "manifold-experiment");
        summary.Set("ticks", result.ticks);
        summary.Set("state", result.settled ? "settled" : "moving");
        summary.Set("presolve_calls", result.preSolveCalls);
        summary.Set("rows", static_cast<int>(result.rows.size()));
        summary.Set("last_states", std::string(games::PointStateName(result.lastState[0])) + "," +
                                       games::PointStateName(result.lastState[1]));
        const std::string text = summary.Dump(); // ends with a newline
        FILE* f = summaryFile == "-" ? stdout : std::fopen(summaryFile.c_str(), "w");
        if (f == nullptr) {
            std::fprintf(stderr, "manifold-experiment: cannot write %s\n", summaryFile.c_str());
            return 1;
        }
        std::fputs(text.c_str(), f);
        if (f != stdout) std::fclose(f);
    }
    return 0;
}

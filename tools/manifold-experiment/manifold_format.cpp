// The manifold experiment's log written out: a plain table, CSV, or the book's LaTeX table rows.
#include "manifold_experiment.h"

#include <cmath>
#include <cstdio>

namespace tumble::games {

namespace {

// One cell per point: its state and, when the manifold has it, its local point in px.
std::string Cell(const ManifoldRow& row, int i, const char* format) {
    char text[96];
    // Rounded to the printed 0.1 px and + 0.0 so that a tiny negative prints as 0.0, not -0.0.
    const auto px = [](float v) { return std::round(static_cast<double>(v) * 10.0) / 10.0 + 0.0; };
    if (i < row.pointCount)
        std::snprintf(text, sizeof text, format, PointStateName(row.state[i]), px(row.point[i].x), px(row.point[i].y));
    else
        std::snprintf(text, sizeof text, format, PointStateName(row.state[i]), 0.0, 0.0);
    return text;
}

} // namespace

std::string FormatText(const ManifoldExperimentResult& result) {
    std::string out = " tick  manifold  point 0                      point 1\n";
    char line[160];
    for (const ManifoldRow& row : result.rows) {
        std::string cells[2];
        for (int i = 0; i < 2; ++i)
            cells[i] = i < row.pointCount ? Cell(row, i, "%-8s (%6.1f, %6.1f)") : PointStateName(row.state[i]);
        std::snprintf(line, sizeof line, "%5d  %-8s  %-27s  %s\n", row.tick, row.oldManifold ? "old" : "new",
                      cells[0].c_str(), cells[1].c_str());
        out += line;
    }
    std::snprintf(line, sizeof line, "%d rows from %d PreSolve calls in %d ticks; %s\n",
                  static_cast<int>(result.rows.size()), result.preSolveCalls, result.ticks,
                  result.settled ? "the book settled" : "the book did not settle");
    return out + line;
}

std::string FormatCsv(const ManifoldExperimentResult& result) {
    std::string out = "tick,manifold,state0,x0,y0,state1,x1,y1\n";
    for (const ManifoldRow& row : result.rows) {
        out += std::to_string(row.tick) + (row.oldManifold ? ",old," : ",new,");
        for (int i = 0; i < 2; ++i) {
            if (i < row.pointCount)
                out += Cell(row, i, "%s,%.2f,%.2f");
            else
                out += std::string(PointStateName(row.state[i])) + ",,";
            out += i == 0 ? "," : "\n";
        }
    }
    return out;
}

std::string FormatLatex(const ManifoldExperimentResult& result) {
    std::string out;
    for (const ManifoldRow& row : result.rows) {
        out += std::to_string(row.tick) + (row.oldManifold ? " & old" : " & new");
        for (int i = 0; i < 2; ++i)
            out += " & " + (i < row.pointCount ? Cell(row, i, "%s & (%.1f, %.1f)")
                                               : std::string(PointStateName(row.state[i])) + " & ");
        out += " \\\\\n";
    }
    return out;
}

} // namespace tumble::games

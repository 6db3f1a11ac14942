// The manifold experiment (games.md section 6): the book lands on one corner, the second corner comes down,
// a corner lifts (a remove) and comes down again (a re-add), and the run ends with both points persisting.
#include "manifold_experiment.h"

#include <gtest/gtest.h>

#include <algorithm>

using tumble::addState;
using tumble::nullState;
using tumble::persistState;
using tumble::removeState;
using tumble::games::FormatCsv;
using tumble::games::FormatLatex;
using tumble::games::FormatText;
using tumble::games::ManifoldExperimentResult;
using tumble::games::ManifoldExperimentSetup;
using tumble::games::ManifoldRow;
using tumble::games::RunManifoldExperiment;

namespace {

bool Has(const ManifoldRow& row, tumble::PointState s) {
    return row.state[0] == s || row.state[1] == s;
}

} // namespace

TEST(ManifoldExperiment, AddSecondAddRemoveReAddThenPersist) {
    const ManifoldExperimentResult r = RunManifoldExperiment(ManifoldExperimentSetup{});
    ASSERT_FALSE(r.rows.empty());
    EXPECT_TRUE(r.settled) << "the book falls asleep on the ground";
    EXPECT_LT(r.ticks, ManifoldExperimentSetup{}.maxTicks);

    // The first contact: one point added, at the origin of the table.
    const ManifoldRow& first = r.rows.front();
    EXPECT_FALSE(first.oldManifold);
    EXPECT_EQ(first.pointCount, 1);
    EXPECT_EQ(first.state[0], addState);
    EXPECT_EQ(first.state[1], nullState);
    EXPECT_NEAR(first.point[0].x, 0.0f, 1e-3f);
    EXPECT_NEAR(first.point[0].y, 0.0f, 1e-3f);

    // Then, in order: a second point added beside a persisting one, a removal, a re-add.
    const auto secondAdd = std::find_if(r.rows.begin(), r.rows.end(), [](const ManifoldRow& row) {
        return !row.oldManifold && row.pointCount == 2 && Has(row, addState) && Has(row, persistState);
    });
    ASSERT_NE(secondAdd, r.rows.end());
    // The two points are the book's two bottom corners: 54 px apart along its bottom edge.
    EXPECT_NEAR((secondAdd->point[1] - secondAdd->point[0]).Length(), 54.0f, 0.5f);
    const auto remove = std::find_if(secondAdd, r.rows.end(),
                                     [](const ManifoldRow& row) { return row.oldManifold && Has(row, removeState); });
    ASSERT_NE(remove, r.rows.end());
    const auto reAdd = std::find_if(remove, r.rows.end(),
                                    [](const ManifoldRow& row) { return !row.oldManifold && Has(row, addState); });
    ASSERT_NE(reAdd, r.rows.end());
    for (const ManifoldRow& row : r.rows) { // the dull rows are left out
        const auto quiet = [](tumble::PointState s) { return s == persistState || s == nullState; };
        EXPECT_FALSE(quiet(row.state[0]) && quiet(row.state[1])) << "tick " << row.tick;
    }
    EXPECT_EQ(r.lastState[0], persistState) << "it ends resting on both corners";
    EXPECT_EQ(r.lastState[1], persistState);
}

TEST(ManifoldExperiment, WithoutBounceTheStoryIsShort) {
    // The dynamics engineer's note: restitution 0 and a small tilt land the corner and then the edge, no rocking.
    ManifoldExperimentSetup setup;
    setup.restitution = 0.0f;
    setup.tilt = 0.2f;
    const ManifoldExperimentResult r = RunManifoldExperiment(setup);
    ASSERT_GE(r.rows.size(), 2u);
    EXPECT_EQ(r.rows.front().state[0], addState);
    EXPECT_EQ(r.lastState[0], persistState);
    EXPECT_EQ(r.lastState[1], persistState);
    EXPECT_TRUE(r.settled);
}

TEST(ManifoldExperiment, TextCsvAndLatexHoldEveryRow) {
    const ManifoldExperimentResult r = RunManifoldExperiment(ManifoldExperimentSetup{});
    const auto lines = [](const std::string& s) {
        return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
    };
    const std::string text = FormatText(r), csv = FormatCsv(r), latex = FormatLatex(r);
    EXPECT_EQ(lines(text), r.rows.size() + 2) << "a header, the rows, a closing line";
    EXPECT_EQ(lines(csv), r.rows.size() + 1);
    EXPECT_EQ(lines(latex), r.rows.size());
    EXPECT_EQ(csv.rfind("tick,manifold,state0,x0,y0,state1,x1,y1\n", 0), 0u);
    EXPECT_NE(csv.find(",new,add,0.00,0.00,null,,\n"), std::string::npos) << csv;
    EXPECT_NE(latex.find(" & new & add & (0.0, 0.0) & null &  \\\\\n"), std::string::npos) << latex;
    EXPECT_EQ(text.find("-0.0"), std::string::npos) << "no negative zeros";
    EXPECT_NE(text.find("the book settled"), std::string::npos);
}

// The launcher run headless: each built program's demo writes its screenshots.
#include "game_harness.h"
#include "launcher.h"

#include <filesystem>

TEST(Launcher, HeadlessRunsEveryDemoAndSaysWhere) {
    const std::string out = tumble::testing::TempFile("out");
    std::filesystem::remove_all(out);
    const tumble::testing::RunResult r = tumble::testing::RunProgram(
        tumble::games::LauncherInfo(), {"--headless", "--set", "out=" + out, "--set", "only=pool,ballspring"});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("state"), "demosdone") << r.summary;
    EXPECT_EQ(r.Number("demo_failures"), 0);
    for (const char* file : {"pool-0025.png", "pool-0419.png", "ballspring-0170.png", "pool.json", "ballspring.json"})
        EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / file)) << file;
    // The pool demo is a winning shot.
    EXPECT_NE(tumble::testing::ReadText(out + "/pool.json").find("\"state\": \"won\""), std::string::npos);
}

TEST(Launcher, ListsTheBooksPrograms) {
    const auto& list = tumble::games::Catalogue();
    ASSERT_EQ(list.size(), 7u);
    EXPECT_EQ(list[0].program, "pool");
    EXPECT_EQ(list[1].program, "ballspring");
    for (const auto& entry : list) {
        EXPECT_FALSE(entry.title.empty());
        EXPECT_FALSE(entry.chapter.empty());
        EXPECT_FALSE(entry.keys.empty());
    }
}

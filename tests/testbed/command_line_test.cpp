// The testbed's command line: --list, --sample, and the bad inputs that exit 2 with one clear message.
#include "sample_registry.h"
#include "testbed_harness.h"

#include <sstream>

using namespace tumble::testbed;
using namespace tumble::testbed::testing;

TEST(CommandLine, ListPrintsEverySampleOneALine) {
    ::testing::internal::CaptureStdout();
    const char* argv[] = {"testbed", "--list"};
    EXPECT_EQ(RunTestbed(2, argv), 0);
    const std::string out = ::testing::internal::GetCapturedStdout();
    std::istringstream lines(out);
    std::string line;
    std::size_t n = 0;
    while (std::getline(lines, line)) {
        ASSERT_LT(n, Samples().size());
        EXPECT_EQ(line, Samples()[n].FullName());
        EXPECT_NE(line.find('/'), std::string::npos) << "Category/Name: " << line;
        ++n;
    }
    EXPECT_EQ(n, Samples().size());
}

TEST(CommandLine, AnUnknownSampleExitsWith2AndTheList) {
    const RunResult run = RunTestbedWith({"--headless", "--sample", "Joints/Hinge"}, true);
    EXPECT_EQ(run.code, 2);
    EXPECT_NE(run.error.find("unknown sample 'Joints/Hinge'"), std::string::npos) << run.error;
    EXPECT_NE(run.error.find("Joints/Revolute\n"), std::string::npos) << "the list follows";
    EXPECT_TRUE(run.summary.empty()) << "nothing ran";
    const RunResult set = RunTestbedWith({"--headless", "--set", "sample=Nope"}, true);
    EXPECT_EQ(set.code, 2) << "the option is checked too";
    EXPECT_NE(set.error.find("unknown sample 'Nope'"), std::string::npos);
}

TEST(CommandLine, BadArgumentsExitWith2) {
    const std::vector<std::vector<std::string>> bad = {
        {"--sample"},                                                // no value
        {"--headless", "--mouse", "5:grab:10:10"},                   // unknown action
        {"--headless", "--mouse", "5:down:1280:10"},                 // outside the 1280 x 720 window
        {"--headless", "--keys", "5:shift"},                         // unknown key
        {"--headless", "--set", "substeps=0"},                       // out of range
        {"--headless", "--ticks", "10", "--screenshot", "10:x.png"}, // not before --ticks
    };
    for (const std::vector<std::string>& args : bad) {
        std::vector<const char*> argv{"testbed"};
        for (const std::string& a : args)
            argv.push_back(a.c_str());
        ::testing::internal::CaptureStderr();
        EXPECT_EQ(RunTestbed(static_cast<int>(argv.size()), argv.data()), 2) << args.back();
        const std::string error = ::testing::internal::GetCapturedStderr();
        EXPECT_FALSE(error.empty()) << args.back();
        EXPECT_EQ(error.find('\n'), error.size() - 1) << "one line: " << error;
    }
}

TEST(CommandLine, TheSummaryHasTheIssuesKeys) {
    const RunResult run = RunTestbedWith({"--headless", "--sample=Joints/Chain", "--ticks", "10"});
    ASSERT_EQ(run.code, 0);
    for (const char* key : {"sample", "bodies", "awake", "contacts", "joints", "hash", "step_ms_mean", "nonfinite"})
        EXPECT_NE(run.Field(key), "") << key;
    EXPECT_EQ(run.Field("sample"), "Joints/Chain");
    EXPECT_EQ(run.Field("hash").size(), 16u) << "64 bits in hex";
    EXPECT_EQ(run.Number("joints"), 40);
}

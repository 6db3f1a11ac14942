// Game options (--set) and the summary's JSON.
#include <tumble/kit/json.h>
#include <tumble/kit/options.h>

#include <gtest/gtest.h>

using tumble::kit::Json;
using tumble::kit::Options;
using tumble::kit::OptionSpec;

namespace {

Options Toy() {
    return Options({{"mass", OptionSpec::Kind::Float, "1", 0.1, 100, {}, "particle mass"},
                    {"bodies", OptionSpec::Kind::Int, "1", 1, 6, {}, "bodies at once"},
                    {"aim_assist", OptionSpec::Kind::Bool, "0", 0, 0, {}, "C and V"},
                    {"spring_mode", OptionSpec::Kind::Choice, "both", 0, 0, {"both", "expand", "contract"}, "mode"}});
}

} // namespace

TEST(Options, DefaultsAndValues) {
    Options o = Toy();
    EXPECT_FLOAT_EQ(o.GetFloat("mass"), 1.0f);
    EXPECT_FALSE(o.GetBool("aim_assist"));
    std::string error;
    ASSERT_TRUE(o.Apply({{"mass", "2.5"}, {"bodies", "3"}, {"aim_assist", "1"}, {"spring_mode", "expand"}}, error))
        << error;
    EXPECT_FLOAT_EQ(o.GetFloat("mass"), 2.5f);
    EXPECT_EQ(o.GetInt("bodies"), 3);
    EXPECT_TRUE(o.GetBool("aim_assist"));
    EXPECT_EQ(o.GetString("spring_mode"), "expand");
    EXPECT_FALSE(o.GetBool("undeclared"));
}

TEST(Options, BadNamesAndValuesAreRejectedWholesale) {
    const std::vector<std::pair<std::string, std::string>> bad[] = {
        {{"colour", "red"}},
        {{"mass", "heavy"}},
        {{"mass", "0"}},
        {{"bodies", "2.5"}},
        {{"bodies", "9"}},
        {{"aim_assist", "maybe"}},
        {{"spring_mode", "sideways"}},
        {{"bodies", "2"}, {"mass", "-1"}}, // the good first one is not kept either
    };
    for (const auto& sets : bad) {
        Options o = Toy();
        std::string error;
        EXPECT_FALSE(o.Apply(sets, error)) << sets.back().first;
        EXPECT_NE(error.find(sets.back().first), std::string::npos) << error;
        EXPECT_EQ(o.GetInt("bodies"), 1);
        EXPECT_FLOAT_EQ(o.GetFloat("mass"), 1.0f);
    }
}

TEST(Json, DumpsInOrderWithFixedPrecision) {
    Json j = Json::Object();
    j.Set("game", "pool").Set("ticks", 600).Set("x", 1.0f / 3.0f).Set("whole", 2.0).Set("neg", -0.0001);
    j.Set("ok", true).Set("list", Json::Array().Push(1).Push("a\"b"));
    j.Set("nested", Json::Object().Set("a", 1).Set("b", Json()));
    j.Set("ticks", 601); // replaces, keeps the place
    EXPECT_EQ(j.Dump(), "{\n  \"game\": \"pool\",\n  \"ticks\": 601,\n  \"x\": 0.333,\n  \"whole\": 2,\n  \"neg\": 0,\n"
                        "  \"ok\": true,\n  \"list\": [1, \"a\\\"b\"],\n  \"nested\": {\"a\": 1, \"b\": null}\n}\n");
}

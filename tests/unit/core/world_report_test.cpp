// core/world_report: the world's stdout lines round-trip (names with
// spaces, quotes, '=', backslashes, control bytes and UTF-8), malformed
// lines are refused, and the one human summary of both run modes.
#include "core/world_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace uavsim::core {
namespace {

WorldOutcomeReport Sample(const std::string& scenario) {
  WorldOutcomeReport r;
  r.run_id = 0xf2da74f2692b3e6bULL;
  r.scenario = scenario;
  r.seed = 18446744073709551615ULL;
  r.steps = 140;
  r.duration_s = 35.0;
  r.collisions = 2;
  r.waypoints_reached = 1;
  r.waypoints_total = 2;
  r.lost = 1;
  r.end = "all_arrived";
  r.state_hash = 0x00000000000000abULL;
  r.wall_s = 0.1 + 0.2;  // not exact in decimal with 3 digits
  r.steps_per_s = 899.6;
  r.rejected = 7;
  return r;
}

TEST(WorldReport, OutcomeLineOfAPlainNameIsUnquoted) {
  EXPECT_EQ(FormatReport(Sample("s2_head_on")),
            "outcome run=f2da74f2692b3e6b scenario=s2_head_on seed=18446744073709551615 steps=140 duration_s=35 "
            "collisions=2 waypoints=1/2 lost=1 end=all_arrived state_hash=00000000000000ab "
            "wall_s=0.30000000000000004 steps_per_s=899.6 rejected=7");
}

TEST(WorldReport, OutcomeRoundTripsAwkwardNames) {
  for (const std::string& name :
       {std::string("s2 head on"), std::string("a=b"), std::string("=x="), std::string("say \"hi\""),
        std::string("back\\slash\\"), std::string("tab\tnew\nline\rcr"), std::string("nul\0byte", 8),
        std::string("\x01\x7f"), std::string("60\xC2\xB0 \xE2\x86\x92 \xF0\x9F\x9A\x81 dr\xC3\xB6hne"),
        std::string("\""), std::string("\\"), std::string(" "), std::string(""), std::string("end=\\\" x")}) {
    SCOPED_TRACE(name);
    const WorldOutcomeReport r = Sample(name);
    const std::string line = FormatReport(r);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    const auto back = ParseOutcomeReport(line);
    ASSERT_TRUE(back.has_value()) << line;
    EXPECT_EQ(*back, r);
    EXPECT_EQ(back->scenario, name);
  }
}

TEST(WorldReport, RandomBytesRoundTrip) {
  std::mt19937_64 gen(13);
  for (int i = 0; i < 2000; ++i) {
    std::string name(gen() % 12, '\0');
    for (char& c : name) c = static_cast<char>(gen() & 0xff);
    WorldOutcomeReport r = Sample(name);
    r.duration_s = std::ldexp(static_cast<double>(gen() >> 11), -static_cast<int>(gen() % 60));
    r.wall_s = static_cast<double>(gen()) / 3.0;
    const auto back = ParseOutcomeReport(FormatReport(r));
    ASSERT_TRUE(back.has_value()) << FormatReport(r);
    EXPECT_EQ(*back, r);
  }
}

TEST(WorldReport, FieldsAreTheLineUnquoted) {
  const auto fields = ReportFields(Sample("a b"));
  ASSERT_EQ(fields.size(), 13u);
  EXPECT_EQ(fields[0], std::make_pair(std::string("run"), std::string("f2da74f2692b3e6b")));
  EXPECT_EQ(fields[1], std::make_pair(std::string("scenario"), std::string("a b")));
  EXPECT_EQ(fields[6], std::make_pair(std::string("waypoints"), std::string("1/2")));
  EXPECT_EQ(fields[9], std::make_pair(std::string("state_hash"), std::string("00000000000000ab")));
}

TEST(WorldReport, MalformedOutcomeLinesAreRefused) {
  const std::string good = FormatReport(Sample("x"));
  ASSERT_TRUE(ParseOutcomeReport(good));
  EXPECT_FALSE(ParseOutcomeReport("progress 1 2"));
  EXPECT_FALSE(ParseOutcomeReport("outcome"));
  EXPECT_FALSE(ParseOutcomeReport(good.substr(0, good.find(" rejected="))));            // a key missing
  EXPECT_FALSE(ParseOutcomeReport(good + " seed=3"));                                   // a key twice
  EXPECT_FALSE(ParseOutcomeReport(FormatReport(Sample("q")).replace(8, 4, "run=zz")));  // run not hex
  EXPECT_FALSE(ParseOutcomeReport("outcome run=0 scenario=\"open"));                    // open quote
  std::string bad_steps = good;
  bad_steps.replace(bad_steps.find("steps=140"), 9, "steps=-1");
  EXPECT_FALSE(ParseOutcomeReport(bad_steps));
  std::string bad_escape = FormatReport(Sample("a b"));
  bad_escape.replace(bad_escape.find("\"a b\""), 5, "\"a\\qb\"");
  EXPECT_FALSE(ParseOutcomeReport(bad_escape));
  // Unknown keys are ignored (a newer world may say more).
  EXPECT_TRUE(ParseOutcomeReport(good + " extra=\"1 2\""));
}

TEST(WorldReport, ProgressAndJoinFailedRoundTrip) {
  const WorldProgressReport p{17, 480};
  EXPECT_EQ(FormatReport(p), "progress 17 480");
  EXPECT_EQ(ParseProgressReport(FormatReport(p)), p);
  EXPECT_FALSE(ParseProgressReport("progress 17"));
  EXPECT_FALSE(ParseProgressReport("progress a 480"));
  EXPECT_FALSE(ParseProgressReport("outcome 1 2"));
  const WorldJoinFailedReport j{1, 3, 0, 1};
  EXPECT_EQ(FormatReport(j), "join-failed agents=1/3 monitors=0/1");
  EXPECT_EQ(ParseJoinFailedReport(FormatReport(j)), j);
  EXPECT_FALSE(ParseJoinFailedReport("join-failed agents=1 monitors=0/1"));
  EXPECT_FALSE(ParseJoinFailedReport("join-failed monitors=0/1"));
}

TEST(WorldReport, QuotingIsMinimalAndInvertible) {
  EXPECT_EQ(QuoteReportValue("plain_name-1.5"), "plain_name-1.5");
  EXPECT_EQ(QuoteReportValue("dr\xC3\xB6hne"), "dr\xC3\xB6hne");  // UTF-8 needs no quotes
  EXPECT_EQ(QuoteReportValue(""), "\"\"");
  EXPECT_EQ(QuoteReportValue("a b"), "\"a b\"");
  EXPECT_EQ(QuoteReportValue("k=v"), "\"k=v\"");
  EXPECT_EQ(QuoteReportValue("\"\\\n\x02"), "\"\\\"\\\\\\n\\x02\"");
  EXPECT_EQ(UnquoteReportValue("\"\\\"\\\\\\n\\x02\""), std::string("\"\\\n\x02"));
  EXPECT_FALSE(UnquoteReportValue("\"a"));
  EXPECT_FALSE(UnquoteReportValue("\"a\\\""));
  EXPECT_FALSE(UnquoteReportValue("\"\\x4\""));
}

TEST(WorldReport, OneSummaryForBothRunModes) {
  WorldOutcomeReport r = Sample("s2_head_on");
  r.wall_s = 0.156;
  r.steps_per_s = 899.6;
  EXPECT_EQ(FormatRunSummary(r),
            "outcome: s2_head_on seed 18446744073709551615: 140 steps (35.000 s simulated), 2 collisions, "
            "way-points 1/2, 1 lost, end all_arrived\n"
            "state hash: 00000000000000ab\n"
            "wall time: 0.156 s (899.6 steps/s)\n");
}

TEST(WorldReport, OutcomeReportOfCopiesTheOutcome) {
  Outcome o;
  o.scenario = "s";
  o.seed = 5;
  o.steps = 100;
  o.duration_s = 25.0;
  o.collisions = 1;
  o.waypoints_reached = 3;
  o.waypoints_total = 4;
  o.end_reason = EndReason::kTimeLimit;
  o.state_hash = 0x1234;
  const WorldOutcomeReport r = OutcomeReportOf(o, 9, 2, 0.5, 11);
  EXPECT_EQ(r.run_id, 9u);
  EXPECT_EQ(r.scenario, "s");
  EXPECT_EQ(r.seed, 5u);
  EXPECT_EQ(r.steps, 100u);
  EXPECT_EQ(r.duration_s, 25.0);
  EXPECT_EQ(r.collisions, 1u);
  EXPECT_EQ(r.waypoints_reached, 3u);
  EXPECT_EQ(r.waypoints_total, 4u);
  EXPECT_EQ(r.lost, 2u);
  EXPECT_EQ(r.end, "time_limit");
  EXPECT_EQ(r.state_hash, 0x1234u);
  EXPECT_EQ(r.wall_s, 0.5);
  EXPECT_EQ(r.steps_per_s, 200.0);  // 100 steps / 0.5 s
  EXPECT_EQ(r.rejected, 11u);
  EXPECT_EQ(OutcomeReportOf(o, 0, 0, 0.0, 0).steps_per_s, 0.0);
}

}  // namespace
}  // namespace uavsim::core

// kneering-cli study FIG: CSV and JSON of the figures, the Fig. 10 table, errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::run_cli;

TEST(CliStudy, EveryFigureGivesLongFormatCsv) {
  for (const char* fig : {"fig3", "fig4a", "fig4b", "fig7", "fig9"}) {
    // fig7 is the ring at 45 deg: it has no theta axis (and refuses --theta-deg)
    const auto r = run_cli(std::string("study ") + fig + (fig == std::string("fig7") ? "" : " --theta-deg 0:120:20"));
    ASSERT_EQ(r.exit_code, 0) << fig << ": " << r.err;
    std::istringstream in(r.out);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "panel,series,x,y") << fig;
    EXPECT_NE(r.out.find(std::string("# ") + fig + ":"), std::string::npos) << fig;
  }
}

TEST(CliStudy, Fig8JsonHasTwelveSeriesOfTheThetaAxis) {
  const auto r = run_cli("study fig8 --format json --theta-deg 0:120:30 --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["id"], "fig8");
  ASSERT_EQ(doc["panels"].size(), 1u);
  ASSERT_EQ(doc["panels"][0]["series"].size(), 12u);
  for (const auto& s : doc["panels"][0]["series"]) {
    ASSERT_EQ(s["x"].size(), 5u);
    EXPECT_EQ(s["x"].back(), 120.0);
    EXPECT_EQ(s["y"].size(), 5u);
  }
}

TEST(CliStudy, Fig10PrintsTheDifferenceTableBesideThePaper) {
  const auto csv = run_cli("study fig10 --theta-deg 0:120:10");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("# quantity,peak_relative_pct,pointwise_max_pct,theta_pointwise_deg,paper_pct"),
            std::string::npos);
  EXPECT_NE(csv.out.find("# f_theta,"), std::string::npos);
  const auto json = run_cli("study fig10 --format json --theta-deg 0:120:10");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto doc = nlohmann::json::parse(json.out);
  ASSERT_EQ(doc["differences"].size(), 3u);
  EXPECT_EQ(doc["differences"][0]["quantity"], "f_n");
  EXPECT_EQ(doc["differences"][0]["paper_pct"], 3.7);
  EXPECT_EQ(doc["differences"][2]["paper_pct"], 1.2);
  ASSERT_EQ(doc["panels"].size(), 3u);
  EXPECT_EQ(doc["panels"][0]["series"][1]["dashed"], true) << "without ring dashed";
}

TEST(CliStudy, BadArgumentsExitTwoWithEmptyStdout) {
  const std::pair<const char*, const char*> cases[] = {
      {"study fig11", "fig11"},
      {"study", "figure"},
      {"study fig8 --threads 0", "0"},
      {"study fig3 --theta-deg 40", "40"},
      {"study fig3 --theta-deg 0:170:10", "170"},
      {"study fig3 --format yaml", "yaml"},
  };
  for (const auto& [args, needle] : cases) kneering::test::expect_bad_input(args, {needle});
}

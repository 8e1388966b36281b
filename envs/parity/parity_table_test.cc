#include "envs/parity/parity_table.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace optionher::parity {
namespace {

ParityRow Row(Tolerance tolerance, std::vector<double> reference, std::vector<double> candidate, double se = 0.0) {
  ParityRow row;
  row.id = "id";
  row.group = "group";
  row.label = "label";
  row.unit = "mm";
  row.tolerance = tolerance;
  row.reference = std::move(reference);
  row.candidate = std::move(candidate);
  row.reference_se = row.candidate_se = se;
  return row;
}

TEST(ParityTolerance, RelativeIsAFractionOfTheReference) {
  const auto t = Tolerance::Relative(0.25);
  EXPECT_EQ(Row(t, {20.0}, {25.0}).Status(), RowStatus::kPass);
  EXPECT_EQ(Row(t, {20.0}, {15.0}).Status(), RowStatus::kPass);
  EXPECT_EQ(Row(t, {20.0}, {25.1}).Status(), RowStatus::kFail);
  EXPECT_EQ(Row(t, {-20.0}, {-14.9}).Status(), RowStatus::kFail);
  EXPECT_EQ(Row(t, {31.4}, {0.2}).Status(), RowStatus::kFail);  // PARITY §1's pressing row
  EXPECT_EQ(Row(t, {0.0}, {0.0}).Status(), RowStatus::kPass);
  EXPECT_EQ(Row(t, {0.0}, {1e-9}).Status(), RowStatus::kFail);
}

TEST(ParityTolerance, RelativeTurnsAbsoluteBelowItsFloor) {
  const auto t = Tolerance::Relative(0.25, 0.005);  // observation std
  EXPECT_EQ(Row(t, {0.001}, {0.0059}).Status(), RowStatus::kPass);
  EXPECT_EQ(Row(t, {0.001}, {0.0061}).Status(), RowStatus::kFail);
  EXPECT_EQ(Row(t, {0.0147}, {0.0235}).Status(), RowStatus::kFail);  // PARITY §2: ×1.6
  EXPECT_EQ(Row(t, {0.0147}, {0.0180}).Status(), RowStatus::kPass);
}

TEST(ParityTolerance, AbsoluteDistanceAndZero) {
  EXPECT_EQ(Row(Tolerance::Absolute(0.02), {0.145}, {0.124}).Status(), RowStatus::kFail);
  EXPECT_EQ(Row(Tolerance::Absolute(0.02), {0.145}, {0.126}).Status(), RowStatus::kPass);
  // PARITY §4, ±y at t = 50: MuJoCo (0.992, 1.506, 0.477), Bullet (1.202, 1.412, ...).
  EXPECT_EQ(Row(Tolerance::Distance(0.05), {0.992, 1.506, 0.477}, {1.202, 1.412, 0.490}).Status(), RowStatus::kFail);
  EXPECT_EQ(Row(Tolerance::Distance(0.05), {1.0, 1.0, 1.0}, {1.028, 1.028, 1.028}).Status(), RowStatus::kPass);
  EXPECT_EQ(Row(Tolerance::CandidateZero(), {0.001}, {0.0}).Status(), RowStatus::kPass);
  EXPECT_EQ(Row(Tolerance::CandidateZero(), {0.0}, {0.0002}, 1.0).Status(3.0), RowStatus::kFail);
  EXPECT_EQ(Row(Tolerance::Info(), {1.0}, {100.0}).Status(), RowStatus::kInfo);
}

TEST(ParityTolerance, SamplingAllowanceWidensOnlyWhenAsked) {
  const auto row = Row(Tolerance::Absolute(0.02), {0.145}, {0.115}, 0.01);  // difference error 0.0141
  EXPECT_EQ(row.Status(), RowStatus::kFail);
  EXPECT_EQ(row.Status(1.0), RowStatus::kPass);
  EXPECT_NEAR(row.DifferenceStandardError(), 0.01414, 1e-4);
}

TEST(ParityTolerance, NonFiniteValuesFail) {
  EXPECT_EQ(Row(Tolerance::Relative(0.25), {1.0}, {NAN}).Status(), RowStatus::kFail);
  EXPECT_EQ(Row(Tolerance::Distance(1.0), {1.0, 1.0, 1.0}, {1.0, INFINITY, 1.0}).Status(), RowStatus::kFail);
  // A statistic that neither engine has is not judged.
  EXPECT_EQ(Row(Tolerance::Relative(0.25), {NAN}, {NAN}).Status(), RowStatus::kInfo);
  EXPECT_EQ(Row(Tolerance::Relative(0.25), {NAN}, {INFINITY}).Status(), RowStatus::kFail);
}

TEST(ParityTable, ComparisonShowsRatioDifferenceOrDistance) {
  EXPECT_EQ(Row(Tolerance::Relative(0.25), {20.0}, {25.0}).Comparison(), "×1.25");
  auto diff = Row(Tolerance::Absolute(0.02), {0.145}, {0.124});
  EXPECT_EQ(diff.Comparison(), "-0.021");
  auto point = Row(Tolerance::Distance(0.05), {0, 0, 0}, {0.03, 0.04, 0});
  point.unit = "m";
  EXPECT_EQ(point.Comparison(), "0.050 m apart");
}

TEST(ParityTable, PairsRowsByIdAndRejectsMismatches) {
  const Measurement a{"a", "g", "A", "mm", {1.0}, Tolerance::Relative(0.1), 1, 0.0};
  const Measurement b{"b", "g", "B", "", {0.5}, Tolerance::Absolute(0.02), 3, 0.01};
  Measurement b2 = b;
  b2.value = {0.6};
  const auto rows = PairRows({a, b}, {b2, a});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].id, "b");
  EXPECT_EQ(rows[1].reference.front(), 0.5);
  EXPECT_EQ(rows[1].candidate.front(), 0.6);
  EXPECT_THROW(PairRows({a, b}, {a}), std::logic_error);
  EXPECT_THROW(PairRows({a, b}, {a, a}), std::logic_error);
  Measurement point = a;
  point.value = {1, 2, 3};
  EXPECT_THROW(PairRows({a}, {point}), std::logic_error);
}

TEST(ParityTable, MarkdownAndJsonCarryEveryRowAndTheSummary) {
  ParityTable table;
  table.env = "FetchPush";
  table.reference.label = "mujoco";
  table.candidate.label = "bullet";
  table.rows = {Row(Tolerance::Relative(0.25), {31.4}, {0.2}), Row(Tolerance::Absolute(0.02), {0.1}, {0.11})};
  table.rows[1].id = "second";
  table.rows[1].label = "fraction";
  const std::string md = FormatMarkdown(table);
  EXPECT_NE(md.find("2 rows: 1 pass, 1 fail, 0 info"), std::string::npos) << md;
  EXPECT_NE(md.find("| label"), std::string::npos);
  EXPECT_NE(md.find("FAIL"), std::string::npos);
  EXPECT_NE(md.find("#### FetchPush: group"), std::string::npos);
  const auto json = TableToJson(table);
  EXPECT_EQ(json["summary"]["fail"], 1);
  EXPECT_EQ(json["rows"][0]["status"], "fail");
  EXPECT_EQ(json["rows"][1]["status"], "pass");
  EXPECT_EQ(json["rows"][1]["tolerance"]["kind"], "absolute");
  EXPECT_EQ(table.Find("second")->label, "fraction");
  EXPECT_EQ(table.Find("nothing"), nullptr);
}

}  // namespace
}  // namespace optionher::parity

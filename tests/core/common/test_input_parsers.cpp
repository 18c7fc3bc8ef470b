// The text parsers behind every input file (rod problem JSON, X_e CSV):
// inputs the review and the fuzzers (tests/fuzz) raised, kept as regressions.
// Each must throw InvalidInput naming the field, never another exception.
#include <gtest/gtest.h>

#include <string>

#include "kneering/common/errors.hpp"
#include "kneering/rod/rod_problem_json.hpp"
#include "kneering/sensor/xe_csv.hpp"

using kneering::InvalidInput;

namespace {

const std::string kHeld = R"("length": 1, "stiffness": {"EA": 1, "GJ": 1, "EI22": 1, "EI33": 1})";

std::string refusal_of_problem(const std::string& text) {
  try {
    kneering::parse_rod_problem(text);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  return {};
}

void expect_problem_refused(const std::string& text, const std::string& fragment) {
  const std::string msg = refusal_of_problem(text);
  EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  EXPECT_LT(msg.size(), 400u) << "the message dumps the input";
}

}  // namespace

TEST(RodProblemJson, WrongTypesAreInvalidInputNotJsonExceptions) {
  // nlohmann's value("name", string) threw type_error (exit 1) for these.
  expect_problem_refused(
      R"({"length": 1, "section": {"b": 0.01, "h": 0.001}, "material": {"name": 5, "E": 1e9, "nu": 0.3}})",
      "material.name must be a string");
  expect_problem_refused(R"({"length": 1, "section": {"b": 0.01, "h": 0.001, "torsion": []}, "material": "steel"})",
                         "section.torsion must be a string");
  expect_problem_refused(R"({)" + kHeld + R"(, "formulation": 3})", "formulation must be a string");
  expect_problem_refused("[1, 2]", "the problem must be a JSON object");
  expect_problem_refused("", "not valid JSON");
}

TEST(RodProblemJson, IntegersAreRangeCheckedBeforeNarrowing) {
  expect_problem_refused("{" + kHeld + R"(, "solver": {"nodes": 4294967298}})",
                         "solver.nodes = 4294967298 is out of range [2, 200]");
  expect_problem_refused("{" + kHeld + R"(, "solver": {"nodes": -4294967290}})", "solver.nodes = -4294967290");
  expect_problem_refused("{" + kHeld + R"(, "load_steps": 18446744073709551615})", "load_steps = 18446744073709551615");
  expect_problem_refused("{" + kHeld + R"(, "solver": {"max_halvings": 31}})",
                         "solver.max_halvings = 31 is out of range [0, 30]");
}

TEST(RodProblemJson, LargeAndNestedValuesAreNamedNotDumped) {
  expect_problem_refused("{" + kHeld + R"(, "curvature": )" + std::string(20000, '[') + std::string(20000, ']') + "}",
                         "curvature must be an array of 3 numbers (got an array of 1)");
  expect_problem_refused("{" + kHeld + R"(, "curvature": ")" + std::string(100000, 'x') + "\"}",
                         "curvature must be an array of 3 numbers");
  expect_problem_refused("{" + kHeld + R"(, "reference_length": 0})",
                         "reference_length = 0 m is out of range (0, 1e6] m");
}

TEST(RodProblemJson, GivenReferenceLengthIsKept) {
  const auto p = kneering::parse_rod_problem("{" + kHeld + R"(, "tip": {"force": [0, 1, 0]}, "reference_length": 2})");
  ASSERT_TRUE(p.problem.reference_length.has_value());
  EXPECT_EQ(*p.problem.reference_length, 2.0);
  EXPECT_FALSE(kneering::parse_rod_problem("{" + kHeld + "}").problem.reference_length.has_value());
}

TEST(XeCsv, ParsesCellsAndRefusesNonNumbers) {
  const auto rows = kneering::parse_xe_csv("# c\r\na, xe_mm ,t_s\r\n1, +1.5 ,0\n\n2,-2e-1,0.1", "f");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].xe_mm, 1.5);
  EXPECT_EQ(rows[1].xe_mm, -0.2);
  EXPECT_EQ(rows[1].t_s.value(), 0.1);
  EXPECT_EQ(rows[1].line, 5);
  for (const char* bad : {"xe_mm\nnan\n", "xe_mm\ninf\n", "xe_mm\n1e999\n", "xe_mm\n0x10\n", "xe_mm\n1.5.2\n"}) {
    try {
      kneering::parse_xe_csv(bad, "f");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("f line 2 xe_mm"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(kneering::parse_xe_csv("t_s\n1\n", "f"), InvalidInput);
  EXPECT_THROW(kneering::parse_xe_csv("xe_mm\n", "f"), InvalidInput);
  EXPECT_THROW(kneering::parse_xe_csv("a,t_s,xe_mm\n1,2\n", "f"), InvalidInput);
}

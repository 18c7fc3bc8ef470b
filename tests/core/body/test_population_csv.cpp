// The population file (MODEL.md §9, docs/CLI.md#assess): what it reads, and
// every malformed file refused with its line and column.
#include <gtest/gtest.h>

#include <string>

#include "kneering/body/population.hpp"
#include "kneering/common/errors.hpp"

namespace kneering {
namespace {

// The message of the InvalidInput that parsing text throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_population_csv(text, "pop.csv");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(PopulationCsv, ReadsRequiredAndOptionalColumnsInAnyOrder) {
  const auto p = parse_population_csv(
      "# comment\n\nbody_mass_kg,subject,height_m,knee_scale,motion,flexion_sign\r\n"
      "70, a ,1.70,,,\n"
      "+82.5,b,1.81,1.1,walk.mot,-1\n",
      "pop.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].subject.name, "a");
  EXPECT_EQ(p[0].subject.height, 1.70);
  EXPECT_EQ(p[0].subject.body_mass, 70);
  EXPECT_FALSE(p[0].subject.knee_scale.has_value());
  EXPECT_DOUBLE_EQ(p[0].subject.k(), 1.70 / 1.645);
  EXPECT_FALSE(p[0].motion.has_value());
  EXPECT_EQ(p[0].line, 4);
  EXPECT_EQ(*p[1].subject.knee_scale, 1.1);
  EXPECT_EQ(*p[1].motion, "walk.mot");
  EXPECT_EQ(*p[1].flexion_sign, -1);
  EXPECT_EQ(p[1].line, 5);
}

TEST(PopulationCsv, TheMinimalFileHasThreeColumns) {
  const auto p = parse_population_csv("subject,height_m,body_mass_kg\nx,1.6,55", "f");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].subject.body_mass, 55);
}

struct BadCase {
  const char* text;
  const char* fragment;  // must appear in the message
};

TEST(PopulationCsv, MalformedFilesNameLineAndColumn) {
  const BadCase cases[] = {
      {"subject,height_m\nx,1.7\n", "pop.csv line 1: the header has no column body_mass_kg"},
      {"subject,height_m,body_mass_kg,shoe\n", "pop.csv line 1 column 4: unknown column 'shoe'"},
      {"subject,height_m,height_m,body_mass_kg\n", "pop.csv line 1 column 3: column 'height_m' repeated"},
      {"subject,height_m,body_mass_kg\nx,1.7,abc\n",
       "pop.csv line 2 column 3 (body_mass_kg): 'abc' is not a finite number"},
      {"subject,height_m,body_mass_kg\n\nx,nan,60\n",
       "pop.csv line 3 column 2 (height_m): 'nan' is not a finite number"},
      {"subject,height_m,body_mass_kg\nx,3.1,60\n",
       "pop.csv line 2 column 2 (height_m) = 3.1 m is out of range [0.5, 2.5] m"},
      {"subject,height_m,body_mass_kg\nx,1.7\n", "pop.csv line 2 column 3: 2 cells, the header has 3"},
      {"subject,height_m,body_mass_kg\nx,1.7,60,9\n", "pop.csv line 2 column 4: 4 cells, the header has 3"},
      {"subject,height_m,body_mass_kg\n,1.7,60\n", "pop.csv line 2 column 1 (subject): the subject has no name"},
      {"subject,height_m,body_mass_kg\nx,1.7,60\nx,1.8,70\n", "pop.csv line 3 column 1 (subject): 'x' repeated"},
      {"subject,height_m,body_mass_kg,knee_scale\nx,1.7,60,3\n",
       "line 2 column 4 (knee_scale) = 3 is out of range [0.5, 2]"},
      {"subject,height_m,body_mass_kg,motion,flexion_sign\nx,1.7,60,,1\n",
       "line 2 column 5 (flexion_sign): a flexion_sign needs a motion"},
      {"subject,height_m,body_mass_kg,motion,flexion_sign\nx,1.7,60,m.mot,0.5\n",
       "line 2 column 5 (flexion_sign): '0.5' is not 1 or -1"},
      {"subject,height_m,body_mass_kg\n# only a header\n", "pop.csv has no subjects"},
      {"", "pop.csv has no subjects"},
  };
  for (const BadCase& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.fragment), std::string::npos) << "input:\n" << c.text << "\nmessage: " << e;
  }
}

TEST(PopulationCsv, RefusesMoreThanTheLimit) {
  std::string t = "subject,height_m,body_mass_kg\n";
  for (int i = 0; i <= kMaxPopulationSubjects; ++i) t += "s" + std::to_string(i) + ",1.7,70\n";
  EXPECT_NE(error_of(t).find("more than 1000 subjects"), std::string::npos);
}

}  // namespace
}  // namespace kneering

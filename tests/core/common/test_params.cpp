// Parameters of Tables 1, 3, 4 (MODEL.md §2): defaults and every validation path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "kneering/common/errors.hpp"
#include "kneering/common/params.hpp"
#include "kneering/common/units.hpp"

namespace kneering {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Expects InvalidInput whose message contains every fragment.
void expect_invalid(const std::function<void()>& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << *fragments.begin();
  } catch (const InvalidInput& e) {
    for (const std::string& s : fragments)
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << "'" << s << "' not in: " << e.what();
  }
}

TEST(Params, DefaultsAreThePapersTables) {
  const KneeGeometry g;  // Table 1
  EXPECT_EQ(g.r1, 0.021);
  EXPECT_EQ(g.r2, 0.032);
  EXPECT_EQ(g.a, 0.0253);
  EXPECT_EQ(g.b_e, 0.0211);
  EXPECT_EQ(g.x0, 0.027);
  EXPECT_NEAR(rad_to_deg(g.theta_t), 20.0, 1e-12);  // MODEL.md §3 decision
  const LegBody b;                                  // Table 4 and II.A
  EXPECT_NEAR(b.m, 2.44 + 1.18, 1e-12);
  EXPECT_EQ(b.r0, 0.2453);
  EXPECT_EQ(b.g, 9.81);
  EXPECT_EQ(b.omega, 1.57);
  EXPECT_NO_THROW(g.validate());
  EXPECT_NO_THROW(b.validate());
}

TEST(Params, MaterialsOfTableThree) {
  const auto mats = standard_materials();
  ASSERT_EQ(mats.size(), 4u);
  struct Row {
    const char* name;
    double E, nu, rho;
  };
  const Row table3[] = {{"steel", 193e9, 0.25, 7850},
                        {"titanium", 116e9, 0.34, 4540},
                        {"aluminum", 70e9, 0.30, 2700},
                        {"delrin", 3.1e9, 0.35, 1420}};
  for (const Row& r : table3) {
    const Material m = material_by_name(r.name);
    EXPECT_EQ(m.name, r.name);
    EXPECT_EQ(m.E, r.E);
    EXPECT_EQ(m.nu, r.nu);
    EXPECT_EQ(m.density, r.rho);
    EXPECT_NEAR(m.G(), r.E / (2 * (1 + r.nu)), 1e-6);
    EXPECT_NO_THROW(m.validate());
  }
  EXPECT_EQ(Material{}.name, "steel");
}

TEST(Params, UnknownMaterialListsTheNames) {
  expect_invalid([] { material_by_name("Steel"); }, {"'Steel'", "steel", "titanium", "aluminum", "delrin"});
  expect_invalid([] { material_by_name(""); }, {"unknown"});
}

TEST(Params, MaterialRanges) {
  const auto with = [](auto edit) {
    return [edit] {
      Material m;
      edit(m);
      m.validate();
    };
  };
  expect_invalid(with([](Material& m) { m.E = 0; }), {"E = 0 GPa", "[1e-06, 10000] GPa"});
  expect_invalid(with([](Material& m) { m.E = 2e13; }), {"E = 20000 GPa"});
  expect_invalid(with([](Material& m) { m.E = kNaN; }), {"E = nan"});
  expect_invalid(with([](Material& m) { m.nu = 0.5; }), {"nu = 0.5", "(-1, 0.5)"});
  expect_invalid(with([](Material& m) { m.nu = -1; }), {"nu = -1", "(-1, 0.5)"});
  expect_invalid(with([](Material& m) { m.nu = kNaN; }), {"nu = nan"});
  expect_invalid(with([](Material& m) { m.density = -1; }), {"density = -1 kg/m^3", "[0, 100000]"});
  expect_invalid(with([](Material& m) { m.density = kInf; }), {"density = inf"});
  EXPECT_NO_THROW(with([](Material& m) {
    m.nu = -0.99;
    m.density = 0;
  })());
}

// Strengths (MODEL.md §8): every standard grade valid, ordered, and the checks name the value.
TEST(Params, MaterialStrengths) {
  for (const Material& m : standard_materials()) {
    EXPECT_NO_THROW(m.validate()) << m.name;
    EXPECT_GT(m.yield, 0) << m.name;
    EXPECT_LE(m.yield, m.ultimate) << m.name;
    EXPECT_LE(m.endurance, m.ultimate) << m.name;
    EXPECT_LT(m.yield / m.E, 0.03) << m.name;  // yield strain of a real material, not a unit slip
  }
  const auto with = [](auto edit) {
    return [edit] {
      Material m;
      edit(m);
      m.validate();
    };
  };
  expect_invalid(with([](Material& m) { m.yield = 0; }), {"yield strength = 0 MPa"});
  expect_invalid(with([](Material& m) { m.yield = 2000e6; }), {"yield strength = 2000 MPa", "1275] MPa"});
  expect_invalid(with([](Material& m) { m.endurance = 1300e6; }), {"endurance strength = 1300 MPa"});
  expect_invalid(with([](Material& m) { m.endurance = kNaN; }), {"endurance strength = nan"});
  expect_invalid(with([](Material& m) { m.ultimate = kInf; }), {"ultimate strength = inf"});
  expect_invalid(with([](Material& m) { m.ultimate = -1; }), {"ultimate strength = -1e-06 MPa"});
  EXPECT_NO_THROW(with([](Material& m) {
    m.yield = m.ultimate;
    m.endurance = m.ultimate;
  })());
}

TEST(Params, KneeGeometryRanges) {
  const auto with = [](auto edit) {
    return [edit] {
      KneeGeometry g;
      edit(g);
      g.validate();
    };
  };
  expect_invalid(with([](KneeGeometry& g) { g.r1 = 0; }), {"r1 = 0 mm", "[1, 100] mm"});
  expect_invalid(with([](KneeGeometry& g) { g.r2 = 0.2; }), {"r2 = 200 mm", "[1, 100] mm"});
  expect_invalid(with([](KneeGeometry& g) { g.a = kNaN; }), {"r_maj = nan"});
  expect_invalid(with([](KneeGeometry& g) { g.b_e = 0.026; }), {"r_min = 26 mm", "[1, 25.3] mm"});
  expect_invalid(with([](KneeGeometry& g) { g.b_e = -0.001; }), {"r_min = -1 mm"});
  expect_invalid(with([](KneeGeometry& g) { g.x0 = -0.001; }), {"x0 = -1 mm", "[0, 100] mm"});
  expect_invalid(with([](KneeGeometry& g) { g.theta_t = deg_to_rad(151); }), {"theta_t = 151 deg", "[0, 150] deg"});
  expect_invalid(with([](KneeGeometry& g) { g.theta_t = kInf; }), {"theta_t = inf"});
  EXPECT_NO_THROW(with([](KneeGeometry& g) {
    g.b_e = g.a;
    g.theta_t = 0;
  })());  // circle, Model 1 all r1
}

TEST(Params, LegBodyRanges) {
  const auto with = [](auto edit) {
    return [edit] {
      LegBody b;
      edit(b);
      b.validate();
    };
  };
  expect_invalid(with([](LegBody& b) { b.m = 0; }), {"m = 0 kg", "[0.001, 100] kg"});
  expect_invalid(with([](LegBody& b) { b.m = kNaN; }), {"m = nan kg"});
  expect_invalid(with([](LegBody& b) { b.r0 = 3; }), {"r0 = 3 m", "[0.001, 2] m"});
  expect_invalid(with([](LegBody& b) { b.g = -9.81; }), {"g = -9.81 m/s^2", "[0, 100] m/s^2"});
  expect_invalid(with([](LegBody& b) { b.omega = 101; }), {"omega = 101 rad/s", "[-100, 100] rad/s"});
  expect_invalid(with([](LegBody& b) { b.omega = -kInf; }), {"omega = -inf"});
  EXPECT_NO_THROW(with([](LegBody& b) {
    b.g = 0;
    b.omega = -1;
  })());
}

TEST(Params, ThetaRangeAndMessages) {
  EXPECT_NO_THROW(validate_theta(0));
  EXPECT_NO_THROW(validate_theta(deg_to_rad(150)));
  expect_invalid([] { validate_theta(deg_to_rad(-1)); }, {"theta = -1 deg", "[0, 150] deg"});
  expect_invalid([] { validate_theta(kNaN); }, {"theta = nan deg"});
}

}  // namespace
}  // namespace kneering

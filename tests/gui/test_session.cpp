// Sessions through the window: save -> load restores every setting; a bad
// file is refused with a message and leaves the window as it was.
#include <QFile>
#include <QTemporaryDir>

#include "kneering/widgets/controls_panel.hpp"
#include "kneering/state/design_state_json.hpp"
#include "window_fixture.hpp"

using namespace kneering;
using kneering::test::WindowTest;

namespace {
state::DesignState everything_changed() {
  state::DesignState s;
  s.theta_deg = 47.5;
  s.material = "custom";
  s.custom = {150.0, 0.31, 6000.0};
  s.aspect = 3.0;
  s.h_mm = 0.8;
  s.R_mm = 90.0;
  s.knee_model = KneeModel::RollingSliding;
  s.offsets = Offsets::Kinematic;
  s.torsion = Torsion::Polar;
  s.self_weight = true;
  // The opposite of the default Jacobian, whichever it is.
  const JacobianKind other_jacobian = ShootingOptions{}.jacobian == JacobianKind::FiniteDifference
                                          ? JacobianKind::Variational
                                          : JacobianKind::FiniteDifference;
  s.solver = {Formulation::Paper, 12, 20, 1e-9, 40, other_jacobian};
  s.view = {"stress", "side", 5.0, false, false};
  s.sweep.step_deg = 5.0;
  return s;
}
}  // namespace

TEST_F(WindowTest, SessionSaveLoadRestoresEverySetting) {
  QTemporaryDir dir;
  const QString path = dir.filePath("design.kneering.json");
  const state::DesignState s = everything_changed();
  ASSERT_FALSE(s == window->state());
  window->set_state(s);
  EXPECT_TRUE(window->controls()->state() == s) << state::to_json_text(window->controls()->state());
  QString error;
  ASSERT_TRUE(window->save_session(path, &error)) << error.toStdString();

  widgets::MainWindow other(widgets::MainWindowOptions{false});
  ASSERT_TRUE(other.load_session(path, &error)) << error.toStdString();
  EXPECT_TRUE(other.state() == s) << state::to_json_text(other.state());
  EXPECT_TRUE(other.controls()->state() == s) << state::to_json_text(other.controls()->state());
}

TEST_F(WindowTest, ABadSessionFileGivesAMessageNotACrash) {
  QTemporaryDir dir;
  const state::DesignState before = window->state();
  QString error;
  EXPECT_FALSE(window->load_session(dir.filePath("missing.json"), &error));
  EXPECT_TRUE(error.contains("Cannot open")) << error.toStdString();

  const QString garbage = dir.filePath("garbage.json");
  QFile f(garbage);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(R"({"format": "kneering-session", "version": 1, "section": {"aspect": 55}})");
  f.close();
  EXPECT_FALSE(window->load_session(garbage, &error));
  EXPECT_TRUE(error.contains("b/h = 55 is out of range [1, 20]")) << error.toStdString();
  EXPECT_TRUE(window->state() == before);
  EXPECT_TRUE(window->controls()->state() == before);
}

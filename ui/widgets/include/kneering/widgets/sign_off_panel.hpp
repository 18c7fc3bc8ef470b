#pragma once
// The wearer and the tolerances (MODEL.md §9, docs/GUI.md "Sign-off"):
// height, body mass, knee scale (automatic: H / 1.645 m) and the symmetric
// tolerances on h, b, R, E and sigma_y. A dock of its own beside the Design
// controls; edits go to the main window as new subject / tolerance settings.
#include <QWidget>

#include "kneering/state/design_state.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace kneering::widgets {

class SignOffPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SignOffPanel(QWidget* parent = nullptr);
  // Shows s's subject and tolerances (no signal).
  void set_state(const state::DesignState& s);
  state::SubjectSettings subject() const;
  state::ToleranceSettings tolerances() const;
  // For tests: the field of a key (height, mass, knee_scale, tol_h, tol_b, tol_R, tol_E, tol_yield).
  QDoubleSpinBox* field(const QString& key) const;
  QCheckBox* auto_knee_scale() const { return auto_k_; }

 signals:
  void changed(kneering::state::SubjectSettings subject, kneering::state::ToleranceSettings tolerances);

 private:
  void emit_changed();
  QDoubleSpinBox *height_, *mass_, *k_, *tol_h_, *tol_b_, *tol_R_, *tol_E_, *tol_yield_;
  QCheckBox* auto_k_;
  QLabel* name_;
  std::string name_value_;
  bool updating_ = false;
};

}  // namespace kneering::widgets

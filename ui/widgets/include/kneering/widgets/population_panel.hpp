#pragma once
// The Population dock (MODEL.md §9, docs/GUI.md "Population"): load a CSV
// of subjects, review every subject with the current design and tolerances
// off the UI thread (ReviewRunner), a table of their verdicts with the
// governing subject marked; clicking a subject shows it in the window.
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "kneering/state/population.hpp"

class QLabel;
class QPushButton;
class QTableWidget;
class QTimer;

namespace kneering::widgets {

class ReviewRunner;

class PopulationPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PopulationPanel(QWidget* parent = nullptr);
  ~PopulationPanel() override;
  // Reads the file; false with *error naming the file, line and column (the panel is unchanged).
  bool load(const QString& path, QString* error);
  // Reviews the population for s (after a short pause) unless its result is the one shown or computing.
  void set_state(const state::DesignState& s);
  bool busy() const;
  const state::PopulationData* data() const { return shown_.get(); }
  QTableWidget* table() const { return table_; }
  int subject_count() const { return static_cast<int>(subjects_.size()); }
  // The line for the verdict panel: which subject governs ("" without a population).
  QString governing_note() const;

 signals:
  void subject_chosen(kneering::Subject subject);
  void population_shown();

 private:
  void open_dialog();
  void start();
  void show_data(std::shared_ptr<const state::PopulationData> d);

  ReviewRunner* runner_;
  QTimer* debounce_;
  QPushButton* open_;
  QLabel *file_, *status_;
  QTableWidget* table_;
  std::vector<SignOffSubject> subjects_;
  std::optional<state::DesignState> requested_;
  std::shared_ptr<const state::PopulationData> shown_;
  int generation_ = 0;  // bumped by load(): a result of an older population is dropped
};

}  // namespace kneering::widgets

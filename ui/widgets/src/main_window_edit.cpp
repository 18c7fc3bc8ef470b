// Main window: undo / redo of design edits, compare mode (pin as A), the
// autosave and its restore after a crash, recent motions (docs/GUI.md).
#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

#include "kneering/common/errors.hpp"
#include "kneering/state/compare.hpp"
#include "kneering/state/design_fields.hpp"
#include "kneering/widgets/controls_panel.hpp"
#include "kneering/widgets/main_window.hpp"
#include "kneering/widgets/playback.hpp"
#include "kneering/widgets/plots_view.hpp"
#include "kneering/widgets/session_io.hpp"
#include "kneering/widgets/verdict_panel.hpp"

namespace kneering::widgets {

namespace {
constexpr int kAutosaveMs = 60 * 1000;  // every minute
constexpr int kMaxRecentMotions = 8;
const char* kAutosaveFile = "autosave.kneering.json";
const char* kCleanExitFile = "clean-exit";  // written at a clean exit, removed at start

// "Change R" / "Change h, R": the table's fields that differ, derived ones
// (b, strengths of a standard grade) only when nothing else changed.
QString describe(const state::DesignState& a, const state::DesignState& b) {
  QStringList own, derived;
  for (const state::FieldSpec* f : state::changed_fields(a, b))
    (f->json.empty() ? derived : own) << QString::fromStdString(f->label);
  QStringList names = own.isEmpty() ? derived : own;
  if (names.isEmpty()) return QObject::tr("Change the design");
  if (names.size() > 3) names = names.mid(0, 3) << QStringLiteral("…");
  return QObject::tr("Change %1").arg(names.join(QStringLiteral(", ")));
}

// One design edit: the states before and after. The edits of one slider
// drag (same nonzero drag serial) merge into one step.
class DesignEdit : public QUndoCommand {
 public:
  using Apply = std::function<void(const state::DesignState&)>;
  DesignEdit(Apply apply, state::DesignState before, state::DesignState after, int drag)
      : apply_(std::move(apply)), before_(std::move(before)), after_(std::move(after)), drag_(drag) {
    setText(describe(before_, after_));
  }
  int id() const override { return drag_ != 0 ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const DesignEdit*>(other);
    if (drag_ == 0 || o->drag_ != drag_) return false;
    after_ = o->after_;
    setText(describe(before_, after_));
    return true;
  }
  void undo() override { apply_(before_); }
  void redo() override {
    if (pushed_) apply_(after_);  // the first redo is the edit itself, already shown
    pushed_ = true;
  }

 private:
  Apply apply_;
  state::DesignState before_, after_;
  int drag_;
  bool pushed_ = false;
};
}  // namespace

void MainWindow::build_edit_menu() {
  undo_ = new QUndoStack(this);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z)});
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* pin = edit->addAction(tr("&Pin as A"), this, &MainWindow::pin_design);
  pin->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
  pin->setToolTip(tr("Keep this design as A: its curves dashed, its verdict beside"));
  unpin_action_ = edit->addAction(tr("U&npin A"), this, &MainWindow::unpin_design);
  unpin_action_->setEnabled(false);
}

void MainWindow::record_edit(const state::DesignState& before, const state::DesignState& after) {
  if (!undo_ || before == after || playback_->playing()) return;
  undo_->push(new DesignEdit([this](const state::DesignState& s) { apply_history(s); }, before, after,
                             controls_->drag_serial()));
}

// An undo or redo: the design of that step; the rate and the presentation
// mode are not design edits and stay.
void MainWindow::apply_history(const state::DesignState& s) {
  state::DesignState t = s;
  t.view.presentation = state_.view.presentation;
  t.omega_rad_s = state_.omega_rad_s;
  t.alpha_rad_s2 = state_.alpha_rad_s2;
  try {
    set_state(t);
  } catch (const InvalidInput& e) {
    statusBar()->showMessage(tr("Not restored: %1").arg(QString::fromStdString(e.what())), 8000);
  }
}

void MainWindow::pin_design() { pin(state_); }

void MainWindow::pin(const state::DesignState& s) {
  pinned_ = s;
  pinned_sweep_.reset();
  if (!pin_sweeper_) {
    pin_sweeper_ = new SweepRunner(this);
    connect(pin_sweeper_, &SweepRunner::finished, this, &MainWindow::on_pinned_sweep);
    verdict_a_ = new VerdictPanel;
    verdict_a_->setObjectName("verdict_panel_a");
    verdict_a_dock_ = new QDockWidget(tr("Verdict A (pinned)"), this);
    verdict_a_dock_->setObjectName("dock_verdict_a");
    // As the Verdict dock: in a scroll area, the rows wrap and grow and the
    // dock scrolls as a whole; the two docks share the width equally.
    auto* scroll = new QScrollArea;
    scroll->setObjectName("verdict_a_scroll");
    scroll->setWidget(verdict_a_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    verdict_a_dock_->setWidget(scroll);
    verdict_a_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::RightDockWidgetArea, verdict_a_dock_);
    if (auto* v = findChild<QDockWidget*>("dock_verdict")) {
      const int width = v->width();  // the dock area keeps its width
      splitDockWidget(v, verdict_a_dock_, Qt::Horizontal);
      resizeDocks({v, verdict_a_dock_}, {width / 2, width - width / 2}, Qt::Horizontal);
    }
  }
  verdict_a_->set_state(*pinned_);
  verdict_a_dock_->show();
  pin_sweeper_->start(*pinned_);
  unpin_action_->setEnabled(true);
  statusBar()->showMessage(tr("Pinned as A: dashed “A:” curves and Verdict A; Edit → Unpin A ends it"), 8000);
  show_figure();
}

void MainWindow::unpin_design() {
  if (!pinned_) return;
  pinned_.reset();
  pinned_sweep_.reset();
  if (pin_sweeper_) pin_sweeper_->cancel();
  if (verdict_a_dock_) verdict_a_dock_->hide();
  unpin_action_->setEnabled(false);
  show_figure();
}

void MainWindow::on_pinned_sweep(SweepDataPtr d, const QString& error) {
  if (!pinned_) return;
  if (!d) {
    statusBar()->showMessage(tr("Sweep of A refused: %1").arg(error), 8000);
    return;
  }
  pinned_sweep_ = d;
  show_figure();
}

void MainWindow::show_figure() {
  if (!sweep_) return;
  FigureData f = state::sweep_figure(*sweep_);
  if (pinned_ && pinned_sweep_) {
    f = state::overlay_pinned(std::move(f), state::sweep_figure(*pinned_sweep_));
    f.title = "Current design and the pinned design A (dashed, “A:”)";
  }
  plots_->set_figure(f);
  plots_->set_marker(state_.theta_deg);
}

QString MainWindow::autosave_path() const {
  return autosave_dir_.isEmpty() ? QString() : QDir(autosave_dir_).filePath(kAutosaveFile);
}

bool MainWindow::autosave(QString* error) {
  QString ignored;
  if (autosave_dir_.isEmpty()) return false;
  return write_session(autosave_path(), state::Session{state_, pinned_}, error ? error : &ignored);
}

// After a run that did not exit cleanly (an autosave but no clean-exit
// marker), offers the autosaved session back; then saves every minute.
void MainWindow::enable_autosave(const QString& dir, AskRestore ask) {
  finish_autosave();  // a previous folder: saved and marked clean
  autosave_finished_ = false;
  autosave_dir_ = dir;
  if (autosave_dir_.isEmpty() || !QDir().mkpath(autosave_dir_)) {
    autosave_dir_.clear();
    return;
  }
  const QString clean = QDir(autosave_dir_).filePath(kCleanExitFile);
  const QFileInfo saved(autosave_path());
  if (saved.exists() && !QFile::exists(clean)) {
    const QString when = QLocale().toString(saved.lastModified(), QLocale::ShortFormat);
    const bool yes = ask ? ask(when)
                         : QMessageBox::question(this, tr("Restore session"),
                                                 tr("kneering did not exit cleanly. Restore the session "
                                                    "saved automatically at %1?")
                                                     .arg(when)) == QMessageBox::Yes;
    QString error;
    const std::optional<state::Session> s = yes ? read_session_file(saved.filePath(), &error) : std::nullopt;
    if (s) {
      set_state(s->current);
      if (s->pinned) pin(*s->pinned);
      restored_autosave_ = true;
    } else if (yes) {
      statusBar()->showMessage(tr("Autosave not restored: %1").arg(error), 8000);
    }
  }
  QFile::remove(clean);
  if (!autosave_timer_) {
    autosave_timer_ = new QTimer(this);
    autosave_timer_->setInterval(kAutosaveMs);
    connect(autosave_timer_, &QTimer::timeout, this, [this] { autosave(); });
  }
  autosave_timer_->start();
}

void MainWindow::finish_autosave() {
  if (autosave_dir_.isEmpty() || autosave_finished_) return;
  autosave_finished_ = true;
  autosave();
  QFile marker(QDir(autosave_dir_).filePath(kCleanExitFile));
  if (marker.open(QIODevice::WriteOnly)) marker.write("kneering exited cleanly\n");
}

void MainWindow::add_recent_motions_menu(QMenu* file) {
  recent_motions_menu_ = file->addMenu(tr("Recent motions"));
  if (options_.use_settings) recent_motions_ = QSettings().value("recent_motions").toStringList();
  add_recent_motion(QString());  // builds the menu
}

void MainWindow::add_recent_motion(const QString& path) {
  if (!path.isEmpty()) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    recent_motions_.removeAll(abs);
    recent_motions_.prepend(abs);
    while (recent_motions_.size() > kMaxRecentMotions) recent_motions_.removeLast();
    if (options_.use_settings) QSettings().setValue("recent_motions", recent_motions_);
  }
  recent_motions_menu_->clear();
  for (const QString& p : recent_motions_) {
    recent_motions_menu_
        ->addAction(QFileInfo(p).fileName(), this,
                    [this, p] {
                      QString error;
                      if (!open_motion(p, &error)) QMessageBox::warning(this, tr("Open motion"), error);
                    })
        ->setToolTip(p);
  }
  recent_motions_menu_->setEnabled(!recent_motions_.isEmpty());
}

}  // namespace kneering::widgets

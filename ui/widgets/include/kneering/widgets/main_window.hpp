#pragma once
// The kneering main window: the 3D view in the centre, controls, readouts and
// plots in docks, menus, status bar with solver state and sweep progress.
#include <QElapsedTimer>
#include <QImage>
#include <QMainWindow>
#include <QThread>
#include <optional>

#include "kneering/state/design_state.hpp"
#include "kneering/widgets/solve_worker.hpp"
#include "kneering/widgets/sweep_runner.hpp"

class QLabel;
class QMenu;
class QProgressBar;
class QTabBar;
class QToolButton;
class QTimer;

namespace kneering::widgets {

class ControlsPanel;
class ReadoutsPanel;
class RingView;
class PlotsView;

struct MainWindowOptions {
  bool use_settings = true;  // restore and save QSettings (window layout, last session, recent files)
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  ControlsPanel* controls() const { return controls_; }
  ReadoutsPanel* readouts() const { return readouts_; }
  RingView* ring_view() const { return view_; }
  PlotsView* plots() const { return plots_; }

  const state::DesignState& state() const { return state_; }
  // Shows s in the controls (validated: throws InvalidInput) and solves it.
  void set_state(const state::DesignState& s);
  SolveResultPtr last_good() const { return last_good_; }
  SolveResultPtr last_result() const { return last_result_; }
  state::SweepData const* sweep() const { return sweep_.get(); }
  QString status_text() const;

  // No solve pending and no sweep running, and the view and the plots show
  // the last result.
  bool idle() const;
  // Processes events until idle() and the plot marker is drawn, or timeout;
  // false on timeout.
  bool wait_until_idle(int timeout_ms);

  bool load_session(const QString& path, QString* error);
  bool save_session(const QString& path, QString* error);
  bool export_sweep_csv(const QString& path, QString* error);
  // The whole window, with the OpenGL views' framebuffers painted in.
  QImage grab_window();
  QImage grab_view();
  bool save_image(const QImage& image, const QString& path, QString* error);

 signals:
  void result_shown(kneering::widgets::SolveResultPtr result);

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void build_docks();
  void build_menus();
  void build_status_bar();
  void on_state_changed(const state::DesignState& s);
  void on_solved(SolveResultPtr r);
  void on_sweep_progress(int done, int total);
  void on_sweep_finished(SweepDataPtr d, const QString& error);
  void start_sweep();
  void show_scene();
  void mark_status_failed(bool failed);
  void move_marker();
  void restore_settings();
  void save_settings();
  void add_recent(const QString& path);
  void rebuild_recent_menu();
  void open_session_dialog();
  void save_session_dialog();
  void export_png_dialog();
  void export_csv_dialog();
  void show_model_summary();
  void show_about();

  MainWindowOptions options_;
  state::DesignState state_;
  std::optional<state::DesignState> swept_;  // the state of the last started sweep
  SolveResultPtr last_good_, last_result_;
  std::shared_ptr<const state::SweepData> sweep_;
  quint64 last_request_ = 0;
  long frames_at_result_ = 0;

  ControlsPanel* controls_;
  ReadoutsPanel* readouts_;
  RingView* view_;
  PlotsView* plots_;
  QTabBar* plot_tabs_;
  QThread solver_thread_;
  SolveWorker* worker_;
  SweepRunner* sweeper_;
  QTimer *sweep_timer_, *marker_timer_;
  QElapsedTimer marker_clock_;
  QElapsedTimer sweep_clock_;
  QLabel* status_;
  bool status_failed_ = false;
  QProgressBar* progress_;
  QToolButton* cancel_;
  QMenu* recent_menu_;
  QStringList recent_;
};

}  // namespace kneering::widgets

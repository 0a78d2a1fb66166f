#pragma once
// The viewer's window: the four panes (sagittal, frontal, transverse, free) or the free view
// alone, the playback controls (play/pause, step, the time slider with the events marked),
// the free view's φ/θ, the angle between two clicked links (live, frame by frame), and the
// File/View/Playback menus and toolbar with their shortcuts.
#include <filesystem>
#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QMainWindow>

#include "picture_saver.hpp"
#include "playback_clock.hpp"
#include "scene.hpp"

class QAction;
class QLabel;
class QTimer;
class QToolButton;

namespace kinelab_view {

class EventSlider;
class StickPane;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow();

  /// Opens a run folder or a points file (see scene_loader.hpp). Throws kinelab::Error.
  void open_target(const std::filesystem::path& target, const std::filesystem::path& model = {});
  /// Shows a scene already loaded.
  void show_scene(Scene scene);
  /// Saves what the window shows at the shown frame (.png or .svg, picture_saver.hpp): the
  /// four panes (render.four_pane) or the free view (render.stick), with the trajectories
  /// when they are on and the picked links highlighted. Throws kinelab::Error.
  void save_view(const std::filesystem::path& file);
  /// What save_view draws: the views, zooms, frame, size, trajectories and picked links.
  SavedView saved_view() const;
  /// Trajectories on or off in every pane (the View menu's check).
  void set_trajectories(bool on);
  /// Four panes (true) or the free view alone.
  void set_four_panes(bool four);

  /// Shows frame `frame` (clamped), as the slider would.
  void show_frame_of_clock(Eigen::Index frame);
  /// Picks two links named "from-to,from-to" (as two clicks would). Throws kinelab::Error.
  void pick_by_names(const std::string& pair);

  const Scene& scene() const { return scene_; }
  PlaybackClock& clock() { return *clock_; }
  StickPane* free_pane() const { return panes_[3]; }
  StickPane* pane(int i) const { return panes_[i]; }
  EventSlider* slider() const { return slider_; }
  QAction* play_action() const { return play_; }
  /// The angle shown between the two picked links, degrees (nothing until two are picked or
  /// when it is undefined in the shown frame).
  std::optional<double> shown_angle_deg() const { return angle_deg_; }
  QString angle_text() const;
  QString view_text() const;

 private:
  void build_menus();
  void show_frame(Eigen::Index frame);
  void tick();
  void pick(std::size_t link);
  void update_angle();
  void open_dialog(bool folder);
  void save_dialog(bool svg);

  Scene scene_;
  std::unique_ptr<PlaybackClock> clock_;
  StickPane* panes_[4] = {};
  QWidget* grid_ = nullptr;
  EventSlider* slider_ = nullptr;
  QLabel* time_label_ = nullptr;
  QLabel* view_label_ = nullptr;
  QLabel* angle_label_ = nullptr;
  QAction *play_ = nullptr, *four_ = nullptr, *traj_ = nullptr;
  QTimer* timer_ = nullptr;
  QElapsedTimer elapsed_;
  std::vector<std::size_t> picked_;
  std::optional<double> angle_deg_;
};

}  // namespace kinelab_view

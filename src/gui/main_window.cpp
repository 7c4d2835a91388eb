// MainWindow: actions, docks, settings, and the wiring between the Session and the widgets.
#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QtCharts/QChartView>

#include "display_panel.hpp"
#include "info_panel.hpp"
#include "plot/chart_export.hpp"
#include "plot/energy_chart.hpp"
#include "probe_dock.hpp"
#include "scene_view.hpp"
#include "session.hpp"
#include "view_export.hpp"
#if SAND_HAVE_LUA
#include "editor_window.hpp"
#endif

namespace sand::gui {

namespace {
constexpr int kMaxRecent = 8;
QDockWidget* dock(QMainWindow* w, const QString& title, const QString& name, QWidget* content,
                  Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, w);
  d->setObjectName(name);
  d->setWidget(content);
  w->addDockWidget(area, d);
  return d;
}
}  // namespace

MainWindow::MainWindow(WorkerOptions opt, QWidget* parent)
    : QMainWindow(parent), session_(new Session(opt, this)), view_(new SceneView(this)) {
  setWindowTitle(QStringLiteral("sand"));
  view_->setMailbox(&session_->mailbox());
  setCentralWidget(view_);
  createDocks();
  createActions();
#if SAND_HAVE_LUA
  editor_ = new EditorUi(this, session_, view_, opt.scripts_dir);  // editing (src/gui/edit)
  QTimer::singleShot(0, editor_, &EditorUi::offerRecovery);
  run_->setEnabled(true);
#endif

  state_label_ = new QLabel(tr("no scene"));
  time_label_ = new QLabel;
  rate_label_ = new QLabel;
  fps_label_ = new QLabel;
  cursor_label_ = new QLabel;
  for (QLabel* l : {state_label_, time_label_, rate_label_, fps_label_, cursor_label_})
    statusBar()->addPermanentWidget(l);

  connect(session_, &Session::opened, this, [this](const QString& title, int blocks, int walls) {
    setWindowTitle(QStringLiteral("%1 — sand").arg(title));
    statusBar()->showMessage(tr("Opened %1: %2 blocks, %3 walls").arg(title).arg(blocks).arg(walls),
                             5000);
    if (!pending_path_.isEmpty()) addRecent(pending_path_);
    pending_path_.clear();
    info_->clearUnstable();
    view_->setHighlighted(-1);
    tracked_ = -1;
    history_.clear();
    for (QAction* a : {run_, step_, advance_, reset_}) a->setEnabled(true);
  });
  connect(session_, &Session::failed, this, &MainWindow::warn);
  connect(session_, &Session::runningChanged, this, &MainWindow::onRunning);
  connect(session_, &Session::unstable, this, &MainWindow::onUnstable);
  connect(session_, &Session::scriptOutput, this,
          [this](const QString& line) { statusBar()->showMessage(line, 5000); });
  connect(view_, &SceneView::frameArrived, this, &MainWindow::onFrame);
  connect(view_, &SceneView::trackRequested, this,
          [this](int id) { tracked_ = id, panel_serial_ = 0; });
  connect(view_, &SceneView::deleteBlockRequested, session_, &Session::removeBlock);
  connect(view_, &SceneView::deleteWallRequested, session_, &Session::removeWall);
  connect(view_, &SceneView::selectionChanged, this, [this](int b, int w) {
    selected_block_ = b, selected_wall_ = w;
    delete_->setEnabled(b >= 0 || w >= 0);
    if (b >= 0)
      statusBar()->showMessage(tr("Block %1 selected and tracked (Delete removes it)").arg(b),
                               4000);
    else if (w >= 0)
      statusBar()->showMessage(tr("Wall %1 selected (Delete removes it)").arg(w), 4000);
  });
  connect(view_, &SceneView::cursorMoved, this, [this](double x, double y) {
    cursor_label_->setText(QStringLiteral("x %1  y %2 m").arg(x, 0, 'g', 5).arg(y, 0, 'g', 5));
  });
  panel_timer_ = new QTimer(this);
  panel_timer_->setInterval(100);  // panels at 10 Hz, the chart at 2 Hz
  connect(panel_timer_, &QTimer::timeout, this, &MainWindow::refreshPanels);
  panel_timer_->start();
  readSettings();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);    // side panels full height,
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);  // the plot under the view
  info_ = new InfoPanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(info_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(info_->minimumWidth() + 20);
  dock(this, tr("Run"), QStringLiteral("run-dock"), scroll, Qt::RightDockWidgetArea);
  display_ = new DisplayPanel;
  dock(this, tr("Display"), QStringLiteral("display-dock"), display_, Qt::LeftDockWidgetArea);
  chart_ = new sand::plot::EnergyChart;
  chart_->setTitle(QString());  // the dock says what it is
  chart_->setMargins(QMargins(2, 2, 2, 2));
  chart_->legend()->setAlignment(Qt::AlignRight);
  auto* cv = new QChartView(chart_);
  cv->setRenderHint(QPainter::Antialiasing);
  cv->setMinimumHeight(230);
  plot_dock_ = dock(this, tr("Energy"), QStringLiteral("plot-dock"), cv, Qt::BottomDockWidgetArea);
  probes_ = new ProbeDock;
  tabifyDockWidget(plot_dock_, dock(this, tr("Probes"), QStringLiteral("probe-dock"), probes_,
                                    Qt::BottomDockWidgetArea));
  plot_dock_->raise();
  connect(display_, &DisplayPanel::optionsChanged, view_, &SceneView::setOptions);
  connect(display_, &DisplayPanel::intervalChanged, session_, &Session::setDisplayInterval);
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName(QStringLiteral("menu-file"));
  QAction* open =
      file->addAction(tr("&Open..."), QKeySequence::Open, this, &MainWindow::chooseFile);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  file->addSeparator();
  QAction* png = file->addAction(tr("Export view as &PNG..."), QKeySequence(tr("Ctrl+E")), this,
                                 [this] { exportView(false); });
  png->setIconText(tr("Export PNG"));
  file->addAction(tr("Export view as &SVG..."), QKeySequence(tr("Ctrl+Shift+E")), this,
                  [this] { exportView(true); });
  file->addAction(tr("Export energy &plot..."), this, &MainWindow::exportPlot);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->setObjectName(QStringLiteral("menu-edit"));
  delete_ =
      edit->addAction(tr("&Delete selected block or wall"), this, &MainWindow::deleteSelected);
  delete_->setEnabled(false);

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->setObjectName(QStringLiteral("menu-run"));
  run_ = run->addAction(tr("&Run"), QKeySequence(Qt::Key_F5), this, [this] {
#if SAND_HAVE_LUA
    if (editor_ && editor_->isEditing()) return editor_->runScene();  // a copy of the edited scene
#endif
    session_->run();
  });
  pause_ = run->addAction(tr("&Pause"), QKeySequence(Qt::Key_F6), session_, &Session::pause);
  step_ = run->addAction(tr("&Step (one step)"), QKeySequence(Qt::Key_F10), this,
                         [this] { session_->step(1); });
  advance_ = run->addAction(tr("&Advance one refresh (K steps)"), QKeySequence(Qt::Key_F11), this,
                            [this] { session_->step(display_->interval()); });
  reset_ = run->addAction(tr("Rese&t"), QKeySequence(tr("Ctrl+R")), session_, &Session::reset);
  auto* toggle = new QAction(tr("Run/Pause"), this);
  toggle->setShortcut(QKeySequence(Qt::Key_Space));
  connect(toggle, &QAction::triggered, this,
          [this] { session_->running() ? session_->pause() : run_->trigger(); });
  addAction(toggle);
  for (QAction* a : {run_, pause_, step_, advance_, reset_}) a->setEnabled(false);
  step_->setIconText(tr("Step"));
  advance_->setIconText(tr("Step K"));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName(QStringLiteral("menu-view"));
  QAction* fit = view->addAction(tr("&Fit to view"), QKeySequence(tr("F")), view_, &SceneView::fit);
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QToolBar* bar = addToolBar(tr("Run"));
  bar->setObjectName(QStringLiteral("run-toolbar"));
  for (QAction* a : {open, run_, pause_, step_, advance_, reset_, fit, png}) bar->addAction(a);
}

void MainWindow::chooseFile() {
  QSettings s;
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open a scene"), s.value("dir/open").toString(),
                                   tr("Scenes (*.lua *.sandck);;All files (*)"));
  if (path.isEmpty()) return;
  s.setValue("dir/open", QFileInfo(path).absolutePath());
  openFile(path);
}

void MainWindow::openFile(const QString& path) {
#if SAND_HAVE_LUA
  if (editor_ && editor_->openFile(path)) return addRecent(QFileInfo(path).absoluteFilePath());
#endif
  pending_path_ = QFileInfo(path).absoluteFilePath();
  statusBar()->showMessage(tr("Opening %1...").arg(path));
  session_->open(path);
}

void MainWindow::openScene(std::shared_ptr<const dem::Scene> scene, const QString& title) {
  pending_path_.clear();
#if SAND_HAVE_LUA
  if (editor_) editor_->showRun();
#endif
  session_->open(std::move(scene), title);
}

void MainWindow::addRecent(const QString& path) {
  QSettings s;
  QStringList list = s.value("recent").toStringList();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > kMaxRecent) list.removeLast();
  s.setValue("recent", list);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList list = QSettings().value("recent").toStringList();
  for (int i = 0; i < list.size(); ++i) {
    QAction* a = recent_menu_->addAction(
        QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(list[i]).fileName()), this,
        [this, p = list[i]] { openFile(p); });
    a->setToolTip(list[i]);
    a->setStatusTip(list[i]);
  }
  recent_menu_->setEnabled(!list.isEmpty());
}

void MainWindow::readSettings() {
  QSettings s;
  resize(1280, 900);
  restoreGeometry(s.value("window/geometry").toByteArray());
  restoreState(s.value("window/state").toByteArray());
  DrawOptions o;
  o.walls = s.value("view/walls", o.walls).toBool();
  o.blocks = s.value("view/blocks", o.blocks).toBool();
  o.orientation = s.value("view/orientation", o.orientation).toBool();
  o.links = s.value("view/links", o.links).toBool();
  o.force_chains = s.value("view/force_chains", o.force_chains).toBool();
  o.velocities = s.value("view/velocities", o.velocities).toBool();
  o.displacements = s.value("view/displacements", o.displacements).toBool();
  o.resultants = s.value("view/resultants", o.resultants).toBool();
  o.legend = s.value("view/legend", o.legend).toBool();
  o.colour = static_cast<ColourMode>(std::clamp(s.value("view/colour", 0).toInt(), 0, 2));
  o.strata_bands = s.value("view/strata_bands", o.strata_bands).toInt();
  display_->setOptions(o);
  view_->setOptions(o);
  const int k = std::clamp(s.value("run/interval", 50).toInt(), 10, 500);
  display_->setInterval(k);
  session_->setDisplayInterval(k);
  rebuildRecentMenu();
}

void MainWindow::writeSettings() const {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  const DrawOptions o = display_->options();
  s.setValue("view/walls", o.walls), s.setValue("view/blocks", o.blocks);
  s.setValue("view/orientation", o.orientation), s.setValue("view/links", o.links);
  s.setValue("view/force_chains", o.force_chains), s.setValue("view/velocities", o.velocities);
  s.setValue("view/displacements", o.displacements), s.setValue("view/resultants", o.resultants);
  s.setValue("view/legend", o.legend), s.setValue("view/colour", static_cast<int>(o.colour));
  s.setValue("view/strata_bands", o.strata_bands);
  s.setValue("run/interval", display_->interval());
}

void MainWindow::closeEvent(QCloseEvent* e) {
#if SAND_HAVE_LUA
  if (editor_ && !editor_->maybeClose()) return e->ignore();
  if (editor_) editor_->closed();
#endif
  writeSettings();
  e->accept();
}

void MainWindow::onFrame(const FramePtr& f) {
  shown_ = f;
  const dem::Energy& e = f->energy;
  history_.add(
      {f->time, e.kinetic, e.potential, e.strain, e.dissipated, e.boundary_work, e.removed});
  history_dirty_ = true;
  probes_->addFrame(*f, tracked_);
}

void MainWindow::refreshPanels() {
  fps_label_->setText(tr("view %1 fps").arg(view_->fps(), 0, 'f', 0));
  if (!shown_ || shown_->serial == panel_serial_) return;
  panel_serial_ = shown_->serial;
  const Frame& f = *shown_;
  info_->showFrame(f, tracked_);
  time_label_->setText(tr("t = %1 s  step %2").arg(f.time, 0, 'g', 6).arg(f.step));
  rate_label_->setText(f.running ? tr("%1 steps/s").arg(f.steps_per_second, 0, 'f', 0) : QString());
  probes_->refresh();  // draws only when visible and new values came
  if (history_dirty_ && plot_dock_->isVisible() && (++chart_tick_ % 5 == 0 || !f.running)) {
    chart_->setHistory(history_);
    history_dirty_ = false;
  }
}

void MainWindow::onRunning(bool running) {
  state_label_->setText(running ? tr("running") : tr("paused"));
  run_->setEnabled(!running);
  pause_->setEnabled(running);
  if (running) {
    info_->clearUnstable();
    view_->setHighlighted(-1);
  }
}

void MainWindow::onUnstable(const QString& message, int block, quint64 step) {
  view_->setHighlighted(block);
  QString where;
  const FramePtr f = session_->latest();
  const int k = f && block >= 0 ? f->index_of(block) : -1;
  if (k >= 0)
    where = tr("\nBlock %1 (highlighted in red) is at x = %2, y = %3 m.")
                .arg(block)
                .arg(f->x[k], 0, 'g', 6)
                .arg(f->y[k], 0, 'g', 6);
  const QString text =
      tr("The run became unstable at step %1 and was paused.\n%2%3").arg(step).arg(message, where);
  info_->showUnstable(text);
  state_label_->setText(tr("unstable"));
  statusBar()->showMessage(message);
  warn(text);
}

void MainWindow::warn(const QString& message) {
  statusBar()->showMessage(message, 10000);
  auto* box =
      new QMessageBox(QMessageBox::Warning, QStringLiteral("sand"), message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // not modal: the run and the view stay live
}

void MainWindow::exportView(bool svg) {
  if (!view_->frame()) return warn(tr("Nothing to export: open a scene first."));
  const QString filter = svg ? tr("SVG (*.svg)") : tr("PNG (*.png)");
  QString path = QFileDialog::getSaveFileName(this, tr("Export the view"), QString(), filter);
  if (path.isEmpty()) return;
  const QString ext = svg ? QStringLiteral(".svg") : QStringLiteral(".png");
  if (!path.endsWith(ext, Qt::CaseInsensitive)) path += ext;
  const bool ok =
      svg ? export_svg(path, *view_->frame(), view_->camera(), view_->options(), view_->overlay())
          : export_png(path, *view_->frame(), view_->camera(), view_->options(), view_->overlay());
  if (!ok) return warn(tr("Could not write %1").arg(path));
  statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
}

void MainWindow::exportPlot() {
  QString path = QFileDialog::getSaveFileName(this, tr("Export the energy plot"), QString(),
                                              tr("PNG (*.png);;SVG (*.svg)"));
  if (path.isEmpty()) return;
  if (!QFileInfo(path).suffix().size()) path += QStringLiteral(".png");
  chart_->setHistory(history_);
  if (!sand::plot::save_chart(*chart_, path, QSize(900, 560)))
    return warn(tr("Could not write %1").arg(path));
  statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
}

void MainWindow::deleteSelected() {
  if (selected_block_ >= 0)
    session_->removeBlock(selected_block_);
  else if (selected_wall_ >= 0)
    session_->removeWall(selected_wall_);
  view_->clearSelection();
}

}  // namespace sand::gui

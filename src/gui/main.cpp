// sand: the Qt workbench. `sand [SCENE.lua|CHECKPOINT.sandck]` opens a scene to run and watch;
// `sand --bench-view N` measures the live view with N discs.
// Without a window system (no DISPLAY / WAYLAND_DISPLAY and no headless Qt platform asked
// for) it says so, points to sand-run, and exits with status 4 before touching Qt.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench.hpp"
#include "main_window.hpp"
#include "session.hpp"
#if SAND_HAVE_LUA
#include "editor_window.hpp"
#include "script_dock.hpp"
#endif

namespace {

constexpr int kNoDisplay = 4;

std::string platform_requested(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "-platform") == 0 && i + 1 < argc) return argv[i + 1];
    if (std::strncmp(argv[i], "-platform=", 10) == 0) return argv[i] + 10;
  }
  const char* env = std::getenv("QT_QPA_PLATFORM");
  return env ? env : "";
}

bool display_available(int argc, char** argv) {
  const std::string p = platform_requested(argc, argv);
  const bool windowed = p.empty() || p.rfind("xcb", 0) == 0 || p.rfind("wayland", 0) == 0;
  if (!windowed) return true;  // offscreen, minimal, vnc, eglfs, ...: no display server needed
  auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
  };
  return set("DISPLAY") || set("WAYLAND_DISPLAY");
}

// The project's scripts/ folder (Lua `require`): beside the program or up the build tree.
QString find_scripts_dir() {
  QDir d(QCoreApplication::applicationDirPath());
  if (d.exists(QStringLiteral("../share/sand/scripts")))
    return d.absoluteFilePath(QStringLiteral("../share/sand/scripts"));
  for (int up = 0; up < 5; ++up) {
    if (d.exists(QStringLiteral("scripts"))) return d.absoluteFilePath(QStringLiteral("scripts"));
    if (!d.cdUp()) break;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  if (!display_available(argc, argv)) {
    std::fprintf(stderr,
                 "sand: no display available (neither DISPLAY nor WAYLAND_DISPLAY is set).\n"
                 "The workbench needs a window system. To run a scene without one, use sand-run:\n"
                 "    sand-run SCENE.lua --time T --out DIR\n");
    return kNoDisplay;
  }
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("SAND"));
  QApplication::setApplicationName(QStringLiteral("sand"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));

  QCommandLineParser cli;
  cli.setApplicationDescription(
      QStringLiteral("SAND workbench: open a scene, run it, watch it live."));
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addPositionalArgument(QStringLiteral("scene"),
                            QStringLiteral("A scene script (.lua) or checkpoint (.sandck)."));
  const QCommandLineOption threads(
      QStringLiteral("threads"),
      QStringLiteral(
          "Engine threads (default: all cores but one, left to the GUI; 0: OpenMP's default)."),
      QStringLiteral("N"));
  const QCommandLineOption bench(QStringLiteral("bench-view"),
                                 QStringLiteral("Benchmark the view with N discs."),
                                 QStringLiteral("N"));
  const QCommandLineOption seconds(QStringLiteral("bench-seconds"),
                                   QStringLiteral("Benchmark length (default 10)."),
                                   QStringLiteral("S"), QStringLiteral("10"));
  const QCommandLineOption bare(
      QStringLiteral("bench-bare"),
      QStringLiteral("Benchmark the view alone, without the main window."));
  const QCommandLineOption zoom(QStringLiteral("bench-zoom"),
                                QStringLiteral("Benchmark with the view fitted to the discs."));
  const QCommandLineOption keep(QStringLiteral("bench-keep"),
                                QStringLiteral("Keep the window open after the benchmark."));
  const QCommandLineOption layers(
      QStringLiteral("bench-draw"),
      QStringLiteral(
          "Extra layers: links,chains,velocities,displacements,resultants,strata,material."),
      QStringLiteral("LIST"));
  const QCommandLineOption start(QStringLiteral("run"),
                                 QStringLiteral("Start running the scene as soon as it is open."));
  const QCommandLineOption script(QStringLiteral("script"),
                                  QStringLiteral("Run a generation script on the opened scene (as "
                                                 "the Script dock's Run does: one undo step)."),
                                  QStringLiteral("FILE"));
  cli.addOptions({threads, bench, seconds, bare, zoom, keep, layers, start, script});
  cli.process(app);

  if (cli.isSet(bench)) {
    sand::gui::BenchOptions b;
    b.discs = std::max(1, cli.value(bench).toInt());
    b.seconds = cli.value(seconds).toDouble();
    b.bare = cli.isSet(bare);
    b.quit = !cli.isSet(keep);
    b.zoom = cli.isSet(zoom);
    b.threads = cli.isSet(threads) ? cli.value(threads).toInt() : 1;
    for (const QString& l : cli.value(layers).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      if (l == QLatin1String("links"))
        b.draw.links = true;
      else if (l == QLatin1String("chains"))
        b.draw.force_chains = true;
      else if (l == QLatin1String("velocities"))
        b.draw.velocities = true;
      else if (l == QLatin1String("displacements"))
        b.draw.displacements = true;
      else if (l == QLatin1String("resultants"))
        b.draw.resultants = true;
      else if (l == QLatin1String("strata"))
        b.draw.colour = sand::gui::ColourMode::Strata;
      else if (l == QLatin1String("material"))
        b.draw.colour = sand::gui::ColourMode::Material;
      else {
        std::fprintf(stderr, "sand: unknown layer '%s' in --bench-draw\n", qPrintable(l));
        return 2;
      }
    }
    return sand::gui::run_view_benchmark(b);
  }

  sand::gui::WorkerOptions wo;
  // One core stays with the GUI thread: OpenMP threads competing with it for every core slow
  // both (spinning barriers) and delay input.
  wo.threads = cli.isSet(threads) ? cli.value(threads).toInt()
                                  : std::max(1, QThread::idealThreadCount() - 1);
  wo.scripts_dir = find_scripts_dir();
  sand::gui::MainWindow w(wo);
  w.show();
  const QStringList args = cli.positionalArguments();
  if (!args.isEmpty()) w.openFile(args.front());
#if SAND_HAVE_LUA
  if (cli.isSet(script) && w.editor()) {
    w.editor()->scriptDock()->openScript(cli.value(script));
    QTimer::singleShot(0, w.editor()->scriptDock(), &sand::gui::ScriptDock::run);
  }
#endif
  if (!args.isEmpty() && cli.isSet(start)) {
#if SAND_HAVE_LUA
    if (w.editor() && w.editor()->isEditing())  // a scene opened for editing: run a copy
      QTimer::singleShot(0, w.editor(), &sand::gui::EditorUi::runScene);
    else
#endif
      QTimer::singleShot(0, w.session(), &sand::gui::Session::run);
  }
  return QApplication::exec();
}

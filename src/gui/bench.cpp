// The view benchmark: the debris-flow-like scene, the input-latency probe, fps reporting.
#include "bench.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "main_window.hpp"
#include "scene_view.hpp"
#include "session.hpp"

namespace sand::gui {

std::shared_ptr<dem::Scene> debris_scene(int n, double gate_time) {
  auto sc = std::make_shared<dem::Scene>();
  dem::Material rock;
  const double rmax = 0.005, s = 2.1 * rmax;
  const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  const int rows = (n + cols - 1) / cols;
  // Stiff enough that the weight of the column overlaps the bottom discs by a few per cent.
  rock.name = "rock", rock.density = 2650, rock.kn = std::max(2e5, 1e4 * rows), rock.friction = 0.5;
  rock.restitution = 0.3;
  sc->add_material(rock);
  const double W = cols * s, H = rows * s, h = W, top = h + 1.15 * H;
  const double slope = std::tan(30.0 * dem::kPi / 180.0);
  const double x_toe = W + h / slope, x_end = x_toe + 4.0 * W;
  dem::WallSpec ground;
  ground.kind = dem::WallKind::Polyline;
  ground.points = {{0, top}, {0, h}, {W, h}, {x_toe, 0}, {x_end, 0}, {x_end, 0.3 * W}};
  sc->add_wall(ground);
  dem::WallSpec gate;
  gate.points = {{W, h}, {W, top}};
  if (gate_time >= 0) gate.remove_at = gate_time;
  sc->add_wall(gate);
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int k = 0; k < n; ++k) {
    dem::BlockSpec b;
    // Rows staggered by half a spacing and jittered, so the columns do not stand like coins.
    const int i = k % cols, j = k / cols;
    const double stagger = (j % 2) ? 0.25 * s : -0.25 * s;
    b.position = {(i + 0.5) * s + stagger + 0.04 * s * (uniform() - 0.5), h + (j + 0.5) * s};
    b.radius = rmax * (0.8 + 0.2 * uniform());
    sc->add_block(b);
  }
  sc->settings.domain = dem::Box{{-0.5 * W, -1.0}, {x_end + W, top + W}};
  return sc;
}

namespace {

// Input latency: a thread posts a wheel event to the view every 100 ms (as input arriving from
// the window system would, whatever the GUI thread is busy with); the event filter measures
// how long each waited before the view got it.
struct Probe : QObject {
  std::mutex m;
  std::deque<qint64> posted;  // ns timestamps of wheel events not yet delivered
  QElapsedTimer clock;
  double sum_ms = 0, max_ms = 0;
  int count = 0;
  std::atomic<bool> active{false}, stop{false};
  std::thread poster;
  void start(QWidget* view) {
    clock.start();
    poster = std::thread([this, view] {
      bool in = true;
      const QPointF c(view->width() / 2.0, view->height() / 2.0);
      while (!stop) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (!active) continue;
        {
          std::lock_guard<std::mutex> lock(m);
          posted.push_back(clock.nsecsElapsed());
        }
        QCoreApplication::postEvent(
            view, new QWheelEvent(c, c, QPoint(), QPoint(0, in ? 24 : -24), Qt::NoButton,
                                  Qt::NoModifier, Qt::NoScrollPhase, false));
        in = !in;
      }
    });
  }
  ~Probe() override {
    stop = true;
    if (poster.joinable()) poster.join();
  }
  bool eventFilter(QObject*, QEvent* e) override {
    if (e->type() != QEvent::Wheel) return false;
    std::lock_guard<std::mutex> lock(m);
    if (posted.empty()) return false;
    const double ms = static_cast<double>(clock.nsecsElapsed() - posted.front()) * 1e-6;
    posted.pop_front();
    sum_ms += ms, max_ms = std::max(max_ms, ms), ++count;
    return false;
  }
};

}  // namespace

int run_view_benchmark(const BenchOptions& opt) {
  WorkerOptions wo;
  wo.threads = opt.threads;
  std::unique_ptr<MainWindow> window;
  std::unique_ptr<Session> bare_session;
  std::unique_ptr<SceneView> bare_view;
  Session* session;
  SceneView* view;
  if (opt.bare) {
    bare_session = std::make_unique<Session>(wo);
    bare_view = std::make_unique<SceneView>();
    bare_view->setMailbox(&bare_session->mailbox());
    bare_view->resize(1280, 900);
    bare_view->setWindowTitle(QStringLiteral("sand --bench-view"));
    bare_view->show();
    session = bare_session.get(), view = bare_view.get();
  } else {
    window = std::make_unique<MainWindow>(wo);
    window->resize(1280, 900);
    window->show();
    session = window->session(), view = window->view();
  }
  view->setOptions(opt.draw);
  view->setContinuousRepaint(true);
  std::printf("bench-view: building %d discs (engine threads %d)\n", opt.discs, opt.threads);
  std::fflush(stdout);
  session->setDisplayInterval(10);
  session->open(debris_scene(opt.discs), QStringLiteral("bench %1 discs").arg(opt.discs));
  QObject::connect(session, &Session::opened, session, [session] { session->run(); });

  Probe probe;
  view->installEventFilter(&probe);
  probe.start(view);
  QElapsedTimer since_start;
  bool started = false;
  std::vector<double> fps;
  quint64 paints0 = 0, frames0 = 0, steps0 = 0;
  double render0 = 0;
  QTimer report;
  int rc = 0;
  QObject::connect(&report, &QTimer::timeout, view, [&] {
    const FramePtr f = session->latest();
    if (!started) {
      if (!f || !session->running()) return;
      started = true;
      probe.active = true;
      if (opt.zoom) {  // the discs' bounding box fills the view
        dem::Box b{{f->x[0], f->y[0]}, {f->x[0], f->y[0]}};
        for (std::size_t k = 0; k < f->size(); ++k) {
          b.lo.x = std::min(b.lo.x, f->x[k] - f->radius[k]),
          b.hi.x = std::max(b.hi.x, f->x[k] + f->radius[k]);
          b.lo.y = std::min(b.lo.y, f->y[k] - f->radius[k]),
          b.hi.y = std::max(b.hi.y, f->y[k] + f->radius[k]);
        }
        Camera c = view->camera();
        c.fit(b, 0.01);
        view->setCamera(c);
      }
      since_start.start();
      paints0 = view->paints(), frames0 = view->framesShown(), steps0 = f->step,
      render0 = view->totalRenderMs();
      return;
    }
    const double t = since_start.elapsed() * 1e-3;
    fps.push_back(view->fps());
    std::printf(
        "t=%5.1f s  view %dx%d  %5.1f fps  render %5.1f ms  engine step %llu (%.0f steps/s)  sim "
        "t=%.4f s  "
        "frames shown %llu  contacts %d\n",
        t, view->width(), view->height(), view->fps(), view->lastRenderMs(),
        static_cast<unsigned long long>(f->step), f->steps_per_second, f->time,
        static_cast<unsigned long long>(view->framesShown() - frames0), f->contact_count);
    std::fflush(stdout);
    if (t < opt.seconds) return;
    report.stop();
    probe.active = false;
    const double paints = static_cast<double>(view->paints() - paints0);
    const double mean_fps = paints / t;
    const double min_fps =
        fps.size() > 1 ? *std::min_element(fps.begin() + 1, fps.end()) : mean_fps;
    std::printf(
        "bench-view summary: discs=%d path=%s window=%s%s view=%dx%d disc_radius_px=%.2f "
        "seconds=%.1f fps_mean=%.1f "
        "fps_min=%.1f render_ms_mean=%.2f input_latency_ms_mean=%.1f input_latency_ms_max=%.1f "
        "engine_steps=%llu engine_steps_per_s=%.0f frames_shown=%llu\n",
        opt.discs, "qpainter", opt.bare ? "bare" : "main", opt.zoom ? "+zoom" : "", view->width(),
        view->height(), f->radius.empty() ? 0.0 : f->radius[0] * view->camera().scale, t, mean_fps,
        min_fps, paints > 0 ? (view->totalRenderMs() - render0) / paints : 0.0,
        probe.count ? probe.sum_ms / probe.count : 0.0, probe.max_ms,
        static_cast<unsigned long long>(f->step - steps0),
        static_cast<double>(f->step - steps0) / t,
        static_cast<unsigned long long>(view->framesShown() - frames0));
    std::fflush(stdout);
    if (opt.quit) QCoreApplication::quit();
  });
  QObject::connect(session, &Session::failed, view, [&rc](const QString& m) {
    std::fprintf(stderr, "bench-view: %s\n", qPrintable(m));
    rc = 1;
    QCoreApplication::quit();
  });
  report.start(1000);
  const int r = QApplication::exec();
  view->removeEventFilter(&probe);
  return rc ? rc : r;
}

}  // namespace sand::gui

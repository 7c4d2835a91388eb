// sand-run's plots with Qt Charts, offscreen (see plots.hpp): one PNG per chart.
#include <QApplication>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "io/probe_csv.hpp"
#include "plot/chart_export.hpp"
#include "plot/line_chart.hpp"
#include "plots.hpp"
#include "probe/probe_set.hpp"
#include "simulation.hpp"
#include "world.hpp"

namespace sand::cli {

namespace {

const QSize kSize(900, 600);

// A QApplication for the charts, offscreen unless a platform is chosen.
void ensure_app() {
  if (QCoreApplication::instance()) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "sand-run";
  static char* argv[] = {name, nullptr};
  static QApplication app(argc, argv);
}

std::string save(const plot::ChartSpec& spec, const std::string& path) {
  ensure_app();
  auto chart = plot::make_line_chart(spec);
  if (!plot::save_chart(*chart, QString::fromStdString(path), kSize))
    throw std::runtime_error("cannot write " + path);
  return path;
}

plot::Curve curve(const QString& name) {
  plot::Curve c;
  c.name = name;
  return c;
}

}  // namespace

bool plots_available() {
  return true;
}

std::vector<std::string> write_probe_plots(const dem::Simulation& sim, const std::string& dir) {
  std::vector<std::string> out;
  const dem::ProbeSet* P = sim.probes();
  if (!P) return out;
  for (const dem::StationProbe& s : P->stations) {
    const QString nm = QString::fromStdString(s.spec.name);
    const std::string base = dir + "/station-" + dem::io::probe_file_stem(s.spec.name);
    plot::Curve depth = curve("depth"), passed = curve("area passed");
    for (const dem::StationSample& x : s.samples)
      depth.points.append({x.time, x.depth}), passed.points.append({x.time, x.passed_area});
    out.push_back(save(
        {"Station " + nm + ": flow depth", "time (s)", "depth along the bed normal (m)", {depth}},
        base + "-depth.png"));
    out.push_back(save({"Station " + nm + ": area (2D volume) passed",
                        "time (s)",
                        "net area passed (m^2)",
                        {passed}},
                       base + "-passed.png"));
    // Velocity profiles: up to six samples evenly spread over those with blocks in the window.
    std::vector<std::size_t> busy;
    for (std::size_t k = 0; k < s.samples.size(); ++k)
      if (s.samples[k].count > 0) busy.push_back(k);
    plot::ChartSpec prof{"Station " + nm + ": velocity profiles",
                         "mean velocity along the flow (m/s)",
                         "height above the bed (m)",
                         {}};
    const std::size_t n = std::min<std::size_t>(6, busy.size());
    for (std::size_t q = 0; q < n; ++q) {
      const dem::StationSample& x = s.samples[busy[n > 1 ? q * (busy.size() - 1) / (n - 1) : 0]];
      plot::Curve c = curve(QString("t = %1 s").arg(x.time, 0, 'g', 3));
      for (const dem::StationLayer& l : x.layers)
        if (l.count > 0) c.points.append({l.u, 0.5 * (l.z_lo + l.z_hi)});
      prof.curves.push_back(std::move(c));
    }
    out.push_back(save(prof, base + "-profile.png"));
  }
  if (!P->tracks.empty()) {
    plot::ChartSpec paths{"Tracked blocks: paths", "x (m)", "y (m)", {}};
    plot::ChartSpec speed{"Tracked blocks: speed", "time (s)", "speed (m/s)", {}};
    for (const dem::TrackProbe& t : P->tracks) {
      plot::Curve c = curve(QString("block %1").arg(t.id)), v = c;
      for (const dem::TrackSample& x : t.samples)
        c.points.append({x.x, x.y}), v.points.append({x.time, std::hypot(x.vx, x.vy)});
      paths.curves.push_back(std::move(c)), speed.curves.push_back(std::move(v));
    }
    out.push_back(save(paths, dir + "/tracks.png"));
    out.push_back(save(speed, dir + "/tracks-speed.png"));
  }
  if (P->has_front) {
    plot::Curve m = curve("main mass"),
                p = curve(QString("percentile %1").arg(P->front_spec.percentile));
    plot::Curve vm = curve("main mass"), vp = p;
    const std::vector<double> sm = dem::io::front_speed(P->fronts, true),
                              sp = dem::io::front_speed(P->fronts, false);
    for (std::size_t k = 0; k < P->fronts.size(); ++k) {
      const dem::FrontSample& f = P->fronts[k];
      m.points.append({f.time, f.main_front}), p.points.append({f.time, f.percentile_front});
      if (k > 0) vm.points.append({f.time, sm[k]}), vp.points.append({f.time, sp[k]});
    }
    out.push_back(save({"Front position", "time (s)", "front along the flow direction (m)", {m, p}},
                       dir + "/front.png"));
    out.push_back(
        save({"Front speed", "time (s)", "front speed (m/s)", {vm, vp}}, dir + "/front-speed.png"));
    plot::Curve top = curve("top"), bottom = curve("bottom"), thick = curve("thickness");
    for (const dem::DepositBin& b : dem::measure_deposit(sim.world(), P->front_spec)) {
      if (b.count == 0) continue;
      const double s = 0.5 * (b.s_lo + b.s_hi);
      top.points.append({s, b.top}), bottom.points.append({s, b.bottom}),
          thick.points.append({s, b.thickness});
    }
    out.push_back(save({"Deposit profile",
                        "distance along the flow direction (m)",
                        "across the flow (m)",
                        {top, bottom, thick}},
                       dir + "/deposit.png"));
  }
  if (P->has_segregation) {
    plot::Curve d = curve("mean y (large) - mean y (small)"), l = curve("the same within columns");
    for (const dem::SegregationSample& g : P->segregations)
      d.points.append({g.time, g.difference}), l.points.append({g.time, g.local_difference});
    out.push_back(save(
        {"Segregation (> 0: large discs above)", "time (s)", "elevation difference (m)", {d, l}},
        dir + "/segregation.png"));
  }
  return out;
}

void draw_plot(const lua::PlotRequest& req) {
  plot::ChartSpec spec;
  spec.title = QString::fromStdString(req.title);
  spec.x_label = QString::fromStdString(req.x_label);
  spec.y_label = QString::fromStdString(req.y_label);
  spec.log_x = req.log_x, spec.log_y = req.log_y;
  for (const lua::PlotSeries& s : req.series) {
    plot::Curve c = curve(QString::fromStdString(s.name));
    c.markers = s.markers;
    for (const auto& [x, y] : s.points) c.points.append({x, y});
    spec.curves.push_back(std::move(c));
  }
  save(spec, req.path);
}

}  // namespace sand::cli

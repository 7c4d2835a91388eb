// Formatting of the accuracy-cost estimate.
#include "cost_text.hpp"

#include <QStringList>

namespace sand::gui {

namespace {
QString g(double v, int digits = 2) {
  return QString::number(v, 'g', digits);
}
QString wall(const dem::CostEstimate& c) {
  return c.seconds_per_sim_second > 0 ? g(c.seconds_per_sim_second, 3) + QStringLiteral(" s")
                                      : QStringLiteral("-");
}
QString step_ms(const dem::CostEstimate& c) {
  return c.step_seconds > 0 ? g(1e3 * c.step_seconds, 3) + QStringLiteral(" ms")
                            : QStringLiteral("-");
}
const char* method_name(double v) {
  switch (static_cast<dem::SearchMethod>(static_cast<int>(v))) {
    case dem::SearchMethod::Nbs:
      return "nbs";
    case dem::SearchMethod::Grid:
      return "grid";
    case dem::SearchMethod::AllPairs:
      return "all_pairs";
  }
  return "?";
}
struct Rows {
  QStringList cells;  // "a|b|c" rows
  void add(const QStringList& r) { cells << r.join(QLatin1Char('|')); }
};
Rows rows(const dem::CostTable& t) {
  Rows r;
  r.add({QStringLiteral("dt_safety"), QStringLiteral("steps/sim s"), QStringLiteral("wall/sim s"),
         QStringLiteral("restitution"), QStringLiteral("duration"),
         QStringLiteral("run-out bias")});
  auto step_row = [&](const dem::CostEstimate& c, const QString& tag) {
    r.add({g(c.value, 3) + tag, g(c.steps_per_sim_second, 3), wall(c), g(c.restitution_error),
           g(c.duration_error), g(100 * c.runout_bias) + QStringLiteral(" %")});
  };
  step_row(t.current, QStringLiteral(" (now, ") + step_ms(t.current) + QStringLiteral("/step)"));
  for (const dem::CostEstimate& c : t.dt_options) step_row(c, {});
  r.add({QStringLiteral("search"), QStringLiteral("step time"), QStringLiteral("wall/sim s")});
  for (const dem::CostEstimate& c : t.search_options)
    r.add({QString::fromLatin1(method_name(c.value)), step_ms(c), wall(c)});
  if (!t.curvature_options.empty()) {
    r.add({QStringLiteral("max_curvature"), QStringLiteral("pieces"), QStringLiteral("deviation"),
           QStringLiteral("travel time")});
    for (const dem::CostEstimate& c : t.curvature_options)
      r.add({g(c.value, 3), QString::number(c.spline_pieces),
             g(c.spline_deviation) + QStringLiteral(" m"),
             g(100 * c.travel_error) + QStringLiteral(" %")});
  }
  return r;
}
}  // namespace

QString cost_html(const dem::CostTable& t) {
  // Narrow enough for the panel: the full figures are in cost_plain (and the tooltip).
  auto pct = [](double v) { return g(100 * v) + QStringLiteral("%"); };
  auto k = [](double v) { return v >= 1e4 ? g(v / 1e3, 3) + QStringLiteral("k") : g(v, 3); };
  QString h =
      QStringLiteral("<small>now: dt_safety %1, %2 steps per simulated s, %3 per step</small>")
          .arg(g(t.current.value, 3), k(t.current.steps_per_sim_second), step_ms(t.current));
  h += QStringLiteral(
      "<table cellspacing='0' cellpadding='1' style='font-size:small'>"
      "<tr><th>dt_safety</th><th>wall per sim s</th><th>restitution</th><th>run-out</th></tr>");
  for (const dem::CostEstimate& c : t.dt_options)
    h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td></tr>")
             .arg(g(c.value, 3), wall(c), pct(c.restitution_error), pct(c.runout_bias));
  h += QStringLiteral("<tr><th>search</th><th>per step</th><th>wall per sim s</th></tr>");
  for (const dem::CostEstimate& c : t.search_options)
    h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td></tr>")
             .arg(QString::fromLatin1(method_name(c.value)), step_ms(c), wall(c));
  if (!t.curvature_options.empty()) {
    h += QStringLiteral(
        "<tr><th>max_curv.</th><th>pieces</th><th>deviation</th><th>travel</th></tr>");
    for (const dem::CostEstimate& c : t.curvature_options)
      h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3 m</td><td>%4</td></tr>")
               .arg(g(c.value, 3), QString::number(c.spline_pieces), g(c.spline_deviation),
                    pct(c.travel_error));
  }
  h += QStringLiteral(
      "</table><small>errors: the study's reference cases (docs/accuracy-cost.md)</small>");
  return h;
}

QString cost_plain(const dem::CostTable& t) {
  QString out;
  for (const QString& row : rows(t).cells)
    out += QStringLiteral("cost: ") + QString(row).replace(QLatin1Char('|'), QStringLiteral(", ")) +
           QLatin1Char('\n');
  return out;
}

}  // namespace sand::gui

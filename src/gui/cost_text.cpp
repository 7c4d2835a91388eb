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
  QString h = QStringLiteral("<table cellspacing='0' cellpadding='1'>");
  for (const QString& row : rows(t).cells) {
    const QStringList c = row.split(QLatin1Char('|'));
    const bool head = c[0] == QLatin1String("dt_safety") || c[0] == QLatin1String("search") ||
                      c[0] == QLatin1String("max_curvature");
    h += QStringLiteral("<tr>");
    for (const QString& x : c)
      h += (head ? QStringLiteral("<th>") : QStringLiteral("<td>")) + x.toHtmlEscaped() +
           (head ? QStringLiteral("</th>") : QStringLiteral("</td>"));
    h += QStringLiteral("</tr>");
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

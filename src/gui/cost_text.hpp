// The accuracy-cost estimate of a frame (dem::CostTable) as text for the info panel: for the
// current dt_safety and its alternatives the steps per simulated second, the measured step
// time and wall time per simulated second, and the study's expected errors; the search methods'
// expected step time; the spline walls' pieces and deviation per max_curvature.
#pragma once
#include <QString>

#include "probe/cost_estimate.hpp"

namespace sand::gui {

QString cost_html(const dem::CostTable& t);   // a small HTML table (read-only display)
QString cost_plain(const dem::CostTable& t);  // the same as plain lines (tests, copy)

}  // namespace sand::gui

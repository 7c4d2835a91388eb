// accuracy_cost: what accuracy costs in time. Sweeps each accuracy knob of SAND (time step,
// search margin and method, spline cutting, damping kind), measures the error against an
// analytic solution or a fine-step run and the wall time (one thread), and writes
// OUT/accuracy-cost.md with tables and PNG charts. With --table FILE it also writes the study's
// numbers as the C++ table the engine's cost estimate reads (src/dem/probe/accuracy_table.inc).
// Usage: accuracy_cost [--out DIR] [--table FILE] [--seeds N]      (about 5-10 minutes)
#include <QApplication>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "accuracy/measure.hpp"
#include "accuracy/plot.hpp"

namespace {

const std::vector<double> kSafety = {0.02, 0.05, 0.1, 0.2, 0.3, 0.5};
const double kReferenceSafety = 0.01;  // the fine-step run-out reference
const std::vector<double> kCurvature = {0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 1.0};
const std::vector<double> kMargin = {0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0};  // x r_min

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string sci(double v) {
  return fmt("%.2e", v);
}

// Least-squares slope of log(err) against log(x), over the points above the round-off floor.
double order(const std::vector<double>& x, const std::vector<double>& err, double floor = 1e-12) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(err[k] > floor)) continue;
    const double a = std::log(x[k]), b = std::log(err[k]);
    sx += a, sy += b, sxx += a * a, sxy += a * b, ++n;
  }
  if (n < 3) return NAN;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Progress {
  double t0 = acc::wall_seconds();
  void say(const std::string& what) const {
    std::fprintf(stderr, "[%6.1f s] %s\n", acc::wall_seconds() - t0, what.c_str());
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string out = "docs", table;
  int seeds = 5;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--out" && k + 1 < argc)
      out = argv[++k];
    else if (a == "--table" && k + 1 < argc)
      table = argv[++k];
    else if (a == "--seeds" && k + 1 < argc)
      seeds = std::atoi(argv[++k]);
    else {
      std::fprintf(stderr, "usage: accuracy_cost [--out DIR] [--table FILE] [--seeds N]\n");
      return 2;
    }
  }
  if (seeds < 2) seeds = 2;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);  // Qt Charts are widgets
  Progress progress;
  std::string md;
  auto line = [&](const std::string& s = {}) { md += s + "\n"; };

  // 1. Time step.
  std::vector<acc::ImpactResult> imp, elastic;
  std::vector<acc::InclineResult> inc;
  for (double s : kSafety) {
    imp.push_back(acc::impact(s));
    elastic.push_back(acc::impact(s, 1.0));
    inc.push_back(acc::incline(s));
  }
  progress.say("impact and incline sweeps done");
  // Run-out: every seed at the reference step and at each swept step.
  std::vector<double> ref(seeds);
  std::vector<std::vector<double>> ro(kSafety.size(), std::vector<double>(seeds)), p95(ro);
  std::vector<double> ref95(seeds);
  std::vector<double> ro_seconds(kSafety.size(), 0.0), ro_steps(kSafety.size(), 0.0);
  double ref_seconds = 0.0;
  int column_blocks = 0;
  for (int k = 0; k < seeds; ++k) {
    const acc::RunoutResult r = acc::runout(100 + k, kReferenceSafety);
    ref[k] = r.runout, ref95[k] = r.p95, ref_seconds += r.seconds / seeds, column_blocks = r.blocks;
    for (std::size_t i = 0; i < kSafety.size(); ++i) {
      const acc::RunoutResult q = acc::runout(100 + k, kSafety[i]);
      ro[i][k] = q.runout, p95[i][k] = q.p95;
      ro_seconds[i] += q.seconds / seeds, ro_steps[i] = static_cast<double>(q.steps);
    }
    progress.say("run-out seed " + std::to_string(k + 1) + " of " + std::to_string(seeds) +
                 " done");
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
  };
  auto spread = [&](const std::vector<double>& v) {  // sample standard deviation
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / (v.size() - 1));
  };
  const double ref_mean = mean(ref), ref_spread = spread(ref);
  const double ref95_mean = mean(ref95), ref95_spread = spread(ref95);
  std::vector<double> ro_bias(kSafety.size()), ro_dev(kSafety.size()), ro_spread(kSafety.size());
  std::vector<double> p95_bias(kSafety.size()), p95_spread(kSafety.size());
  // The bias in units of its standard error (two independent means of `seeds` draws each):
  // below about 2, the step did not move the mean run-out by more than the seeds' scatter.
  std::vector<double> ro_z(kSafety.size()), p95_z(kSafety.size());
  for (std::size_t i = 0; i < kSafety.size(); ++i) {
    std::vector<double> d(seeds);
    for (int k = 0; k < seeds; ++k) d[k] = std::abs(ro[i][k] - ref[k]) / ref[k];
    ro_bias[i] = std::abs(mean(ro[i]) - ref_mean) / ref_mean;
    ro_dev[i] = mean(d);
    ro_spread[i] = spread(ro[i]) / ref_mean;
    p95_bias[i] = std::abs(mean(p95[i]) - ref95_mean) / ref95_mean;
    p95_spread[i] = spread(p95[i]) / ref95_mean;
    const double n = seeds, s_ro = spread(ro[i]), s_95 = spread(p95[i]);
    ro_z[i] =
        std::abs(mean(ro[i]) - ref_mean) / std::sqrt((s_ro * s_ro + ref_spread * ref_spread) / n);
    p95_z[i] = std::abs(mean(p95[i]) - ref95_mean) /
               std::sqrt((s_95 * s_95 + ref95_spread * ref95_spread) / n);
  }

  // 2. Search margin and method.
  const std::uint64_t search_steps = 6000;
  std::vector<acc::SearchRunResult> mr;
  for (double m : kMargin) mr.push_back(acc::search_run(m, dem::SearchMethod::Nbs, search_steps));
  const acc::SearchRunResult auto_margin =
      acc::search_run(-1, dem::SearchMethod::Nbs, search_steps);
  const std::vector<std::pair<std::string, dem::SearchMethod>> methods = {
      {"nbs", dem::SearchMethod::Nbs},
      {"grid", dem::SearchMethod::Grid},
      {"all_pairs", dem::SearchMethod::AllPairs}};
  std::vector<acc::SearchRunResult> sr;
  for (const auto& m : methods) sr.push_back(acc::search_run(-1, m.second, search_steps));
  progress.say("search margin and method sweeps done");

  // 3. Spline cutting.
  std::vector<acc::SplineResult> spl;
  for (double c : kCurvature) spl.push_back(acc::spline_bed(c));
  progress.say("spline sweep done");

  // 4. Damping kinds.
  const std::vector<std::pair<dem::DampingKind, double>> damps = {
      {dem::DampingKind::None, 0.0},     {dem::DampingKind::Local, 0.1},
      {dem::DampingKind::Local, 0.7},    {dem::DampingKind::Viscous, 1.0},
      {dem::DampingKind::Viscous, 10.0}, {dem::DampingKind::Adaptive, 0.5}};
  std::vector<acc::DampingResult> dr;
  for (const auto& d : damps) dr.push_back(acc::damping_case(d.first, d.second));
  progress.say("damping sweep done");

  // The report.
  const std::size_t base = 3;  // dt_safety 0.2, the default
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  line("# What accuracy costs in time");
  line();
  line("Generated by `build/bench/accuracy_cost --out docs` on " + std::string(date) +
       " (one thread; wall times are of this machine and vary by some 10-30 % between runs on a "
       "shared machine; ratios are steadier than absolute times). Each row reads: *this much "
       "accuracy costs this much time*. The default settings are `dt_safety = 0.2`, "
       "automatic margin (0.2 r_min), NBS, `max_curvature = 0.25`, no damping.");
  line();
  line("## 1. Time step (`dt_safety`)");
  line();
  line(
      "The step is `dt = dt_safety x critical step` (SCENE-API.md). The smooth single-contact "
      "cases are compared with analytic solutions: a binary impact of two equal discs "
      "(e = 0.5: restitution, and contact duration from first touch to the instant the "
      "normal force kn d + cn d' reaches zero, both interpolated between steps, against the "
      "exact clamped spring-dashpot; e = 1: the elastic rebound), and a disc "
      "rolling down a 20 degree incline (least-squares fit of the velocity) against "
      "a = 2/3 g sin 20 and against the same with the contact's compliance (lever r - delta, "
      "delta the static overlap: a = g sin / (1 + r^2 / (2 (r - delta)^2))). "
      "The contact law resolves onset and release inside the step (linear_cundall.hpp). "
      "omega*dt is that of the impact pair (omega = sqrt(kn/m_eff)); the critical step is "
      "set by the stiffest mode of a dense packing, so omega*dt of one pair is below 2 x "
      "dt_safety.");
  line();
  line(
      "| dt_safety | omega*dt | steps per impact | restitution error (e = 0.5) | elastic rebound "
      "error (e = 1) | duration error | incline vs 2/3 g sin | incline vs compliant lever | wall "
      "time, impact + incline (s) | time vs 0.2 |");
  line("|---|---|---|---|---|---|---|---|---|---|");
  for (std::size_t i = 0; i < kSafety.size(); ++i)
    line("| " + fmt("%.2f", kSafety[i]) + " | " + fmt("%.4f", imp[i].omega_dt) + " | " +
         fmt("%.0f", imp[i].steps_per_contact) + " | " + sci(imp[i].restitution_err) + " | " +
         sci(elastic[i].restitution_err) + " | " + sci(imp[i].duration_err) + " | " +
         sci(inc[i].accel_err) + " | " + sci(inc[i].accel_err_lever) + " | " +
         fmt("%.4f", imp[i].seconds + inc[i].seconds) + " | " +
         fmt("%.1fx", (imp[i].seconds + inc[i].seconds) / (imp[base].seconds + inc[base].seconds)) +
         " |");
  std::vector<double> xs(kSafety), e_rest, e_el, e_dur, e_inc, e_lev;
  for (std::size_t i = 0; i < kSafety.size(); ++i) {
    e_rest.push_back(imp[i].restitution_err), e_dur.push_back(imp[i].duration_err),
        e_inc.push_back(inc[i].accel_err);
    e_el.push_back(elastic[i].restitution_err), e_lev.push_back(inc[i].accel_err_lever);
  }
  const double p_rest = order(xs, e_rest), p_dur = order(xs, e_dur), p_el = order(xs, e_el);
  const double p_lev = order(xs, e_lev);
  line();
  line(
      "Measured convergence order (least-squares slope of log error against log dt over the "
      "points above 1e-12): restitution with a dashpot **" +
      fmt("%.2f", p_rest) + "**, contact duration **" + fmt("%.2f", p_dur) +
      "**, elastic rebound **" + fmt("%.2f", p_el) +
      "**, incline acceleration "
      "against the compliant-lever solution **" +
      fmt("%.2f", p_lev) +
      "** (NaN: fewer than three points above round-off; near 0: the error does not come from "
      "the step). The incline error against 2/3 g sin theta does not depend on the step: it is "
      "the contact's compliance (about delta/r), a property of the model and its stiffness, not "
      "of the integration; the remaining 2e-5 against the compliant-lever solution does not "
      "depend on the step either (the tangential spring's compliance and the fit window). The "
      "elastic rebound converges fast (the window-averaged law); with a dashpot the restitution "
      "and the duration are first order in dt.");
  line();
  for (std::size_t i = 0; i < kSafety.size(); ++i)
    line("- `dt_safety = " + fmt("%.2f", kSafety[i]) + "`: restitution within " +
         sci(imp[i].restitution_err) + ", duration within " + sci(imp[i].duration_err) +
         ", elastic rebound within " + sci(elastic[i].restitution_err) + " — costs " +
         fmt("%.1f", 0.2 / kSafety[i]) + "x the steps of the default (measured " +
         fmt("%.1fx", (imp[i].seconds + inc[i].seconds) / (imp[base].seconds + inc[base].seconds)) +
         " the time).");
  line();
  line("![errors against dt_safety](accuracy-cost-dt.png)");
  line();
  line("### Run-out of a small column collapse");
  line();
  line("A column of " + std::to_string(column_blocks) +
       " discs (r 4-6 mm, 0.07 x 0.14 m, dense random packing, " + std::to_string(seeds) +
       " seeds) collapses for 1 s onto a rough floor; the run-out is the "
       "front of the main mass (the largest group of blocks closer than 0.2 r_min to each other), "
       "and the 95th percentile of x + r. Reference: the "
       "same seed at `dt_safety = " +
       fmt("%.2f", kReferenceSafety) + "` (mean run-out " + fmt("%.4f", ref_mean) +
       " m, seed-to-seed spread " + fmt("%.4f", ref_spread) + " m; 95th percentile " +
       fmt("%.4f", ref95_mean) + " m, spread " + fmt("%.4f", ref95_spread) + " m; " +
       fmt("%.2f", ref_seconds) +
       " s per run). A granular collapse is chaotic: individual "
       "trajectories diverge for any change of step, so the per-seed difference does not "
       "vanish with dt; what a user needs is whether the *mean* run-out moves by more than "
       "the seed-to-seed spread.");
  line();
  line(
      "| dt_safety | mean run-out (m) | bias of the mean vs reference | bias / its std. error | "
      "mean per-seed difference | spread (std/mean) | 95th pct: bias | 95th pct: bias / std. error "
      "| "
      "95th pct: spread | wall time per run (s) | time vs 0.2 |");
  line("|---|---|---|---|---|---|---|---|---|---|---|");
  for (std::size_t i = 0; i < kSafety.size(); ++i)
    line("| " + fmt("%.2f", kSafety[i]) + " | " + fmt("%.4f", mean(ro[i])) + " | " +
         fmt("%.2f %%", 100 * ro_bias[i]) + " | " + fmt("%.1f", ro_z[i]) + " | " +
         fmt("%.2f %%", 100 * ro_dev[i]) + " | " + fmt("%.2f %%", 100 * ro_spread[i]) + " | " +
         fmt("%.2f %%", 100 * p95_bias[i]) + " | " + fmt("%.1f", p95_z[i]) + " | " +
         fmt("%.2f %%", 100 * p95_spread[i]) + " | " + fmt("%.2f", ro_seconds[i]) + " | " +
         fmt("%.1fx", ro_seconds[i] / ro_seconds[base]) + " |");
  line();
  line("Reading: a bias below about 2 standard errors is within what " + std::to_string(seeds) +
       " seeds can resolve: at that dt_safety the step does not move the mean run-out by more "
       "than the scatter between packings, and the cheaper step is the better buy. The main-mass "
       "front is a noisier statistic than the 95th percentile (a few discs joining or leaving "
       "the main group move it by centimetres).");
  line();
  for (std::size_t i = 0; i < kSafety.size(); ++i)
    line("- `dt_safety = " + fmt("%.2f", kSafety[i]) + "`: mean run-out within " +
         fmt("%.1f %%", 100 * ro_bias[i]) + " (main mass; " + fmt("%.1f", ro_z[i]) +
         " standard errors) and " + fmt("%.1f %%", 100 * p95_bias[i]) + " (95th percentile; " +
         fmt("%.1f", p95_z[i]) + ") of the fine-step run — costs " + fmt("%.2f", ro_seconds[i]) +
         " s per simulated second of this " + std::to_string(column_blocks) + "-disc scene (" +
         fmt("%.1fx", ro_seconds[i] / ro_seconds[base]) + " the default).");
  line();
  line("![run-out against dt_safety](accuracy-cost-runout.png)");
  line();

  line("## 2. Search margin and search method");
  line();
  line("A bigger collapse (" + std::to_string(mr[0].blocks) + " discs, " +
       std::to_string(search_steps) +
       " steps at dt_safety 0.2, during the fall) with NBS at each margin. The margin only decides "
       "how often the search runs and how many candidate pairs it keeps; the state hash "
       "(positions, velocities, spins, forces, contact history: `Simulation::state_hash`) "
       "after the run is the proof that results do not change.");
  line();
  line(
      "| margin / r_min | margin (m) | searches | wall time (s) | time vs automatic | state hash | "
      "same result |");
  line("|---|---|---|---|---|---|---|");
  char hbuf[32];
  auto hex = [&](std::uint64_t h) {
    std::snprintf(hbuf, sizeof hbuf, "%016llx", static_cast<unsigned long long>(h));
    return std::string(hbuf);
  };
  bool all_same = true;
  for (std::size_t i = 0; i < kMargin.size(); ++i) {
    const bool same = mr[i].hash == auto_margin.hash;
    all_same = all_same && same;
    line("| " + fmt("%.2f", kMargin[i]) + " | " + sci(mr[i].margin) + " | " +
         std::to_string(mr[i].searches) + " | " + fmt("%.3f", mr[i].seconds) + " | " +
         fmt("%.2fx", mr[i].seconds / auto_margin.seconds) + " | `" + hex(mr[i].hash) + "` | " +
         (same ? "yes" : "**no**") + " |");
  }
  line("| automatic | " + sci(auto_margin.margin) + " | " + std::to_string(auto_margin.searches) +
       " | " + fmt("%.3f", auto_margin.seconds) + " | 1.00x | `" + hex(auto_margin.hash) +
       "` | reference |");
  line();
  line(
      "The 0.20 row and the automatic row are the same setting (0.2 of the smallest radius, "
      "which the generated packing puts a little above 4 mm); the difference of their wall "
      "times is the timing noise of this shared machine.");
  line();
  line(all_same ? "Every margin gives the bit-identical state: the margin is a pure cost knob "
                  "(no accuracy is at stake), so take the fastest. (The first run of this study "
                  "found that it was not so: walls are cut into pieces no longer than a search "
                  "cell, the cell grows with the margin, and the disc-wall closest point was "
                  "computed on the piece, so its last bits depended on the cut. It is now "
                  "computed on the whole wall line, `closest_on_line_part`.)"
                : "**Some margins changed the result** (see the table): this is a bug to report.");
  line();
  line("| search method | wall time (s) | time vs nbs | state hash | same result |");
  line("|---|---|---|---|---|");
  for (std::size_t i = 0; i < methods.size(); ++i)
    line("| " + methods[i].first + " | " + fmt("%.3f", sr[i].seconds) + " | " +
         fmt("%.2fx", sr[i].seconds / sr[0].seconds) + " | `" + hex(sr[i].hash) + "` | " +
         (sr[i].hash == sr[0].hash ? "yes" : "**no**") + " |");
  line();
  for (std::size_t i = 0; i < kMargin.size(); ++i)
    line("- margin " + fmt("%.2f", kMargin[i]) +
         " r_min: " + (mr[i].hash == auto_margin.hash ? "the same result" : "a different result") +
         ", " + std::to_string(mr[i].searches) + " searches — costs " +
         fmt("%.2fx", mr[i].seconds / auto_margin.seconds) + " the time of the automatic margin.");
  line();
  line("![wall time against margin](accuracy-cost-margin.png)");
  line();

  line("## 3. Spline beds (`max_curvature`)");
  line();
  line(
      "A natural cubic spline bed through (0, 0.5), (0.4, 0.2), (0.8, 0.05), (1.2, 0), (1.6, 0) m "
      "is cut into straight pieces turning by at most `max_curvature` radians each (a minimum "
      "piece length tied to the smallest block wins). A disc (r = 10 mm, mu = 0.5, e = 0.5) "
      "starts rolling at 0.3 m/s from x = 0.1 m; its travel time to x = 1.5 m is compared with "
      "rolling without slip on the true curve (centre on the curve offset by r, "
      "3/4 m v^2 from energy). Deviation: largest distance from the true curve to the pieces, "
      "measured here by sampling the curve (the engine's own figure beside it). Discs touch the "
      "curve itself (the pieces are its search primitives and the bed polygons touch; see "
      "docs/polygon-contact.md), so for discs `max_curvature` changes the number of pieces the "
      "search handles, not the bed they roll on: the travel time should not move with it, and "
      "the deviation is what polygon blocks see.");
  line();
  line(
      "| max_curvature | pieces | deviation (m) | engine's figure (m) | travel time (s) | error vs "
      "true curve | wall time (s) |");
  line("|---|---|---|---|---|---|---|");
  std::vector<double> sp_err;
  for (std::size_t i = 0; i < kCurvature.size(); ++i) {
    const double err = std::abs(spl[i].travel - spl[i].travel_exact) / spl[i].travel_exact;
    sp_err.push_back(err);
    line("| " + fmt("%.2f", kCurvature[i]) + " | " + std::to_string(spl[i].pieces) + " | " +
         sci(spl[i].deviation) + " | " + sci(spl[i].engine_deviation) + " | " +
         fmt("%.4f", spl[i].travel) + " | " + fmt("%.2f %%", 100 * err) + " | " +
         fmt("%.3f", spl[i].seconds) + " |");
  }
  line();
  line("True-curve travel time: " + fmt("%.4f", spl[0].travel_exact) + " s.");
  for (std::size_t i = 0; i < kCurvature.size(); ++i)
    line("- `max_curvature = " + fmt("%.2f", kCurvature[i]) +
         "`: " + std::to_string(spl[i].pieces) + " pieces, within " + sci(spl[i].deviation) +
         " m of the curve, travel time off by " + fmt("%.2f %%", 100 * sp_err[i]) + " — costs " +
         fmt("%.3f", spl[i].seconds) + " s of wall time for this run.");
  line();
  line("![spline cutting](accuracy-cost-spline.png)");
  line();

  line("## 4. Damping kinds");
  line();
  line(
      "Damping trades dynamics for speed of settling. Cost: steps and wall time to settle "
      "a pile of discs (regular lattice, 0.1 m box, e = 0.7, mu = 0.5) until the kinetic "
      "energy is below 1e-6 of the potential energy released (capped at 2 s simulated). "
      "Accuracy: the error damping makes in a motion it should leave alone, a disc in free "
      "fall for 0.2 s, and how far from static equilibrium the pile ends (the residual "
      "vibration that the kinetic-energy criterion lets through) "
      "(|wall support - weight| / weight). Polygon contacts have one model "
      "(docs/polygon-contact.md), "
      "so there are no polygon variants to compare.");
  line();
  line(
      "| damping | value | free-fall error | settled | steps to settle | wall time (s) | "
      "equilibrium error at the end |");
  line("|---|---|---|---|---|---|---|");
  for (std::size_t i = 0; i < dr.size(); ++i)
    line("| " + dr[i].label + " | " + fmt("%g", damps[i].second) + " | " + sci(dr[i].fall_err) +
         " | " + (dr[i].settled ? "yes" : "no (cap)") + " | " + std::to_string(dr[i].settle_steps) +
         " | " + fmt("%.2f", dr[i].settle_seconds) + " | " + sci(dr[i].floor_err) + " |");
  line();
  for (std::size_t i = 0; i < dr.size(); ++i)
    line("- " + dr[i].label + " " + fmt("%g", damps[i].second) + ": " +
         (dr[i].settled ? "settles in " + std::to_string(dr[i].settle_steps) + " steps (" +
                              fmt("%.2f", dr[i].settle_seconds) + " s, " +
                              fmt("%.1fx", dr[i].settle_seconds / dr[0].settle_seconds) +
                              " the time of no damping)"
                        : std::string("does not settle within 2 s simulated")) +
         " — at the price of a " + fmt("%.1f %%", 100 * dr[i].fall_err) + " error in a free fall.");
  line();
  line("![damping: cost against error](accuracy-cost-damping.png)");

  // Charts.
  const std::string pre = out + "/accuracy-cost-";
  bool ok = true;
  ok &= acc::save_chart_png(
      pre + "dt.png",
      {"Error against the time step (analytic references)", "dt_safety", "relative error"},
      {{"restitution (e = 0.5)", xs, e_rest},
       {"contact duration", xs, e_dur},
       {"elastic rebound (e = 1)", xs, e_el},
       {"incline vs 2/3 g sin", xs, e_inc},
       {"incline vs compliant lever", xs, e_lev}});
  {
    std::vector<double> ts;
    for (std::size_t i = 0; i < kSafety.size(); ++i) ts.push_back(ro_seconds[i]);
    ok &= acc::save_chart_png(pre + "runout.png",
                              {"Column run-out against wall time (points: dt_safety 0.02 ... 0.5)",
                               "wall time per run (s)", "relative run-out"},
                              {{"bias of the mean", ts, ro_bias},
                               {"mean per-seed difference", ts, ro_dev},
                               {"seed-to-seed spread", ts, ro_spread},
                               {"95th percentile: bias", ts, p95_bias}});
  }
  {
    std::vector<double> ms(kMargin), t, s;
    for (const auto& r : mr)
      t.push_back(r.seconds), s.push_back(static_cast<double>(r.searches) / 1000.0);
    ok &= acc::save_chart_png(pre + "margin.png",
                              {"NBS: wall time and searches against the search margin",
                               "margin / r_min", "seconds; searches / 1000"},
                              {{"wall time (s)", ms, t}, {"searches / 1000", ms, s}});
  }
  {
    std::vector<double> cs(kCurvature), dev, pcs;
    for (const auto& r : spl) dev.push_back(r.deviation), pcs.push_back(r.pieces);
    ok &= acc::save_chart_png(
        pre + "spline.png",
        {"Spline bed: pieces, deviation and travel-time error", "max_curvature (rad per piece)",
         "value"},
        {{"pieces", cs, pcs}, {"deviation (m)", cs, dev}, {"travel-time error", cs, sp_err}});
  }
  {
    std::vector<acc::Series> ss;
    for (std::size_t i = 0; i < dr.size(); ++i)
      ss.push_back({dr[i].label + " " + fmt("%g", damps[i].second),
                    {dr[i].settle_seconds},
                    {std::max(dr[i].fall_err, 1e-16)}});
    ok &=
        acc::save_chart_png(pre + "damping.png",
                            {"Damping: wall time to settle against free-fall error (1e-16: exact)",
                             "wall time to settle (s)", "free-fall error"},
                            ss);
  }
  std::FILE* f = std::fopen((out + "/accuracy-cost.md").c_str(), "w");
  if (!f || !ok) {
    std::fprintf(stderr, "accuracy_cost: cannot write into %s\n", out.c_str());
    return 1;
  }
  std::fputs(md.c_str(), f);
  std::fclose(f);

  if (!table.empty()) {
    std::FILE* t = std::fopen(table.c_str(), "w");
    if (!t) {
      std::fprintf(stderr, "accuracy_cost: cannot write %s\n", table.c_str());
      return 1;
    }
    std::fprintf(
        t,
        "// Generated by bench/accuracy_cost --table on %s (docs/accuracy-cost.md); do not edit.\n",
        date);
    std::fprintf(
        t,
        "// dt_safety, restitution (e = 0.5), elastic rebound, contact duration, incline "
        "(compliant\n"
        "// lever), run-out bias of the mean, run-out seed-to-seed spread (all relative).\n");
    std::fprintf(t, "constexpr StepRow kStepStudy[] = {\n");
    for (std::size_t i = 0; i < kSafety.size(); ++i)
      std::fprintf(t, "    {%.3g, %.3e, %.3e, %.3e, %.3e, %.3e, %.3e},\n", kSafety[i], e_rest[i],
                   e_el[i], e_dur[i], e_lev[i], ro_bias[i], ro_spread[i]);
    std::fprintf(t, "};\n// max_curvature, deviation / bed length, travel-time error.\n");
    std::fprintf(t, "constexpr CurvatureRow kCurvatureStudy[] = {\n");
    for (std::size_t i = 0; i < kCurvature.size(); ++i)
      std::fprintf(t, "    {%.3g, %.3e, %.3e},\n", kCurvature[i], spl[i].deviation / 1.6,
                   sp_err[i]);
    std::fprintf(t, "};\n// search method, step time relative to nbs (%d discs).\n", mr[0].blocks);
    std::fprintf(t, "constexpr SearchRow kSearchStudy[] = {\n");
    for (std::size_t i = 0; i < methods.size(); ++i)
      std::fprintf(t, "    {SearchMethod::%s, %.3f},\n",
                   i == 0   ? "Nbs"
                   : i == 1 ? "Grid"
                            : "AllPairs",
                   sr[i].seconds / sr[0].seconds);
    std::fprintf(t, "};\n");
    std::fclose(t);
  }
  progress.say("wrote " + out + "/accuracy-cost.md");
  return 0;
}

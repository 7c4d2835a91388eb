// Small scenes for the GUI tests, built in C++ against dem's public model headers, plus a
// helper that waits for a frame satisfying a condition.
#pragma once
#include <QTest>
#include <functional>
#include <memory>

#include "model/scene.hpp"
#include "session.hpp"

namespace guitest {

inline dem::Material rock(double kn = 1e5, double friction = 0.5, double e = 0.5) {
  dem::Material m;
  m.name = "rock", m.density = 2000, m.kn = kn, m.friction = friction, m.restitution = e;
  return m;
}

inline int disc(dem::Scene& s, double x, double y, double r, dem::Vec2 v = {}) {
  dem::BlockSpec b;
  b.position = {x, y}, b.radius = r, b.velocity = v;
  return s.add_block(b);
}

inline int segment(dem::Scene& s, dem::Vec2 a, dem::Vec2 b) {
  dem::WallSpec w;
  w.points = {a, b};
  return s.add_wall(w);
}

// Three discs resting on a floor (wall 0) between two side walls (walls 1, 2).
inline std::shared_ptr<dem::Scene> three_discs() {
  auto s = std::make_shared<dem::Scene>();
  s->add_material(rock());
  segment(*s, {-1, 0}, {1, 0});
  segment(*s, {-1, 0}, {-1, 1});
  segment(*s, {1, 0}, {1, 1});
  for (double x : {-0.2, 0.0, 0.2}) disc(*s, x, 0.0495, 0.05);  // pressed 0.5 mm into the floor
  return s;
}

// One disc resting on a floor (wall 0): it falls when the floor goes.
inline std::shared_ptr<dem::Scene> disc_on_floor() {
  auto s = std::make_shared<dem::Scene>();
  s->add_material(rock());
  segment(*s, {-1, 0}, {1, 0});
  disc(*s, 0.0, 0.05, 0.05);
  return s;
}

// Block 1 spins absurdly fast: its rotational energy overflows and the guard stops the run
// at the first check (step 200), naming it (it is also the only block that moves).
inline std::shared_ptr<dem::Scene> runaway_spin() {
  auto s = std::make_shared<dem::Scene>();
  s->add_material(rock(1e5, 0.0, 1.0));
  s->settings.gravity = {0, 0};
  disc(*s, 0.0, 0.0, 0.05);
  dem::BlockSpec b;
  b.position = {5.0, 0.0}, b.radius = 0.05, b.velocity = {0.1, 0.0}, b.spin = 1e200;
  s->add_block(b);
  return s;
}

// One still disc of radius 1 m at the origin, no gravity, no walls.
inline std::shared_ptr<dem::Scene> unit_disc() {
  auto s = std::make_shared<dem::Scene>();
  s->add_material(rock());
  s->settings.gravity = {0, 0};
  disc(*s, 0.0, 0.0, 1.0);
  return s;
}

// Waits (processing events) until the session's latest frame satisfies `ok`.
inline bool wait_frame(const sand::gui::Session& s,
                       const std::function<bool(const sand::gui::Frame&)>& ok, int ms = 20000) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) {
    const sand::gui::FramePtr f = s.latest();
    if (f && ok(*f)) return true;
    QTest::qWait(5);
  }
  return false;
}

}  // namespace guitest

// DrawOptions: what the view draws (each layer switchable) and how blocks are coloured;
// Overlay: what the GUI adds on top of a frame (tracked block and its path, highlights).
#pragma once
#include <QPointF>
#include <vector>

#include "geometry/vec2.hpp"

namespace sand::gui {

enum class ColourMode { Speed = 0, Material = 1, Strata = 2 };

struct DrawOptions {
  bool walls = true;
  bool blocks = true;
  bool orientation = true;     // a mark from the centre along each block's angle
  bool links = false;          // contact links (centre to centre)
  bool force_chains = false;   // links with width proportional to the normal force
  bool velocities = false;     // velocity arrows
  bool displacements = false;  // line from the start position to the current one
  bool resultants = false;     // resultant force arrow at each centroid
  bool legend = true;
  ColourMode colour = ColourMode::Speed;
  int strata_bands = 8;     // stratigraphy: horizontal bands by initial height y0
  int link_budget = 60000;  // at most this many links drawn (thinned beyond it)
};

struct Overlay {
  int tracked = -1;             // block id whose path is drawn
  std::vector<dem::Vec2> path;  // m, the tracked block's positions
  int highlighted = -1;         // block id marked as the cause of an instability
  int selected_block = -1;
  int selected_wall = -1;
};

}  // namespace sand::gui

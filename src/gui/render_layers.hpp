// The layers drawn over (and besides) the blocks, shared by both render paths (internal).
#pragma once
#include <QPainter>
#include <vector>

#include "camera.hpp"
#include "draw_options.hpp"
#include "frame.hpp"
#include "palette.hpp"

namespace sand::gui::layers {

// Blocks whose disc (or bounding circle) meets the view, by index.
std::vector<int> visible_blocks(const Frame& f, const Camera& cam);
void polygons(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis,
              const Colouring& c);
void orientation_marks(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis);
int links(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o);
int force_chains(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o);
// Arrows and displacement lines are thinned to one block per few pixels.
void displacements(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis);
void velocities(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis);
void resultants(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis);
void walls(QPainter& p, const Frame& f, const Camera& cam, const Overlay& ov);
void overlay(QPainter& p, const Frame& f, const Camera& cam, const Overlay& ov);
void legend(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o,
            const Colouring& c);

}  // namespace sand::gui::layers

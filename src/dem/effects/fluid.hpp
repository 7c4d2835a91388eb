// FluidStage: a pore fluid (scene:fluid), one-way coupled. In the pipeline only when the scene
// has a fluid (density > 0).
// Each block below the free surface y = level feels
//   buoyancy  F_b = -rho_f A_sub L g: the weight of the fluid it displaces (A_sub: the area
//             below the level: the exact circular segment for a disc, the clipped polygon for
//             a polygon, whose buoyancy acts at the clipped part's centroid and so can turn it),
//   drag      F_d = -c (A_sub / A) u, u = v - v_fluid, with c by the chosen law:
//               quadratic: c = 1/2 rho_f Cd D L |u|   (D = 2 r; a polygon: the diameter of the
//                          disc of equal area); terminal speed sqrt(pi r (rho_s/rho_f - 1) g / Cd)
//               linear:    c = k mu L                 (creeping flow; terminal speed
//                          (rho_s - rho_f) pi r^2 g / (k mu))
//               combined:  the sum (terminal speed: the root of the quadratic)
//             and the submerged fraction A_sub / A scales it for a block cut by the surface.
// L is the scene's thickness. One-way: the fluid is not moved by the blocks (no pore pressure,
// no added mass, no rotational drag). The stage acts on the mid-step velocity, as damping does.
// Energy: the drag's dissipation -F_d . u counts as dissipated; the work of buoyancy and of the
// moving fluid (F_d . v_fluid) counts as boundary work, so the energy balance still closes.
#pragma once
#include <string>
#include <vector>

#include "effects/fluid_blocks.hpp"
#include "model/fluid_spec.hpp"
#include "stage.hpp"

namespace dem {

class FluidStage final : public Stage {
 public:
  explicit FluidStage(const World& w);
  const char* name() const override { return name_.c_str(); }
  const char* category() const override { return "forces"; }  // also before the first kick
  void run(World& w) override;

 private:
  FluidSpec f_;
  std::string name_;
  std::vector<double> diss_, work_;  // J per block, this step (summed in block order)
  FluidRange x4_ = nullptr;          // the four-lane loop, or nullptr: one block at a time
};

}  // namespace dem

// Damping stages (DAMP in the thesis). Each exists in the pipeline only when chosen.
// - LocalDamping (Cundall): F_i -= alpha |F_i| sign(v_i) per component, torque likewise; it
//   damps accelerating motion only and leaves steady motion (and so gravity flows) alone.
// - ViscousDamping (global): F -= c m v, torque -= c I w.
// - AdaptiveDamping (Cundall 1987): global viscous damping whose c is servo-controlled so that
//   the damping power stays at `ratio` times the rate of change of kinetic energy.
// They act on the mid-step velocity; their work is counted as dissipated energy.
#pragma once
#include <cstddef>

#include "stage.hpp"

namespace dem {

struct DampArrays;
// A damping loop over blocks [b, e) (effects/damping_blocks.hpp): scalar or four lanes, picked
// when the stage is built.
using DampRange = double (*)(const DampArrays A, double coefficient, double h, std::size_t b,
                             std::size_t e);

class LocalDamping final : public Stage {
 public:
  explicit LocalDamping(double alpha);
  const char* name() const override { return "local damping"; }
  const char* category() const override { return "effects"; }
  void run(World& w) override;

 private:
  double alpha_;
  DampRange loop_;
};

class ViscousDamping final : public Stage {
 public:
  explicit ViscousDamping(double c);
  const char* name() const override { return "viscous damping"; }
  const char* category() const override { return "effects"; }
  void run(World& w) override;

 private:
  double c_;
  DampRange loop_;
};

class AdaptiveDamping final : public Stage {
 public:
  explicit AdaptiveDamping(double ratio);
  const char* name() const override { return "adaptive damping"; }
  const char* category() const override { return "effects"; }
  void run(World& w) override;

 private:
  double ratio_;
  DampRange loop_;
};

}  // namespace dem

// Front, run-out, deposit profile and segregation: measures of the whole mass now.
// Rationale: the clarifications ask for the front of the *main mass* (the largest group of
// blocks joined by contacts) besides a percentile front, because in 2D lone discs keep
// rolling long after the mass has stopped; both are reported, so a user can say which one a
// comparison uses. Groups come from a union-find over neighbouring blocks (a cell list of its
// own): touching, or closer than FrontSpec::gap times the smaller radius (polygons: by their
// bounding circles, and by contact).
#pragma once
#include <vector>

#include "probe/probe_spec.hpp"

namespace dem {

struct World;

// Group label of every block index (0 .. groups-1) and the size of each group.
struct Groups {
  std::vector<int> label;
  std::vector<int> size;
  int largest = -1;  // label of the largest group (-1: no blocks)
};
Groups contact_groups(const World& w, double gap);

struct FrontSample {
  double time = 0.0;  // s
  double main_front =
      0.0;                 // m, leading edge (centre + radius) of the main mass along the direction
  double main_rear = 0.0;  // m, trailing edge of the main mass
  int main_count = 0;      // blocks in the main mass
  double percentile_front = 0.0;  // m, FrontSpec::percentile of the block centres are behind it
  double max_front = 0.0;         // m, leading edge of the farthest block
  int blocks = 0;
};

struct DepositBin {
  double s_lo = 0.0, s_hi = 0.0;  // m, along the direction
  int count = 0;
  double area = 0.0;       // m^2 of block cross-section
  double thickness = 0.0;  // m, top minus bottom of the blocks in the bin, across the direction
  double top = 0.0, bottom = 0.0;  // m, across the direction (direction turned +90 degrees)
};

// The frame of a front spec: unit direction, with a bin width resolved from the mean radius.
FrontSpec resolve_front(FrontSpec f, double mean_radius);
FrontSample measure_front(const World& w, const FrontSpec& f);
std::vector<DepositBin> measure_deposit(const World& w, const FrontSpec& f);

struct BandStat {
  int band = 0, count = 0;
  double mean_x = 0.0, mean_y = 0.0;  // m, now
  double y0_lo = 0.0, y0_hi = 0.0;    // m, initial heights of the band
};
struct SegregationSample {
  double time = 0.0;
  double split = 0.0;                   // m, radius above which a block is large
  int large = 0, small = 0;             // counts
  double large_y = 0.0, small_y = 0.0;  // m, mean elevation (y) of each
  double difference = 0.0;              // m, large_y - small_y
  double index = 0.0;                   // difference / standard deviation of all elevations
  // The same difference within vertical columns `column` wide (4 mean radii; the mean over
  // the columns that hold both sizes, weighted by the smaller count): free of a bed's slope,
  // which mixes height with distance along a chute.
  double local_difference = 0.0;  // m
  double column = 0.0;            // m
  std::vector<BandStat> bands;
};
double mean_radius(const World& w);
SegregationSample measure_segregation(const World& w, const SegregationSpec& s);

}  // namespace dem

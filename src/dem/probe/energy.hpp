// Energy book-keeping: kinetic (translation + rotation), potential (gravity, relative to y = 0
// along -g), strain (springs of touching contacts), and the accounts kept by the stages
// (dissipated, boundary work, removed). kinetic + potential + strain + dissipated
// - boundary_work + removed is conserved: this is how tests and users see the physics is right.
#pragma once
#include <cstddef>

namespace dem {

struct World;

struct Energy {
  double kinetic = 0.0;        // J
  double potential = 0.0;      // J
  double strain = 0.0;         // J
  double dissipated = 0.0;     // J
  double boundary_work = 0.0;  // J
  double removed = 0.0;        // J
  double total() const {
    return kinetic + potential + strain + dissipated - boundary_work + removed;
  }
};

Energy compute_energy(const World& w);
// Spring energy (J) of block pair p / wall contact k, normal and tangential.
double pair_strain(const World& w, std::size_t p);
double wall_contact_strain(const World& w, std::size_t k);
double block_energy(const World& w, std::size_t k);  // kinetic + potential of one block (J)
double max_overlap_ratio(const World& w);            // max overlap / smaller radius
int count_contacts(const World& w);
// Polygon contacts (zero without polygons): their springs' energy (J); the power their forces
// receive from moving walls (W); releasing the springs of a removed wall (counted as dissipated).
double polygon_strain(const World& w);
double polygon_wall_power(const World& w);
void release_polygon_wall(World& w, int id);
// Removes block index k (swap with the last), counting its energy (and its springs') as removed.
void remove_block_at(World& w, std::size_t k);

}  // namespace dem

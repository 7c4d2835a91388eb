// Search factory and the exact block-piece candidate test shared by all methods.
#include "search/search.hpp"

#include "geometry/closest_point.hpp"
#include "model/piece_distance.hpp"
#include "search/all_pairs.hpp"
#include "search/full_grid.hpp"
#include "search/nbs.hpp"

namespace dem {

bool near_piece(const SearchInput& in, std::size_t a, const WallPiece& p) {
  const Vec2 c{in.x[a], in.y[a]};
  const double reach = in.r[a] + in.margin;
  if (p.spline >= 0) {  // the curve is within `pad` of the piece: the cheap test first
    const double lower = norm(c - closest_on_segment(c, p.a, p.b).point) - p.pad;
    if (lower > reach) return false;
  }
  const ClosestPoint cp = closest_on_piece(in.walls->splines, p, c);
  return norm2(c - cp.point) < reach * reach;
}

std::unique_ptr<Search> make_search(SearchMethod m) {
  switch (m) {
    case SearchMethod::AllPairs:
      return std::make_unique<AllPairsSearch>();
    case SearchMethod::Grid:
      return std::make_unique<FullGridSearch>();
    case SearchMethod::Nbs:
      break;
  }
  return std::make_unique<NbsSearch>();
}

}  // namespace dem

// Explicit instantiation of every template of the core for the capacities the
// project uses (the paper's 25x25x25 with 10 particles x 8 waypoints, and an
// odd 7x5x3), so that every member function is compiled even if no test calls
// it: clang-tidy, cppcheck and -fstack-usage then see the whole core through
// this one translation unit (the core is header-only).
#include <cstdint>

#include "mpso/mpso.hpp"

namespace mpso {

using HardeningGrid = OccupancyGrid<25, 25, 25>;
using HardeningOddGrid = OccupancyGrid<7, 5, 3>;

template class OccupancyGrid<25, 25, 25>;
template class OccupancyGrid<7, 5, 3>;
template class Planner<HardeningGrid, 10, 8>;
template class Planner<HardeningOddGrid, 4, 3>;

template std::uint32_t count_blocked_cells<HardeningGrid>(const HardeningGrid&, const LatticePoint&,
                                                          const LatticePoint&, std::uint32_t);
template bool segment_free<HardeningGrid>(const HardeningGrid&, const LatticePoint&, const LatticePoint&);
template bool segment_free<HardeningGrid>(const HardeningGrid&, const Vec3&, const Vec3&);
template bool point_free<HardeningGrid>(const HardeningGrid&, const Vec3&);
template PathCost segment_cost<HardeningGrid>(const HardeningGrid&, const Vec3&, const Vec3&, std::uint32_t);
template Status check_reachable<HardeningGrid>(const HardeningGrid&, const Cell&, const Cell&,
                                              ReachScratch<HardeningGrid>&, std::uint64_t*);
template Status load_environment<HardeningGrid>(const EnvironmentSpec&, HardeningGrid&);
template std::uint32_t count_blocked_cells<HardeningOddGrid>(const HardeningOddGrid&, const LatticePoint&,
                                                             const LatticePoint&, std::uint32_t);
template Status check_reachable<HardeningOddGrid>(const HardeningOddGrid&, const Cell&, const Cell&,
                                                  ReachScratch<HardeningOddGrid>&, std::uint64_t*);

}  // namespace mpso

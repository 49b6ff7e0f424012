// One layer alone (uavplan::coarse): the exact solver on an ASCII map, rooted includes.
#include <iostream>

#include "coarse/exact.hpp"

int main() {
  const uavplan::coarse::MacroMap map = uavplan::coarse::parse_ascii_map("S..\n.X.\n..D\n");
  const uavplan::coarse::Route route = uavplan::coarse::solve_exact(map);
  std::cout << "consumer_coarse: " << route.moves() << " moves\n";
  return route.feasible && route.moves() == 4 ? 0 : 1;
}

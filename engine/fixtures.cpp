#include "blockplan/fixtures.hpp"

#include "blockplan/primitives.hpp"

namespace blockplan::fixtures {

Fixture cube_notch() {
  Fixture f;
  f.name = "cube_notch";
  f.description = "a cube in the corner notch of a plate (paper Fig. 1): removal cone = the +x+y+z octant";
  f.parts.push_back({"plate", make_cell_solid({0, 20, 40}, {0, 20, 40}, {0, 10, 30}, [](int i, int j, int k) {
                       return !(i == 1 && j == 1 && k == 1);
                     })});
  f.parts.push_back({"cube", make_box({20, 20, 10}, {40, 40, 30})});
  return f;
}

std::vector<Fixture> all() { return {cube_notch()}; }

}  // namespace blockplan::fixtures

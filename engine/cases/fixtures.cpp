#include <cmath>

#include "blockplan/cases.hpp"
#include "blockplan/primitives.hpp"

namespace blockplan::fixtures {
namespace {
constexpr int kRound = 32;  // segments of every round part
}

Case cube_notch() {
  Case c;
  c.name = "cube_notch";
  c.description = "a cube in the corner notch of a plate (paper Fig. 1): removal cone = the +x+y+z octant";
  c.parts.push_back({"plate", make_cell_solid({0, 20, 40}, {0, 20, 40}, {0, 10, 30},
                                              [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 1); })});
  c.parts.push_back({"cube", make_box({20, 20, 10}, {40, 40, 30})});
  c.liaisons = {{"plate", "cube"}};
  return c;
}

Case peg_blind_hole() {
  Case c;
  c.name = "peg_blind_hole";
  c.description = "a peg in a blind hole: 1 DOF, the +z ray";
  c.parts.push_back(
      {"block", make_prism(rectangle({0, 0}, {40, 40}), {{circle_polygon({20, 20}, 5, kRound), 5, 20}}, 0, 20)});
  c.parts.push_back({"peg", make_cylinder({20, 20, 5}, 5, 25, kRound)});
  c.liaisons = {{"block", "peg"}};
  return c;
}

Case pin_through_hole() {
  Case c;
  c.name = "pin_through_hole";
  c.description = "a pin through a plate, flush underneath: 1 DOF, the ±z line";
  c.parts.push_back(
      {"plate", make_prism(rectangle({0, 0}, {40, 40}), {{circle_polygon({20, 20}, 5, kRound), 0, 10}}, 0, 10)});
  c.parts.push_back({"pin", make_cylinder({20, 20, 0}, 5, 20, kRound)});
  c.liaisons = {{"plate", "pin"}};
  return c;
}

Case block_in_slot() {
  Case c;
  c.name = "block_in_slot";
  c.description = "a block in a slot open at both ends: 2 DOF, the fan u_y = 0, u_z >= 0";
  c.parts.push_back({"base", make_cell_solid({0, 60}, {0, 10, 30, 40}, {0, 10, 20},
                                             [](int, int j, int k) { return k == 0 || j != 1; })});
  c.parts.push_back({"block", make_box({10, 10, 10}, {50, 30, 20})});
  c.liaisons = {{"base", "block"}};
  return c;
}

Case sealed_box() {
  Case c;
  c.name = "sealed_box";
  c.description = "a block filling the sealed cavity of a box: 0 DOF, no disassembly";
  TriMesh box = make_box({0, 0, 0}, {40, 40, 40});
  TriMesh cavity = make_box({10, 10, 10}, {30, 30, 30});
  cavity.triangles.col(1).swap(cavity.triangles.col(2));  // a cavity's faces point into it
  append(box, cavity);
  c.parts.push_back({"box", box});
  c.parts.push_back({"content", make_box({10, 10, 10}, {30, 30, 30})});
  c.liaisons = {{"box", "content"}};
  return c;
}

Case sealed_box_on_plate() {
  Case c;
  c.name = "sealed_box_on_plate";
  c.description =
      "a hollow box on a plate, a cube sealed in its cavity, a lid on top: the lid and the plate come off, the box "
      "and the cube do not come apart";
  c.parts.push_back({"plate", make_box({-20, -20, 0}, {80, 80, 10})});
  TriMesh box = make_box({10, 10, 10}, {50, 50, 50});
  TriMesh cavity = make_box({20, 20, 20}, {40, 40, 40});
  cavity.triangles.col(1).swap(cavity.triangles.col(2));  // a cavity's faces point into it
  append(box, cavity);
  c.parts.push_back({"box", box});
  c.parts.push_back({"cube", make_box({24, 24, 20}, {36, 36, 32})});  // loose on the cavity's floor
  c.parts.push_back({"lid", make_box({10, 10, 50}, {50, 50, 55})});
  c.liaisons = {{"plate", "box"}, {"box", "cube"}, {"box", "lid"}};
  return c;
}

Case a_needs_b() {
  Case c;
  c.name = "a_needs_b";
  c.description = "paper Fig. 7: A inside cup B on a base; A alone is locked, {A, B} leaves upward";
  c.parts.push_back({"base", make_box({0, 0, 0}, {60, 60, 10})});
  c.parts.push_back({"A", make_box({20, 20, 10}, {40, 40, 30})});
  c.parts.push_back({"B", make_cell_solid({15, 20, 40, 45}, {15, 20, 40, 45}, {10, 30, 35},
                                          [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 0); })});
  c.liaisons = {{"base", "A"}, {"base", "B"}, {"A", "B"}};
  return c;
}

Case slab_over_part(double t, double h) {
  Case c;
  c.name = "slab_over_part";
  c.description =
      "a cube on a plate under a wide slab (thickness t, underside h above the cube's centroid): "
      "blocking fraction t/(h+t)";
  const double top = 5, centroid_z = top + 5, slab_z = centroid_z + h;
  // the slab must cover the shell band of radius h+t: half-width ≥ sqrt((h+t)² − h²)
  const double half = std::max(50.0, std::ceil(std::sqrt((h + t) * (h + t) - h * h)) + 10);
  const double lo = 50 - half - 10, hi = 50 + half + 10;
  c.parts.push_back({"plate", make_box({lo, lo, 0}, {hi, hi, top})});
  c.parts.push_back({"cube", make_box({45, 45, top}, {55, 55, top + 10})});
  c.parts.push_back({"slab", make_box({lo, lo, slab_z}, {hi, hi, slab_z + t})});
  c.liaisons = {{"plate", "cube"}};
  int k = 0;
  for (double x : {lo + 5, hi - 5})
    for (double y : {lo + 5, hi - 5}) {
      const std::string leg = "leg" + std::to_string(k++);
      c.parts.push_back({leg, make_cylinder({x, y, top}, 3, slab_z - top, kRound)});
      c.liaisons.push_back({"plate", leg});
      c.liaisons.push_back({"slab", leg});
    }
  return c;
}

Case table() {
  Case c;
  c.name = "table";
  c.description = "a table top on three legs: removing a leg leaves it on two, unstable";
  c.parts.push_back({"top", make_box({0, 0, 40}, {80, 80, 45})});
  const double legs[3][2] = {{40, 10}, {10, 70}, {70, 70}};
  for (int k = 0; k < 3; ++k) {
    const std::string leg = "leg" + std::to_string(k);
    c.parts.push_back({leg, make_cylinder({legs[k][0], legs[k][1], 0}, 4, 40, kRound)});
    c.liaisons.push_back({"top", leg});
  }
  return c;
}

Case lip_over_block() {
  Case c;
  c.name = "lip_over_block";
  c.description =
      "a block under a lip that overhangs it by 0.8 mm: straight up is blocked, tilted away is free; "
      "a 2 mm grid has no voxel centre under the overhang and lets it through";
  c.parts.push_back({"base", make_box({0, 0, 0}, {80, 40, 5})});
  c.parts.push_back({"block", make_box({10, 10, 5}, {30, 30, 25})});
  c.parts.push_back({"post", make_box({32, 10, 5}, {40, 30, 30})});
  c.parts.push_back({"lip", make_box({29.2, 10, 30}, {40, 30, 34})});
  c.liaisons = {{"base", "block"}, {"base", "post"}, {"post", "lip"}};
  return c;
}

std::vector<Case> all() {
  return {cube_notch(),     peg_blind_hole(), pin_through_hole(), block_in_slot(),      sealed_box(), a_needs_b(),
          slab_over_part(), table(),          lip_over_block(),   sealed_box_on_plate()};
}

}  // namespace blockplan::fixtures

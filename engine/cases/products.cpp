// The paper's two products, reconstructed from its description (§IV-A, Figs. 9 and 10). Their roles,
// blockers and the disassembly a person would choose are in data/<name>/README.md.
#include "blockplan/cases.hpp"
#include "blockplan/primitives.hpp"

namespace blockplan::products {
namespace {
constexpr int kRound = 32;

PrismHole round_hole(double x, double y, double r, double z_from, double z_to) {
  return {circle_polygon({x, y}, r, kRound), z_from, z_to};
}
}  // namespace

Case motor_driver() {
  Case c;
  c.name = "motor_driver";
  c.description = "a motor in an enclosure after Wang, Liu & Zhong 2005 (paper Fig. 10): 8 parts";
  // The motor axis is vertical through (70, 50); "front" is −y. A peg and a post stand in front of
  // the motor, the other peg and post π radians away about its axis.
  const double peg_r = 4, post_r = 6, cover_top = 10, lid_z = 75;
  const double front_peg[2] = {45, 12}, front_post[2] = {95, 12};
  const double back_peg[2] = {140 - front_peg[0], 100 - front_peg[1]};
  const double back_post[2] = {140 - front_post[0], 100 - front_post[1]};
  c.parts.push_back({"bottom_cover", make_prism(rectangle({0, 0}, {140, 100}),
                                                {round_hole(front_peg[0], front_peg[1], peg_r, 5, cover_top),
                                                 round_hole(front_post[0], front_post[1], post_r, 5, cover_top),
                                                 round_hole(back_peg[0], back_peg[1], peg_r, 5, cover_top),
                                                 round_hole(back_post[0], back_post[1], post_r, 5, cover_top)},
                                                0, cover_top)});
  c.parts.push_back({"top_cover", make_prism(rectangle({0, 0}, {140, 100}),
                                             {round_hole(front_post[0], front_post[1], post_r, lid_z, lid_z + 4),
                                              round_hole(back_post[0], back_post[1], post_r, lid_z, lid_z + 4)},
                                             lid_z, lid_z + 8)});
  c.parts.push_back({"motor", make_cylinder({70, 50, 15}, 20, lid_z - 15, kRound)});
  c.parts.push_back(
      {"motor_bracket", make_prism(rectangle({40, 25}, {100, 75}), {round_hole(70, 50, 20, 15, 30)}, cover_top, 30)});
  c.parts.push_back({"peg_front", make_cylinder({front_peg[0], front_peg[1], 5}, peg_r, 25, kRound)});
  c.parts.push_back({"peg_back", make_cylinder({back_peg[0], back_peg[1], 5}, peg_r, 25, kRound)});
  c.parts.push_back({"post_front", make_cylinder({front_post[0], front_post[1], 5}, post_r, lid_z - 1, kRound)});
  c.parts.push_back({"post_back", make_cylinder({back_post[0], back_post[1], 5}, post_r, lid_z - 1, kRound)});
  c.liaisons = {{"bottom_cover", "motor_bracket"},
                {"bottom_cover", "peg_front"},
                {"bottom_cover", "peg_back"},
                {"bottom_cover", "post_front"},
                {"bottom_cover", "post_back"},
                {"motor_bracket", "motor"},
                {"motor", "top_cover"},
                {"top_cover", "post_front"},
                {"top_cover", "post_back"}};
  return c;
}

Case module_box() {
  Case c;
  c.name = "module_box";
  c.description = "the paper's Module Box (Fig. 9): a case with two module groups, a bridge and an antenna";
  // open-top case, 5 mm walls and floor; its interior is x 5..155, y 5..95, z 5..50
  c.parts.push_back({"case", make_cell_solid({0, 5, 155, 160}, {0, 5, 95, 100}, {0, 5, 50},
                                             [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 1); })});
  c.parts.push_back({"lid", make_prism(rectangle({0, 0}, {160, 100}), {round_hole(80, 50, 4, 50, 55)}, 50, 55)});
  for (const auto& [side, x0] : {std::pair<std::string, double>{"a", 15}, {"b", 95}}) {
    c.parts.push_back({side + "_base", make_box({x0, 15, 5}, {x0 + 50, 85, 15})});
    c.parts.push_back({side + "_board", make_box({x0 + 5, 20, 15}, {x0 + 45, 80, 18})});
    c.parts.push_back({side + "_chip", make_box({x0 + 15, 30, 18}, {x0 + 35, 70, 24})});
  }
  c.parts.push_back({"bridge", make_box({35, 62, 24}, {125, 68, 28})});  // spans both chips
  c.parts.push_back(
      {"antenna_mount", make_prism(rectangle({70, 40}, {90, 60}), {round_hole(80, 50, 4, 10, 20)}, 5, 20)});
  c.parts.push_back({"antenna_mast", make_cylinder({80, 50, 10}, 4, 65, kRound)});  // through the lid
  c.parts.push_back({"antenna_tip", make_cylinder({80, 50, 75}, 8, 4, kRound)});
  c.liaisons = {{"case", "lid"},
                {"case", "a_base"},
                {"case", "b_base"},
                {"case", "antenna_mount"},
                {"a_base", "a_board"},
                {"a_board", "a_chip"},
                {"b_base", "b_board"},
                {"b_board", "b_chip"},
                {"a_chip", "bridge"},
                {"b_chip", "bridge"},
                {"antenna_mount", "antenna_mast"},
                {"antenna_mast", "lid"},
                {"antenna_mast", "antenna_tip"}};
  return c;
}

std::vector<Case> all() { return {motor_driver(), module_box()}; }

}  // namespace blockplan::products

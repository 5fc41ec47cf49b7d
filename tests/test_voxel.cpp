// Solid voxelisation into OctoMap trees: convergence, partition, labels, limits, determinism, export.
#include <doctest/doctest.h>
#include <octomap/ColorOcTree.h>
#include <omp.h>

#include <cmath>
#include <set>
#include <sstream>

#include "axis_runs.hpp"
#include "blockplan/error.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/voxel.hpp"
#include "support.hpp"
#include "voxel_scene_data.hpp"

namespace voxel_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

Assembly single(const TriMesh& mesh) { return make_assembly("single", Units::mm, {{"part", mesh}}); }

double volume_error(const Assembly& a, double resolution) {
  VoxelOptions o;
  o.resolution = resolution;
  return std::abs(voxelize(a, o).parts[0].relative_error());
}

/// `shape` (within ±reach) beside two cubes at ±(reach + 10) that hold the assembly's bounds centre
/// at zero, so that the grid stays where it is about the model's origin while the shape is moved
/// across it (the grid is laid about the bounds centre, VoxelScene::origin).
Assembly beside_anchors(const TriMesh& shape, double reach = 30) {
  const Vector3d far = Vector3d::Constant(reach + 10), near = Vector3d::Constant(reach + 8);
  return make_assembly("anchored", Units::mm,
                       {{"shape", shape}, {"low", make_box(-far, -near)}, {"high", make_box(near, far)}});
}

TriMesh rotated_box() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.5, Vector3d(1, 1, 0.3).normalized()).toRotationMatrix();
  pose.translation() = Vector3d(3.3, -1.7, 2.1);
  return transformed(make_box({-5, -5, -5}, {5, 5, 5}), pose);
}

std::string bytes_of(const octomap::AbstractOccupancyOcTree& tree) {
  std::ostringstream s;
  tree.writeBinaryConst(s);
  return s.str();
}

Assembly three_parts() {
  return make_assembly("three", Units::mm,
                       {{"base", make_box({0, 0, 0}, {30, 20, 4})},
                        {"block", make_box({2, 2, 4}, {14, 18, 12})},
                        {"post", make_cylinder({22, 10, 4}, 4, 16, 32)}});
}

}  // namespace

TEST_CASE("voxel volume converges to the mesh volume, error roughly halving with the voxel size") {
  // The centre rule's error has either sign and cancels between faces, so one placement can be
  // lucky. First order shows in the worst case over placements: bounded by about
  // (area · voxel / 2) / volume, and roughly halving with the voxel size.
  const TriMesh shapes[] = {make_box({0.13, 0.27, 0.41}, {10.26, 9.98, 8.79}), rotated_box(),
                            make_cylinder({0.3, 0.1, 0.2}, 5, 10, 128)};
  for (const TriMesh& shape : shapes) {
    const MassProperties m = mass_properties(shape);
    const double extent = m.bounds.sizes().maxCoeff();
    std::vector<double> worst;
    for (int across : {16, 32, 64}) {
      const double r = extent / across;
      double w = 0;
      for (int k = 0; k < 8; ++k) {  // sub-voxel shifts along a skew diagonal
        Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
        shift.translation() = r * (k / 8.0) * Vector3d(1.0, 0.618, 0.382);
        const double e = volume_error(beside_anchors(transformed(shape, shift)), r);
        CHECK(e <= 0.5 * m.area * r / m.volume);
        w = std::max(w, e);
      }
      CAPTURE(across);
      CAPTURE(w);
      if (across == 64) CHECK(w <= 0.02);
      worst.push_back(w);
    }
    CAPTURE(worst[0]);
    CAPTURE(worst[1]);
    CAPTURE(worst[2]);
    // two halvings: first order predicts a quarter; at least half of it, whatever the placement luck
    CHECK(worst[2] < 0.5 * worst[0]);
  }
}

TEST_CASE("touching parts share no voxel, and their voxels partition the occupied space") {
  // faces on voxel-centre planes (x = 10.5 with resolution 1) are the hard case for the tie rule
  const Assembly a = make_assembly("touching", Units::mm,
                                   {{"left", make_box({0.5, 0.5, 0.5}, {10.5, 8.5, 6.5})},
                                    {"right", make_box({10.5, 0.5, 0.5}, {20.5, 8.5, 6.5})},
                                    {"top", make_box({0.5, 0.5, 6.5}, {20.5, 8.5, 9.5})}});
  VoxelOptions o;
  o.resolution = 1.0;
  const VoxelScene s = voxelize(a, o);
  std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)> seen(
      [](const octomap::OcTreeKey& p, const octomap::OcTreeKey& q) {
        return std::make_tuple(p[0], p[1], p[2]) < std::make_tuple(q[0], q[1], q[2]);
      });
  std::size_t total = 0;
  for (const auto& part : s.data().parts)
    for (const auto& key : part.keys) {
      CHECK(seen.insert(key).second);
      ++total;
    }
  CHECK(s.conflicts() == 0);
  // the union is a 20 × 8 × 9 block of voxel centres, each inside exactly one part
  CHECK(total == 20 * 8 * 9);
  CHECK(s.data().parts[0].keys.size() + s.data().parts[1].keys.size() == 20 * 8 * 6);
}

TEST_CASE("a plate wider than one band of the column cutter gets exactly the voxels whose centres it holds") {
  // 700 × 700 voxel columns, turned about z so that band edges cut its triangles: the cutter works
  // in bands of 2^18 columns, and a row lost or cut twice at a band's edge shows as a voxel missing
  // or doubled against the point-in-box test of every voxel centre
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.3, Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Vector3d(0.37, -0.21, 0.13);
  const Vector3d half(350, 350, 1.5);
  const Assembly a = beside_anchors(transformed(make_box(-half, half), pose), 500);
  VoxelOptions o;
  o.resolution = 1.0;
  o.octrees = false;
  const VoxelScene s = voxelize(a, o);
  REQUIRE(s.origin.isZero());
  std::set<std::tuple<int, int, int>> keys;
  for (const auto& key : s.data().parts[0].keys) keys.insert({key[0], key[1], key[2]});
  CHECK(keys.size() == s.data().parts[0].keys.size());  // none twice
  const Box3 box = a.parts[0].mass.bounds;
  std::size_t inside = 0, missing = 0;
  auto key_of = [](double c) { return static_cast<int>(std::floor(c)) + 32768; };
  for (int kx = key_of(box.min().x()); kx <= key_of(box.max().x()); ++kx)
    for (int ky = key_of(box.min().y()); ky <= key_of(box.max().y()); ++ky)
      for (int kz = key_of(box.min().z()); kz <= key_of(box.max().z()); ++kz) {
        const Vector3d centre(kx - 32768 + 0.5, ky - 32768 + 0.5, kz - 32768 + 0.5);
        const Vector3d local = pose.inverse() * centre;
        if ((local.cwiseAbs().array() < half.array()).all()) {
          ++inside;
          missing += keys.count({kx, ky, kz}) == 0;
        }
      }
  CHECK(missing == 0);
  CHECK(inside == keys.size());
  CHECK(s.parts[0].voxel_count == inside);
  CHECK(inside > 700 * 700 * 3 * 99 / 100);
}

TEST_CASE("the labelled scene names the right part at interior points and none outside") {
  const Assembly a = three_parts();
  VoxelOptions o;
  o.resolution = 0.5;
  const VoxelScene s = voxelize(a, o);
  CHECK(s.part_at(Vector3d(15, 10, 2)) == 0);
  CHECK(s.part_at(Vector3d(8, 10, 8)) == 1);
  CHECK(s.part_at(Vector3d(22, 10, 15)) == 2);
  CHECK(s.part_at(Vector3d(22, 10, 21)) == -1);  // above the post
  CHECK(s.part_at(Vector3d(8, 10, 13)) == -1);   // above the block
  CHECK(s.part_at(Vector3d(-5, 0, 0)) == -1);    // outside everything
  CHECK(s.part_at(Vector3d(1e6, 0, 0)) == -1);   // beyond the key range
  // every voxel of every part reads back with its own label, after pruning
  for (std::size_t i = 0; i < s.parts.size(); ++i)
    for (const auto& key : s.data().parts[i].keys) REQUIRE(s.data().part_at(key) == static_cast<int>(i));
  // and sampled points match the meshes (points off the voxel centres: the voxel decides)
  int agree = 0, total = 0;
  for (double x = 0.25; x < 30; x += 1.5)
    for (double z = 0.25; z < 20; z += 1.5) {
      const Vector3d p(x, 10.25, z);
      const double r = std::hypot(x - 22, 0.25);
      if (r > 3.9 && r < 4.0) continue;  // between the 32-gon and its circumcircle
      int want = -1;
      if (p.z() < 4) want = 0;
      else if (x > 2 && x < 14 && p.z() < 12) want = 1;
      else if (r < 3.9 && p.z() < 20) want = 2;
      agree += s.part_at(p) == want;
      ++total;
    }
  CHECK(agree == total);
}

TEST_CASE("the same octrees for 1 and 2 threads") {
  const Assembly a = three_parts();
  VoxelOptions o;
  o.resolution = 0.4;
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const VoxelScene one = voxelize(a, o);
  omp_set_num_threads(2);
  const VoxelScene two = voxelize(a, o);
  omp_set_num_threads(before);
  REQUIRE(one.parts.size() == two.parts.size());
  for (std::size_t i = 0; i < one.parts.size(); ++i) {
    CHECK(one.data().parts[i].keys == two.data().parts[i].keys);
    CHECK(bytes_of(*one.data().parts[i].tree) == bytes_of(*two.data().parts[i].tree));
  }
  CHECK(one.data().labels->size() == two.data().labels->size());
  CHECK(one.voxel_count() == two.voxel_count());
}

TEST_CASE("part trees are pruned and hold exactly the part's voxels") {
  const Assembly a = single(make_box({0, 0, 0}, {16, 16, 16}));
  VoxelOptions o;
  o.resolution = 1;
  const VoxelScene s = voxelize(a, o);
  CHECK(s.data().parts[0].keys.size() == 16 * 16 * 16);
  // an aligned 16³ block prunes down to a handful of nodes
  CHECK(s.data().parts[0].tree->getNumLeafNodes() < 64);
  for (const auto& key : s.data().parts[0].keys) {
    const auto* node = s.data().parts[0].tree->search(key);
    REQUIRE(node);
    CHECK(s.data().parts[0].tree->isNodeOccupied(node));
  }
}

TEST_CASE("refusals: beyond the key range, beyond the memory budget, a part that vanishes") {
  const Assembly big = single(make_box({0, 0, 0}, {100, 100, 100}));
  VoxelOptions o;
  o.resolution = 0.001;  // 100 mm needs 100,000 keys per axis
  o.memory_budget = 64u << 20;
  try {
    voxelize(big, o);
    FAIL("no key range error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::limit);
    CHECK(e.message().find("16-bit keys") != std::string::npos);
    // about its centre (VoxelScene::origin) the box reaches 50 mm: 0.0016 mm edges would fit the
    // keys, but not the 64 MiB: what is suggested fits both
    const std::string said = "the assembly reaches 50 mm from its centre; use --resolution ";
    const std::size_t at = e.message().find(said);
    REQUIRE(at != std::string::npos);
    VoxelOptions suggested = o;
    suggested.resolution = std::stod(e.message().substr(at + said.size()));
    CHECK(suggested.resolution > 0.0016);
    CHECK_NOTHROW(voxelize(big, suggested));
  }
  o.resolution = 0.05;
  o.memory_budget = 64u << 20;
  try {
    voxelize(big, o);
    FAIL("no memory budget error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::limit);
    CHECK(e.message().find("beyond the memory budget of 64 MiB") != std::string::npos);
  }
  const Assembly thin =
      make_assembly("thin", Units::mm,
                    {{"plate", make_box({0, 0, 0}, {50, 50, 10})}, {"foil", make_box({0, 0, 10}, {50, 50, 10.2})}});
  o = {};
  o.resolution = 1;
  try {
    voxelize(thin, o);
    FAIL("no vanishing error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::input);
    CHECK(e.part() == "foil");
    CHECK(e.message().find("vanishes at resolution 1 mm") == 0);
  }
}

TEST_CASE("a part losing much of its volume is a warning") {
  const Assembly a = make_assembly("coarse", Units::mm, {{"bar", make_box({0, 0, 0}, {40, 40, 1.4})}});
  VoxelOptions o;
  o.resolution = 1;
  const VoxelScene s = voxelize(a, o);
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0].message.find("voxel volume differs") == 0);
}

TEST_CASE("export: one .bt per part and a coloured scene.ot that OctoMap reads back") {
  const Assembly a = three_parts();
  VoxelOptions o;
  o.resolution = 1;
  const VoxelScene s = voxelize(a, o);
  const auto dir = test::scratch("voxel_export");
  const auto files = write_octrees(s, a, dir);
  REQUIRE(files.size() == 4);
  CHECK(files[0] == dir / "base.bt");
  octomap::OcTree back(0.1);
  REQUIRE(back.readBinary((dir / "post.bt").string()));
  CHECK(back.getResolution() == doctest::Approx(1));
  for (const auto& key : s.data().parts[2].keys) {
    const auto* node = back.search(key);
    REQUIRE(node);
    CHECK(back.isNodeOccupied(node));
  }
  std::unique_ptr<octomap::AbstractOcTree> scene(octomap::AbstractOcTree::read((dir / "scene.ot").string()));
  REQUIRE(scene);
  auto* coloured = dynamic_cast<octomap::ColorOcTree*>(scene.get());
  REQUIRE(coloured);
  const auto* node = coloured->search(s.data().parts[1].keys.front());
  REQUIRE(node);
  const auto want = part_colour(1);
  CHECK(node->getColor() == octomap::ColorOcTreeNode::Color(want[0], want[1], want[2]));
}

TEST_CASE("trees built bottom-up equal trees built by inserting every voxel and pruning") {
  const Assembly a = three_parts();
  VoxelOptions o;
  o.resolution = 0.37;
  const VoxelScene s = voxelize(a, o);
  LabelOcTree inserted(s.resolution);
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    octomap::OcTree part(s.resolution);
    for (const auto& key : s.data().parts[i].keys) {
      part.setNodeValue(key, part.getClampingThresMaxLog(), true);
      inserted.fill(key, static_cast<PartLabel>(i + 1));
    }
    part.updateInnerOccupancy();
    part.prune();
    CHECK(part.size() == s.data().parts[i].tree->size());
    CHECK(bytes_of(part) == bytes_of(*s.data().parts[i].tree));
  }
  inserted.finish();
  CHECK(inserted.size() == s.data().labels->size());
  CHECK(inserted.getNumLeafNodes() == s.data().labels->getNumLeafNodes());
  for (auto it = inserted.begin_leafs(), end = inserted.end_leafs(); it != end; ++it) {
    const LabelNode* other = s.data().labels->search(it.getKey(), it.getDepth());
    REQUIRE(other);
    CHECK(other->label() == it->label());
  }
}

TEST_CASE(
    "the label grid holds the labelled octree's labels, overlaps included, with or without the octrees and keys") {
  // two boxes sharing one layer of 20 × 20 voxel centres (x = 19.75; a tolerated overlap of 0.7 %):
  // the first part keeps them
  const Assembly a = make_assembly("overlap", Units::mm,
                                   {{"first", make_box({-40, 0, 0}, {20, 10, 10})},
                                    {"second", make_box({19.6, 0, 0}, {60, 10, 10})},
                                    {"apart", make_cylinder({70, 5, 0}, 4, 9, 24)}});
  VoxelOptions o;
  o.resolution = 0.5;
  const VoxelScene with = voxelize(a, o);
  o.octrees = false;
  const VoxelScene without = voxelize(a, o);
  o.keep_keys = false;  // as the planner voxelises
  const VoxelScene keyless = voxelize(a, o);
  CHECK(keyless.conflicts() == 400);
  CHECK(keyless.voxel_count() == with.voxel_count());
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    CHECK(keyless.data().parts[i].keys.empty());
    CHECK(keyless.parts[i].voxel_count == with.data().parts[i].keys.size());
  }
  CHECK(keyless.memory_bytes() < without.memory_bytes());
  CHECK_THROWS_WITH_AS(write_octrees(keyless, a, test::scratch("voxel_grid_keyless")),
                       doctest::Contains("write_octrees needs the parts' keys"), Error);
  CHECK(with.conflicts() == 400);
  CHECK(without.conflicts() == 400);
  REQUIRE(with.data().labels);
  CHECK_FALSE(without.data().labels);
  for (const PartOccupancy& part : without.data().parts) CHECK_FALSE(part.tree);
  CHECK(without.memory_bytes() < with.memory_bytes());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < with.parts.size(); ++i) {
    REQUIRE(with.data().parts[i].keys == without.data().parts[i].keys);
    for (const auto& key : with.data().parts[i].keys)
      for (int a = 0; a < 3; ++a)
        for (int step : {-1, 0, 1}) {  // the voxel and its face neighbours, some empty
          octomap::OcTreeKey k = key;
          k[a] = static_cast<octomap::key_type>(k[a] + step);
          const PartLabel want = with.data().labels->label_at(k);
          REQUIRE(with.data().grid.label_at(k) == want);
          REQUIRE(without.data().grid.label_at(k) == want);
          REQUIRE(keyless.data().grid.label_at(k) == want);
          ++checked;
        }
  }
  CHECK(checked == 9 * with.voxel_count());
  CHECK(without.part_at(Vector3d(19.75, 5.25, 5.25)) == 0);  // shared: the first part's
  CHECK(without.part_at(Vector3d(20.25, 5.25, 5.25)) == 1);
  CHECK(without.part_at(Vector3d(65.25, 5.25, 5.25)) == -1);
  CHECK(without.part_at(Vector3d(70.25, 5.25, 5.25)) == 2);
  // the octree files are the same whether the scene held its trees or not
  const auto files = write_octrees(with, a, test::scratch("voxel_grid_with"));
  const auto rebuilt = write_octrees(without, a, test::scratch("voxel_grid_without"));
  REQUIRE(files.size() == rebuilt.size());
  for (std::size_t f = 0; f < files.size(); ++f) {
    CAPTURE(files[f]);
    CHECK(test::read_text(files[f]) == test::read_text(rebuilt[f]));
  }
}

/// 1.5 mm cubes 2 mm apart, to be voxelised at 0.5 mm: a 4 mm brick meets eight of them (held
/// whole); a plate beside them fills bricks of one or two labels (packed), some voxels on its edge
/// beside an empty one in their pair of codes; a block fills bricks alone (uniform).
Assembly brick_kinds() {
  std::vector<PartMesh> parts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        const Vector3d low(2.0 * i, 2.0 * j, 2.0 * k);
        parts.push_back({"cube" + std::to_string(parts.size()), make_box(low, low + Vector3d(1.5, 1.5, 1.5))});
      }
  parts.push_back({"plate", make_box({10.7, 0, 0}, {30, 20, 3.1})});  // from an odd voxel column, x = 21
  parts.push_back({"block", make_box({32, 0, 0}, {42, 10, 10})});     // 20 voxels across: whole bricks of it alone
  return make_assembly("bricks", Units::mm, parts);
}

/// brick_kinds() voxelised at 0.5 mm, the edge its bricks are laid out for.
VoxelScene voxelize_bricks(const Assembly& a) {
  VoxelOptions o;
  o.resolution = 0.5;
  return voxelize(a, o);
}

TEST_CASE(
    "bricks of one part alone hold no labels, of up to four are packed, busier ones held whole; all answer as the "
    "octree does") {
  const Assembly a = brick_kinds();
  const VoxelScene s = voxelize_bricks(a);
  const LabelGrid& grid = s.data().grid;
  CHECK(grid.packed_bricks() > 0);
  CHECK(grid.uniform_bricks() > 0);
  CHECK(grid.allocated_bricks() > grid.packed_bricks() + grid.uniform_bricks());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < s.parts.size(); ++i)
    for (const auto& key : s.data().parts[i].keys)
      for (int axis = 0; axis < 3; ++axis)
        for (int step : {-1, 0, 1}) {
          octomap::OcTreeKey k = key;
          k[axis] = static_cast<octomap::key_type>(k[axis] + step);
          REQUIRE(grid.label_at(k) == s.data().labels->label_at(k));
          ++checked;
        }
  CHECK(checked == 9 * s.voxel_count());
  // every brick's labels, as the engine reads them whole, against voxel lookups
  constexpr int B = LabelGrid::kBrick;
  PartLabel scratch[LabelGrid::kBrickCells];
  std::size_t bricks = 0, whole_bricks = 0;
  for (int bz = 0; bz < grid.bricks(2); ++bz)
    for (int by = 0; by < grid.bricks(1); ++by)
      for (int bx = 0; bx < grid.bricks(0); ++bx) {
        const PartLabel* cells = grid.brick_labels(bx, by, bz, scratch);
        std::set<PartLabel> held;
        for (int z = bz * B; z < bz * B + B; ++z)
          for (int y = by * B; y < by * B + B; ++y)
            for (int x = bx * B; x < bx * B + B; ++x) {
              const PartLabel l = grid.label(x, y, z);
              REQUIRE((cells ? cells[LabelGrid::cell_in_brick(x, y, z)] : kNoPart) == l);
              REQUIRE((grid.probe(x, y, z) == LabelGrid::kEmptyBrick) == !cells);
              held.insert(l);
            }
        // a walk steps over the brick whole exactly where one part fills it
        const int probed = grid.walk_probe(bx * B, by * B, bz * B);
        REQUIRE((probed != LabelGrid::kEmptyBrick && (probed & LabelGrid::kWholeBrick)) ==
                (held.size() == 1 && !held.count(kNoPart)));
        whole_bricks += held.size() == 1 && !held.count(kNoPart);
        for (PartLabel l = 1; l <= s.parts.size(); ++l)
          if (held.count(l)) REQUIRE(grid.brick_may_hold(bx, by, bz, l));
        if (cells && held.size() - held.count(kNoPart) <= 3)  // packed: its palette is searched
          for (PartLabel l = 1; l <= s.parts.size(); ++l)
            REQUIRE(grid.brick_may_hold(bx, by, bz, l) == (held.count(l) > 0));
        bricks += cells != nullptr;
      }
  CHECK(bricks == grid.allocated_bricks());
  CHECK(whole_bricks == grid.uniform_bricks());
}

TEST_CASE("a grid's runs along each axis are its voxels, part by part, joined across bricks of every kind") {
  const Assembly a = brick_kinds();
  const VoxelScene s = voxelize_bricks(a);
  const LabelGrid& grid = s.data().grid;
  REQUIRE(grid.uniform_bricks() > 0);
  const int extent[3] = {grid.bricks(0) * LabelGrid::kBrick, grid.bricks(1) * LabelGrid::kBrick,
                         grid.bricks(2) * LabelGrid::kBrick};
  for (int axis = 0; axis < 3; ++axis) {
    CAPTURE(axis);
    // by voxel lookups: each part's voxels, and its maximal runs along the axis
    std::vector<std::size_t> voxels(s.parts.size() + 1, 0), runs(s.parts.size() + 1, 0);
    int at[3];
    for (at[0] = 0; at[0] < extent[0]; ++at[0])
      for (at[1] = 0; at[1] < extent[1]; ++at[1])
        for (at[2] = 0; at[2] < extent[2]; ++at[2]) {
          const PartLabel l = grid.label(at[0], at[1], at[2]);
          if (l == kNoPart) continue;
          ++voxels[l];
          int before[3] = {at[0], at[1], at[2]};
          --before[axis];
          runs[l] += grid.label(before[0], before[1], before[2]) != l;
        }
    const detail::AxisRuns axis_runs(grid, axis, s.parts.size());
    std::size_t columns = 0;
    for (std::size_t k = 0; k < axis_runs.runs().size(); ++k) {
      columns += axis_runs.column_last(k);
      if (!axis_runs.column_first(k)) REQUIRE(axis_runs.runs()[k - 1].last < axis_runs.runs()[k].begin);
    }
    CHECK(columns > 0);
    for (std::size_t p = 0; p < s.parts.size(); ++p) {
      CAPTURE(p);
      std::size_t covered = 0, counted = 0;
      axis_runs.for_each_run_of(p, [&](std::size_t k) {
        const detail::AxisRuns::Run& r = axis_runs.runs()[k];
        REQUIRE(r.label == p + 1);
        covered += r.last - r.begin + 1u;
        ++counted;
      });
      CHECK(covered == voxels[p + 1]);
      CHECK(counted == runs[p + 1]);
    }
  }
}

TEST_CASE("a speck far below the assembly's scale does not set the default edge; it is named, not refused") {
  // a 1 µm cube on a 100 mm plate: the edge followed it down to 0.5 µm, beyond OctoMap's key range
  const Assembly a = make_assembly(
      "speck", Units::mm,
      {{"plate", make_box({0, 0, 0}, {100, 100, 5})}, {"speck", make_box({50, 50, 5}, {50.001, 50.001, 5.001})}});
  CHECK(is_speck(a, a.parts[1]));
  CHECK_FALSE(is_speck(a, a.parts[0]));
  CHECK(default_resolution(a) == doctest::Approx(a.bounds().diagonal().norm() / 256));
  const VoxelScene s = voxelize(a, VoxelOptions{});
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0].kind == "speck");
  CHECK(s.warnings[0].part == "speck");
  REQUIRE(s.unseen.size() == 1);  // what the planner's report carries on
  CHECK(s.unseen[0].part == "speck");
  CHECK(s.data().parts[1].keys.empty());
  // asked for explicitly, an edge at which a part vanishes is still an error
  VoxelOptions coarse;
  coarse.resolution = default_resolution(a);
  CHECK_THROWS_WITH_AS(voxelize(a, coarse), doctest::Contains("vanishes"), Error);
}

TEST_CASE("a needle lying across the axes, thinner than its bounds show, is named at the default edge, not refused") {
  // its box is 11.5 mm at its thinnest, so it does not set the edge (half the thinnest extent); at
  // the 0.55 mm the plate sets, no voxel centre falls in its 0.1 mm (found by the pipeline fuzz target)
  const Eigen::Isometry3d pose = Eigen::Translation3d(30.13, 40.27, 25.31) *
                                 Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), Vector3d(1, 1, 1).normalized());
  const Assembly a = make_assembly("needle", Units::mm,
                                   {{"plate", make_box({0, 0, 0}, {100, 100, 5})},
                                    {"needle", transformed(make_cylinder({0, 0, 0}, 0.05, 20, 16), pose)}});
  REQUIRE(a.parts[1].mass.bounds.sizes().minCoeff() > 4 * default_resolution(a));
  const VoxelScene s = voxelize(a, VoxelOptions{});
  REQUIRE(s.parts[1].voxel_count == 0);
  REQUIRE(s.unseen.size() == 1);
  CHECK(s.unseen[0].part == "needle");
  CHECK(s.unseen[0].kind == "thin");
  CHECK(s.unseen[0].message.find("no voxel centre lies inside it at the default edge") == 0);
  // asked for explicitly, the same edge is still refused
  VoxelOptions asked;
  asked.resolution = default_resolution(a);
  CHECK_THROWS_WITH_AS(voxelize(a, asked), doctest::Contains("vanishes"), Error);
}

TEST_CASE("an assembly far from the model's origin is voxelised about its own centre, at the edge it needs") {
  // a CAD export in a vehicle's coordinates: 30 m out, in mm. At its default 0.55 mm edge the keys
  // reach ±18 m, so the grid used to refuse it (found by the pipeline property test)
  const Vector3d far(30000, -12000, 500);
  const Assembly a = make_assembly("far", Units::mm,
                                   {{"plate", make_box(far + Vector3d(0, 0, 0), far + Vector3d(100, 100, 5))},
                                    {"block", make_box(far + Vector3d(40, 40, 5), far + Vector3d(60, 60, 25))}});
  const double edge = default_resolution(a);
  CHECK(edge == doctest::Approx(a.bounds().diagonal().norm() / 256));
  const VoxelScene s = voxelize(a);
  CHECK(s.resolution == edge);
  CHECK_FALSE(s.origin.isZero());
  // about its centre, which is a voxel boundary or centre of the grid
  const Vector3d centre = a.bounds().center();
  for (int k = 0; k < 3; ++k) {
    const double halves = (centre[k] - s.origin[k]) / (edge / 2);
    CHECK(std::abs(halves - std::round(halves)) < 1e-6);
    CHECK(std::abs(centre[k] - s.origin[k]) <= edge);
  }
  CHECK(s.part_at(Vector3d(far + Vector3d(50, 50, 15))) == 1);
  CHECK(s.part_at(Vector3d(far + Vector3d(10, 10, 2.5))) == 0);
  CHECK(s.part_at(Vector3d(far + Vector3d(10, 10, 15))) == -1);
  CHECK(std::abs(s.parts[1].relative_error()) < 0.05);
  // near the origin the grid moves by a quarter voxel at most
  const Assembly near = make_assembly("near", Units::mm, {{"plate", make_box({0, 0, 0}, {100, 100, 5})}});
  const VoxelScene n = voxelize(near);
  CHECK(n.origin.cwiseAbs().maxCoeff() <= n.resolution / 4 + 1e-12);
}

TEST_CASE("mirror-image parts get mirror-image voxels, wherever the assembly's mid-plane lies") {
  // a left and a right block mirrored about x = 10.3, 1 mm voxels. About the model's origin the
  // left one, x in [2.2, 5.7], held 4 voxel centres across and the right one, [14.9, 18.4], 3; the
  // grid now has the mid-plane on a voxel boundary or centre, so each holds what the other does
  const double mid = 10.3;
  auto mirrored = [mid](const Vector3d& p) { return Vector3d(2 * mid - p.x(), p.y(), p.z()); };
  const Vector3d lo(2.2, 0.35, 1.45), hi(5.7, 7.15, 9.9);
  const Assembly a = make_assembly("mirrored", Units::mm,
                                   {{"left", make_box(lo, hi)}, {"right", make_box(mirrored(hi), mirrored(lo))}});
  VoxelOptions o;
  o.resolution = 1.0;
  o.keep_keys = true;
  const VoxelScene s = voxelize(a, o);
  REQUIRE(s.parts[0].voxel_count > 0);
  CHECK(s.parts[0].voxel_count == s.parts[1].voxel_count);
  std::size_t matched = 0;
  for (const auto& key : s.data().parts[0].keys) {
    const Vector3d centre = s.origin + Vector3d(key[0] - 32768 + 0.5, key[1] - 32768 + 0.5, key[2] - 32768 + 0.5);
    matched += s.part_at(mirrored(centre)) == 1;
  }
  CHECK(matched == s.data().parts[0].keys.size());
  // since the grid is its own mirror image: x ↦ 2·mid − x takes voxel centres onto voxel centres
  const double halves = (mid - s.origin.x()) / 0.5;
  CHECK(std::abs(halves - std::round(halves)) < 1e-9);
}

TEST_CASE("a foil thinner than the default edge can afford is named and voxelised coarsely, not refused") {
  // a 0.2 mm foil over a 1 m plate: two voxels across it would be 0.1 mm edges, 10¹⁰ voxels (the
  // default used to follow it there and refuse the memory; found by the pipeline property test)
  const Assembly a = make_assembly(
      "foil", Units::mm,
      {{"plate", make_box({0, 0, 0}, {1000, 1000, 10})}, {"foil", make_box({0, 0, 10}, {1000, 1000, 10.2})}});
  CHECK_FALSE(is_speck(a, a.parts[1]));
  const double edge = default_resolution(a);
  CHECK(edge == doctest::Approx(coarsest_default_resolution(a)));
  CHECK(estimate_voxels(a, edge).voxels <= std::size_t{1} << 22);
  CHECK(estimate_voxels(a, edge).voxels >= std::size_t{1} << 21);
  const VoxelScene s = voxelize(a);
  // the plate, 10 mm at a 1.345 mm edge, loses 5.8% of its volume: that is the usual warning
  REQUIRE(s.warnings.size() == 2);
  CHECK(s.warnings[0].kind == "voxel-volume");
  CHECK(s.warnings[0].part == "plate");
  CHECK(s.warnings[1].kind == "thin");
  CHECK(s.warnings[1].part == "foil");
  REQUIRE(s.unseen.size() == 1);  // the foil, not the plate's volume error
  CHECK(s.unseen[0].part == "foil");
  CHECK(s.unseen[0].kind == "thin");
  CHECK(s.warnings[1].message.find("--resolution 0.1 mm voxelises it whole") != std::string::npos);
  CHECK(s.warnings[1].message.find("would fill more than 4194304 voxels") != std::string::npos);
  // asked for, the foil's own edge is still refused for its memory (about 14 GiB of surface and
  // volume; the budget named, so that a machine with more RAM refuses it too)
  VoxelOptions fine;
  fine.resolution = 0.1;
  fine.memory_budget = std::size_t{4} << 30;
  CHECK_THROWS_WITH_AS(voxelize(a, fine), doctest::Contains("beyond the memory budget"), Error);
}

TEST_CASE("memory follows surface: the cube frame's beams at 0.5 mm are estimated in MiB, not GiB (real CAD)") {
  // 203.6 million voxels of volume, which the label grid holds as bricks one part fills; what it
  // holds voxel by voxel is the surface (the study at 0.5 mm was refused at 12.1 GiB)
  const Assembly a = load_assembly(test::real_cad("cube-frame"));
  const VoxelEstimate half = estimate_voxels(a, 0.5);
  CHECK(half.voxels > 200'000'000u);
  CHECK(half.bytes < std::size_t{512} << 20);
  CHECK(estimate_voxels(a, 0.5, true).bytes > std::size_t{12} << 30);  // keys or octrees kept: volume counts
  // the scene as the planner holds it stays under its estimate
  VoxelOptions o;
  o.resolution = 1.0;
  o.octrees = false;
  o.keep_keys = false;
  const VoxelScene s = voxelize(a, o);
  CHECK(s.memory_bytes() > 0);
  CHECK(s.memory_bytes() <= estimate_voxels(a, 1.0).bytes);
}

}  // namespace voxel_tests

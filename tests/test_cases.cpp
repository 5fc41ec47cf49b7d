// The fixtures, the paper's products and the generator: valid, as designed, reproducible.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "blockplan/cases.hpp"
#include "blockplan/error.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/tiling.hpp"
#include "blockplan/voxel.hpp"
#include "plan_check.hpp"
#include "support.hpp"
#include "voxel_scene_data.hpp"

namespace cases_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
namespace fs = std::filesystem;

namespace {

void check_valid(const Case& c) {
  CAPTURE(c.name);
  const Assembly a = assembly_of(c);  // throws on open meshes, overlaps, duplicate names, ...
  for (const Warning& w : a.warnings) FAIL_CHECK(w.part << ": " << w.message);
  // every designed contact names real parts
  for (const auto& [p, q] : c.liaisons) {
    CHECK(a.find_part(p) >= 0);
    CHECK(a.find_part(q) >= 0);
  }
}

/// Disassembly by straight upward moves, lowest part last (parts sorted by their lowest point,
/// highest first), checked on a voxel grid: no part may have a voxel of a part still present above
/// one of its own voxels in the same column. Touching parts share no voxel, so this is exact up to
/// the voxel size.
bool comes_apart_upward(const Assembly& a, double resolution) {
  VoxelOptions o;
  o.resolution = resolution;
  const VoxelScene s = voxelize(a, o);
  REQUIRE(s.conflicts() == 0);
  std::vector<int> order(a.parts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int p, int q) {
    return a.parts[static_cast<std::size_t>(p)].mass.bounds.min().z() >
           a.parts[static_cast<std::size_t>(q)].mass.bounds.min().z();
  });
  std::vector<int> rank(order.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> columns;  // (kx, ky) → (kz, part)
  for (std::size_t p = 0; p < s.parts.size(); ++p)
    for (const auto& k : s.data().parts[p].keys) columns[{k[0], k[1]}].push_back({k[2], static_cast<int>(p)});
  for (auto& [xy, cells] : columns) {
    std::sort(cells.begin(), cells.end(), std::greater<>());  // top down
    int worst_part = -1, worst_rank = -1;                     // the latest-removed part seen above
    int second_rank = -1;                                     // the latest one other than worst_part
    for (const auto& [z, p] : cells) {
      const int above = worst_part == p ? second_rank : worst_rank;
      if (above > rank[static_cast<std::size_t>(p)]) {
        MESSAGE("'" << a.parts[static_cast<std::size_t>(p)].name << "' is blocked from above");
        return false;
      }
      const int r = rank[static_cast<std::size_t>(p)];
      if (p == worst_part) continue;
      if (r > worst_rank) second_rank = worst_rank, worst_rank = r, worst_part = p;
      else second_rank = std::max(second_rank, r);
    }
  }
  return true;
}

bool same_mesh(const TriMesh& a, const TriMesh& b) {
  return a.vertices.rows() == b.vertices.rows() && a.triangles.rows() == b.triangles.rows() &&
         a.vertices == b.vertices && a.triangles == b.triangles;
}

}  // namespace

TEST_CASE("every fixture and product is valid: closed meshes, no overlaps, no warnings") {
  for (const Case& c : fixtures::all()) check_valid(c);
  for (const Case& c : products::all()) check_valid(c);
}

TEST_CASE("the paper's products: part counts, the base is the largest part, they come apart upward") {
  const Case motor = products::motor_driver(), box = products::module_box();
  CHECK(motor.parts.size() == 8);
  CHECK(box.parts.size() == 12);
  for (const Case& c : {motor, box}) {
    const Assembly a = assembly_of(c);
    for (std::size_t i = 1; i < a.parts.size(); ++i) CHECK(a.parts[i].mass.volume < a.parts[0].mass.volume);
    CHECK(a.base_part() == 0);
    CHECK(comes_apart_upward(a, 1.0));
  }
  // the interior parts of the motor driver are boxed in by its covers
  const Assembly a = assembly_of(motor);
  const Box3 top = a.parts[static_cast<std::size_t>(a.find_part("top_cover"))].mass.bounds;
  for (const char* inner : {"motor", "motor_bracket", "peg_front", "peg_back"}) {
    const Box3 b = a.parts[static_cast<std::size_t>(a.find_part(inner))].mass.bounds;
    CHECK(b.max().z() <= top.min().z());
    CHECK(top.min().head<2>().cwiseMin(b.min().head<2>()) == top.min().head<2>());
  }
}

TEST_CASE("fixtures that must not come apart upward do not") {
  CHECK_FALSE(comes_apart_upward(assembly_of(fixtures::sealed_box()), 1.0));
}

TEST_CASE("the committed data/ is what the code generates") {
  const fs::path root = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data";
  std::vector<std::pair<fs::path, Case>> shipped;
  for (const Case& c : fixtures::all()) shipped.push_back({root / "fixtures" / c.name, c});
  for (const Case& c : products::all()) shipped.push_back({root / c.name, c});
  for (const auto& entry : shipped) {
    const fs::path& dir = entry.first;  // a named variable: clang cannot capture a structured binding
    const Case& c = entry.second;
    CAPTURE(dir);
    const Assembly on_disk = load_assembly(dir);
    const Assembly in_code = assembly_of(c);
    REQUIRE(on_disk.parts.size() == in_code.parts.size());
    for (std::size_t i = 0; i < in_code.parts.size(); ++i) {
      CHECK(on_disk.parts[i].name == in_code.parts[i].name);
      // STL stores floats: volumes agree to float precision
      CHECK(on_disk.parts[i].mass.volume == doctest::Approx(in_code.parts[i].mass.volume).epsilon(1e-5));
      CHECK((on_disk.parts[i].mass.centroid - in_code.parts[i].mass.centroid).norm() < 1e-3);
    }
  }
  CHECK(fs::exists(root / "fixtures" / "README.md"));
  for (const Case& c : products::all()) CHECK(fs::exists(root / c.name / "README.md"));
}

TEST_CASE("generator: part counts within 10%, valid, touching parts share no voxel, top-down disassembly") {
  for (GeneratedKind kind : {GeneratedKind::module_grid, GeneratedKind::tower, GeneratedKind::bricks})
    for (int n : {10, 100, 1000}) {
      CAPTURE(enum_name(kind));
      CAPTURE(n);
      const Case c = generate({kind, n, 7});
      CHECK(std::abs(static_cast<int>(c.parts.size()) - n) <= n / 10);
      check_valid(c);
      if (n <= 100) CHECK(comes_apart_upward(assembly_of(c), 1.0));
    }
}

TEST_CASE("generator: frames are lattices of cube cells sharing beams, every part locked alone") {
  // blocks at the (nx+1)(ny+1)(nz+1) nodes, a beam on every cell edge: the lattice nearest the count
  for (const std::pair<int, int>& size : {std::pair{20, 20}, {81, 81}, {150, 152}, {500, 497}}) {
    const int wanted = size.first;  // a structured binding cannot be captured (clang 14, C++17)
    CAPTURE(wanted);
    const Case c = generate({GeneratedKind::frame, wanted, 1});
    CHECK(c.parts.size() == static_cast<std::size_t>(size.second));
    check_valid(c);
    CHECK_FALSE(comes_apart_upward(assembly_of(c), 1.0));  // nothing leaves alone: only groups do
  }
  CHECK(generate({GeneratedKind::frame, 81, 1}).liaisons.size() == 2 * 54);  // each beam in two blocks
}

TEST_CASE("generator: 10,000 parts within 10%") {
  for (GeneratedKind kind : {GeneratedKind::module_grid, GeneratedKind::tower, GeneratedKind::bricks}) {
    CAPTURE(enum_name(kind));
    const Case c = generate({kind, 10000, 3});
    CHECK(std::abs(static_cast<int>(c.parts.size()) - 10000) <= 1000);
  }
}

TEST_CASE("generator: the same seed gives the same assembly, another seed another") {
  for (GeneratedKind kind : {GeneratedKind::module_grid, GeneratedKind::tower, GeneratedKind::bricks}) {
    CAPTURE(enum_name(kind));
    const Case a = generate({kind, 200, 11}), b = generate({kind, 200, 11}), other = generate({kind, 200, 12});
    REQUIRE(a.parts.size() == b.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      CHECK(a.parts[i].name == b.parts[i].name);
      CHECK(same_mesh(a.parts[i].mesh, b.parts[i].mesh));
    }
    bool differs = other.parts.size() != a.parts.size();
    for (std::size_t i = 0; !differs && i < a.parts.size(); ++i)
      differs = !same_mesh(other.parts[i].mesh, a.parts[i].mesh);
    CHECK(differs);
  }
  // and on disk: two runs of `blockplan generate` write identical files
  const auto dir = test::scratch("generate_twice");
  for (const char* run : {"one", "two"})
    REQUIRE(test::run_cli("generate bricks --parts 50 --seed 5 --out " + (dir / run).string(), run).exit_code == 0);
  CHECK(test::read_text(dir / "one" / "assembly.json") == test::read_text(dir / "two" / "assembly.json"));
  CHECK(test::read_text(dir / "one" / "meshes" / "base.stl") == test::read_text(dir / "two" / "meshes" / "base.stl"));
}

TEST_CASE("generate rejects part counts out of range and unknown kinds") {
  auto r = test::run_cli("generate tower --parts 5 --out /tmp/never", "gen_small");
  CHECK(r.exit_code == 2);
  r = test::run_cli("generate castle --parts 50 --out /tmp/never", "gen_kind");
  CHECK(r.exit_code == 2);
  CHECK_THROWS_AS(generate({GeneratedKind::tower, 20000, 1}), Error);
}

TEST_CASE("generate tiled: copies of a real assembly side by side, each mesh written once, planned and verified") {
  const fs::path pump = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "pump";
  const Assembly unit = load_assembly(pump);
  const fs::path dir = test::scratch("tiled_pump");
  TilingRequest request;
  request.unit = pump;
  request.rows = 2, request.columns = 2;
  request.gap = 10;
  write_tiling(dir, request);
  // each part's mesh once, named by every copy
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir / "meshes")) files += entry.path().extension() == ".stl";
  CHECK(files == unit.parts.size());
  const Assembly tiled = load_assembly(dir);
  REQUIRE(tiled.parts.size() == 4 * unit.parts.size());
  CHECK(tiled.units == unit.units);
  CHECK(tiled.gravity.isApprox(unit.gravity));
  // copy (i, j) is the unit moved across the floor (gravity −z: x by rows, y by columns) by whole
  // extents and gaps; the meshes are written as binary STL, in single precision (1e-5 mm at the
  // pump's 200 mm)
  const Eigen::Vector3d size = unit.bounds().sizes();
  for (std::size_t k = 0; k < unit.parts.size(); ++k)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const Part& copy = tiled.parts[static_cast<std::size_t>(i * 2 + j) * unit.parts.size() + k];
        CAPTURE(copy.name);
        CHECK(copy.name == "r" + std::to_string(i) + "c" + std::to_string(j) + " " + unit.parts[k].name);
        const Eigen::Vector3d shift(i * (size.x() + 10), j * (size.y() + 10), 0);
        CHECK((copy.mass.bounds.min() - unit.parts[k].mass.bounds.min() - shift).norm() < 1e-4);
        CHECK(copy.mass.volume == doctest::Approx(unit.parts[k].mass.volume).epsilon(1e-6));
      }
  // copies apart: no contact between two of them
  const LiaisonGraph graph = find_contacts(tiled);
  for (const Contact& c : graph.contacts) CHECK(c.a / unit.parts.size() == c.b / unit.parts.size());
  const Plan plan = plan_assembly(tiled, PlanOptions{});
  CHECK(plan.steps.size() == tiled.parts.size() - 1);
  CHECK(plan.sweeps_of_copies > 0);  // a copy's sets swept as the first copy's (make_copies_engine)
  test::expect_plan_verifies(tiled, graph, *make_exact_engine(tiled), plan, dir / "plan.json");

  const auto bad_grid = test::run_cli(
      "generate tiled --unit " + pump.string() + " --grid 4by4 -o " + (dir / "none").string(), "tiled_grid");
  CHECK(bad_grid.exit_code == 2);
  CHECK(bad_grid.err.find("--grid must be ROWSxCOLUMNS, each 1..1000 (got '4by4')") != std::string::npos);
  const auto tall = test::run_cli(
      "generate tiled --unit " + pump.string() + " --grid 3x1001 -o " + (dir / "none").string(), "tiled_grid_range");
  CHECK(tall.exit_code == 2);
  const fs::path by_cli = dir / "cli";
  CHECK(test::run_cli("generate tiled -q --unit " + pump.string() + " --grid 1x2 -o " + by_cli.string(), "tiled_cli")
            .exit_code == 0);
  CHECK(load_assembly(by_cli).parts.size() == 2 * unit.parts.size());
  const auto missing = test::run_cli("generate tiled -o " + (dir / "none").string(), "tiled_no_unit");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("generate tiled needs --unit ASSEMBLY") != std::string::npos);
}

}  // namespace cases_tests

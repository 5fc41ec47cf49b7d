// blockplan-bench: medians of repeated runs, per stage, per thread count, per assembly size.
// Performance is measured here, never in timed tests. Compare ratios measured in the same run:
// the machines are shared and noisy.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>

#include "blockplan/error.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/voxel.hpp"

using namespace blockplan;

namespace {

double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// A plate carrying a square grid of cells, each a block with a post on top: 1 + 2·cells parts.
Assembly block_grid(int parts) {
  const int cells = std::max(1, (parts - 1) / 2);
  const int side = static_cast<int>(std::ceil(std::sqrt(cells)));
  std::vector<PartMesh> meshes;
  const double pitch = 20;
  meshes.push_back({"plate", make_box({0, 0, 0}, {side * pitch, side * pitch, 4})});
  for (int c = 0; c < cells; ++c) {
    const double x = (c % side) * pitch, y = (c / side) * pitch;
    meshes.push_back({"block" + std::to_string(c), make_box({x + 2, y + 2, 4}, {x + 18, y + 18, 14})});
    meshes.push_back({"post" + std::to_string(c), make_cylinder({x + 10, y + 10, 14}, 4, 12, 32)});
  }
  return make_assembly("grid" + std::to_string(parts), Units::mm, meshes);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"blockplan benchmark driver: medians of repeated runs"};
  std::vector<int> sizes{11, 101, 1001};
  std::vector<int> threads{1, 2};
  int repeats = 5;
  double voxels_across = 32;
  app.add_option("--parts", sizes, "assembly sizes (parts) of the generated block grids")->delimiter(',');
  app.add_option("--threads", threads, "thread counts to compare")->delimiter(',');
  app.add_option("--repeats", repeats, "runs per measurement (the median is printed)")->check(CLI::PositiveNumber);
  app.add_option("--voxels-across", voxels_across, "voxels across a 16 mm block (sets the resolution)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    std::printf("# stage voxelize: median of %d runs; speedup is against the first thread count\n", repeats);
    std::printf("%-10s %6s %10s %8s %10s %12s %12s %8s\n", "assembly", "parts", "voxels", "threads",
                "median_s", "ms_per_part", "s_per_Mvox", "speedup");
    for (int n : sizes) {
      const Assembly a = block_grid(n);
      VoxelOptions o;
      o.resolution = 16.0 / voxels_across;
      double base = 0;
      for (int t : threads) {
        omp_set_num_threads(t);
        std::vector<double> runs;
        std::size_t voxels = 0;
        for (int r = 0; r < repeats; ++r)
          runs.push_back(seconds_of([&] { voxels = voxelize(a, o).voxel_count(); }));
        const double m = median(runs);
        if (base == 0) base = m;
        std::printf("%-10s %6zu %10zu %8d %10.4f %12.4f %12.4f %8.2f\n", a.name.c_str(), a.parts.size(), voxels, t,
                    m, 1e3 * m / a.parts.size(), m / (voxels / 1e6), base / m);
        std::fflush(stdout);
      }
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "blockplan-bench: %s: %s\n", category_name(e.category()), e.what());
    return exit_code(e.category());
  }
  return 0;
}

// What the benchmark driver's tables share: timing work, medians of repeated runs, input names.
#pragma once

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace blockplan::bench {

/// Wall-clock seconds of one call of `work`.
inline double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The median wall-clock seconds of `repeats` calls of `work`.
inline double median_of(int repeats, const std::function<void()>& work) {
  std::vector<double> runs;
  for (int r = 0; r < repeats; ++r) runs.push_back(seconds_of(work));
  std::sort(runs.begin(), runs.end());
  const std::size_t n = runs.size();
  return n % 2 ? runs[n / 2] : 0.5 * (runs[n / 2 - 1] + runs[n / 2]);
}

/// An input's name in a table: its file or directory name (a trailing slash aside).
inline std::string fs_name(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.has_filename() ? p.filename() : p.parent_path().filename()).string();
}

}  // namespace blockplan::bench

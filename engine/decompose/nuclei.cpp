#include "blockplan/nuclei.hpp"

#include <algorithm>
#include <utility>

namespace blockplan {

std::vector<std::size_t> find_nuclei(const Assembly& assembly, const LiaisonGraph& graph,
                                     const std::vector<std::size_t>& parts, std::size_t base,
                                     const FitnessWeights& weights) {
  const std::size_t n = assembly.parts.size();
  std::vector<char> in(n, 0);
  for (std::size_t p : parts) in[p] = 1;
  std::vector<double> area(n, 0), liaisons(n, 0);
  for (const Contact& c : graph.contacts)
    if (in[c.a] && in[c.b]) {
      area[c.a] += c.area, area[c.b] += c.area;
      liaisons[c.a] += 1, liaisons[c.b] += 1;
    }
  std::vector<std::size_t> candidates;
  for (std::size_t p : parts)
    if (p != base) candidates.push_back(p);
  if (candidates.empty()) return {};
  double max_volume = 0, max_area = 0, max_liaisons = 0;
  for (std::size_t p : candidates) {
    max_volume = std::max(max_volume, assembly.parts[p].mass.volume);
    max_area = std::max(max_area, area[p]);
    max_liaisons = std::max(max_liaisons, liaisons[p]);
  }
  auto normalised = [](double x, double largest) { return largest > 0 ? x / largest : 0.0; };
  std::vector<std::pair<double, std::size_t>> scored;
  for (std::size_t p : candidates)
    scored.push_back({weights.volume * normalised(assembly.parts[p].mass.volume, max_volume) +
                          weights.contact_area * normalised(area[p], max_area) +
                          weights.liaisons * normalised(liaisons[p], max_liaisons),
                      p});
  std::sort(scored.begin(), scored.end(),
            [](const auto& x, const auto& y) { return x.first != y.first ? x.first > y.first : x.second < y.second; });
  // cut after the largest gap (the first of equal gaps); no gap at all: every candidate
  std::size_t cut = scored.size();
  double widest = 1e-12;
  for (std::size_t k = 0; k + 1 < scored.size(); ++k)
    if (scored[k].first - scored[k + 1].first > widest) widest = scored[k].first - scored[k + 1].first, cut = k + 1;
  std::vector<std::size_t> nuclei;
  for (std::size_t k = 0; k < cut; ++k) nuclei.push_back(scored[k].second);
  return nuclei;
}

}  // namespace blockplan

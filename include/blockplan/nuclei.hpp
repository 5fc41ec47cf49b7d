// Nuclei (Belhadj's fitness, paper §III-D): the parts of a subassembly that candidate sets grow
// from, shared by the blocking-reduction planner and the Belhadj baseline.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/contact.hpp"

namespace blockplan {

/// Weights of Belhadj's nucleus fitness; each term is normalised to [0, 1] over the candidates.
struct FitnessWeights {
  double volume = 1, contact_area = 1, liaisons = 1;
};

/// The nuclei of a subassembly: its non-base parts whose fitness lies above the largest gap in the
/// sorted scores (all of them when the scores are equal), best first.
std::vector<std::size_t> find_nuclei(const Assembly& assembly, const LiaisonGraph& graph,
                                     const std::vector<std::size_t>& parts, std::size_t base,
                                     const FitnessWeights& weights);

}  // namespace blockplan

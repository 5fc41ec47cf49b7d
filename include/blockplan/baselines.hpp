// The paper's two baselines (§IV-B, §IV-C), as the candidate sets they propose at a node of the
// tree; validation, recursion and the tree are the planner's (decompose.hpp), shared by all methods.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/nuclei.hpp"

namespace blockplan {

/// Lloyd's k-means on `points` (k ≥ 1): deterministic farthest-point seeding (the point nearest
/// the mean first, then each time the point farthest from the chosen centres, lowest index among
/// equals), then assignment to the nearest centre (lowest index among equals) and re-centring
/// until nothing moves or `max_iterations`. Returns each point's cluster.
std::vector<int> kmeans(const std::vector<Eigen::Vector3d>& points, int k, int max_iterations = 100);

/// Morato's cluster count for m parts besides the base: ⌈√(m / 2)⌉, at least 1.
int morato_cluster_count(std::size_t m);

/// Morato, Kaipa & Gupta 2013: the non-base parts clustered by k-means on their volume centroids;
/// each cluster split into its connected pieces (liaison graph), as the paper did. Sets ordered by
/// their highest point (top first), then by first part.
std::vector<std::vector<std::size_t>> morato_sets(const Assembly& assembly, const LiaisonGraph& graph,
                                                  const std::vector<std::size_t>& parts, std::size_t base,
                                                  const Eigen::Vector3d& gravity);

/// Trigui, Belhadj & Benamara 2017: nuclei by fitness (find_nuclei), each grown through its
/// neighbours (breadth first, lowest index first): a part joins when its contact area with the set
/// exceeds its contact area with the rest of the node.
std::vector<std::vector<std::size_t>> belhadj_sets(const Assembly& assembly, const LiaisonGraph& graph,
                                                   const std::vector<std::size_t>& parts, std::size_t base,
                                                   const FitnessWeights& weights);

}  // namespace blockplan

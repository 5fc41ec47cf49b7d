// Cases built by hand for the planner's stages (tests/test_stages.cpp, tests/test_paper.cpp): boxes
// with liaison graphs and DIGs of our choosing for the growth rules, and a bench that runs one
// node's layer stages with the τ values a test gives.
#pragma once

#include <doctest/doctest.h>

#include <map>
#include <memory>
#include <tuple>

#include "blockplan/pipeline.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/removal.hpp"
#include "growth.hpp"
#include "layer.hpp"
#include "node_dig.hpp"
#include "removal_cache.hpp"

namespace test {
using namespace blockplan;

/// n boxes in a row, 2 mm apart (none touches: the contacts below are the graph's, by hand); box k
/// has edge sizes[k] mm.
inline Assembly boxes(const std::vector<double>& sizes) {
  std::vector<PartMesh> parts;
  double x = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    parts.push_back({"p" + std::to_string(k), make_box({x, 0, 0}, {x + sizes[k], sizes[k], sizes[k]})});
    x += sizes[k] + 2;
  }
  return make_assembly("boxes", Units::mm, parts);
}

/// A contact from part a into part b (a < b not required) with the given normals, area 1 each.
inline void touch(LiaisonGraph& g, std::size_t a, std::size_t b, std::vector<Eigen::Vector3d> normals,
                  double area = 1) {
  Contact c;
  c.a = std::min(a, b), c.b = std::max(a, b);
  for (const Eigen::Vector3d& n : normals) c.normals.push_back({a < b ? n : Eigen::Vector3d(-n), area});
  c.area = area * static_cast<double>(normals.size());
  g.contacts.push_back(c);
}

inline LiaisonGraph graph_of(std::size_t n, std::vector<Contact> contacts = {}) {
  LiaisonGraph g;
  g.part_count = n;
  g.distance_tolerance = 0.01;
  g.contacts = std::move(contacts);
  return g;
}

inline void finish(LiaisonGraph& g) {
  std::sort(g.contacts.begin(), g.contacts.end(),
            [](const Contact& x, const Contact& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  index_contacts(g);
}

/// A DIG by hand: entries (i, j, w_ij).
inline std::shared_ptr<const Dig> dig_of(std::size_t n,
                                         std::vector<std::tuple<std::size_t, std::size_t, double>> entries) {
  auto d = std::make_shared<Dig>();
  d->rows.resize(n);
  std::sort(entries.begin(), entries.end());
  for (const auto& [i, j, w] : entries) d->rows[i].push_back({j, w});
  return d;
}

/// How grow() runs: the options of GrowthRequest that a test sets.
struct GrowthFlags {
  bool lookahead = false;
  detail::LockMemo* locks = nullptr;
};

/// The sets grow_sets finds in the node of all of `a`'s parts.
inline std::vector<std::vector<std::size_t>> grow(const Assembly& a, const LiaisonGraph& g,
                                                  std::shared_ptr<const Dig> dig, std::size_t base,
                                                  std::vector<std::size_t> nuclei, GrowthFlags flags = {}) {
  std::vector<std::size_t> parts;
  for (std::size_t p = 0; p < a.parts.size(); ++p) parts.push_back(p);
  const detail::NodeDig node_dig(std::move(dig), parts, a.parts.size());
  detail::GrowthRequest r;
  r.assembly = &a;
  r.graph = &g;
  r.parts = parts;
  r.base = base;
  r.nuclei = std::move(nuclei);
  r.dig = &node_dig;
  r.lookahead = flags.lookahead;
  r.locks = flags.locks;
  return detail::grow_sets(r);
}

using Sets = std::vector<std::vector<std::size_t>>;

// The six axis directions, for locking a part by its contacts.
inline const Eigen::Vector3d X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

/// One node's layer stages on an assembly of its own (every part, the largest the base), validated
/// by the exact engine; τ_S is what the test says: `taus[S]`, else `tau_value`.
struct LayerBench {
  explicit LayerBench(Assembly a) : assembly(std::move(a)) {}
  Assembly assembly;
  LiaisonGraph graph = find_contacts(assembly);
  std::unique_ptr<GeometryEngine> engine = make_exact_engine(assembly);
  PlanOptions options;
  FreedomMemo freedoms;
  PoseMemo poses{assembly};
  detail::RemovalCache cache{assembly, graph, *engine, options.removal, detail::RemovalMemory{}, freedoms, poses};
  std::map<std::vector<std::size_t>, double> taus;
  double tau_value = 0;
  detail::LayerContext ctx() {
    return {assembly,
            graph,
            *engine,
            options,
            removal_tolerance(options.removal, graph, assembly),
            cache,
            [this](const std::vector<std::size_t>& S) {
              const auto it = taus.find(S);
              return it != taus.end() ? it->second : tau_value;
            },
            {}};
  }
  detail::NodeState node() const {
    detail::NodeState n;
    n.id = 0;
    for (std::size_t p = 0; p < assembly.parts.size(); ++p) n.parts.push_back(p);
    n.base = assembly.base_part(n.parts);
    n.gravity = assembly.gravity;
    return n;
  }
};

/// The removals of a layer, as the sets that moved, in order.
inline std::vector<std::vector<std::size_t>> moved(const detail::Layer& layer) {
  std::vector<std::vector<std::size_t>> out;
  for (const detail::LayerRemoval& r : layer.removals) out.push_back(r.moving);
  return out;
}

}  // namespace test

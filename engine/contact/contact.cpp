// Contact detection: surface samples on one part, exact closest points on the other through an
// Embree BVH (Embree is seen only here and in the exact engine).
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>

#include "blockplan/contact.hpp"
#include "blockplan/contact_memo.hpp"
#include "blockplan/error.hpp"
#include "box_sweep.hpp"
#include "closest_on_triangle.hpp"
#include "embree_mesh.hpp"
#include "repeated_pairs.hpp"
#include "sliding_walls.hpp"
#include "surface_samples.hpp"

namespace blockplan {
namespace {

double distance_to(const TriMesh& mesh, Eigen::Index t, const Eigen::Vector3d& p) {
  return detail::triangle_distance(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
}

/// One part's triangles in an Embree BVH, answering "which triangles lie within r".
class SurfaceIndex {
 public:
  SurfaceIndex(RTCDevice device, const TriMesh& mesh) : mesh_(mesh), scene_(device) {
    RTCGeometry geometry = detail::embree_triangles(device, mesh);
    rtcAttachGeometry(scene_.get(), geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_.get());
  }

  struct Hit {
    double distance;
    int triangle;
    const Eigen::Vector3d* normal = nullptr;  ///< the triangle's unit normal, where known
  };

  /// The closest point of the surface within `radius` of p (ties to the lowest index).
  std::optional<Hit> closest(const Eigen::Vector3d& p, double radius) const {
    struct Query {
      const TriMesh* mesh;
      Eigen::Vector3d p;
      Hit best;
    } query{&mesh_, p, {radius, -1}};
    ask(p, radius, &query, [](RTCPointQueryFunctionArguments* args) -> bool {
      auto* query = static_cast<Query*>(args->userPtr);
      const auto t = static_cast<int>(args->primID);
      const double d = distance_to(*query->mesh, t, query->p);
      Hit& best = query->best;
      if (d <= best.distance && (d < best.distance || t < best.triangle || best.triangle < 0)) best = {d, t};
      return false;  // keep the float search radius: it only prunes
    });
    if (query.best.triangle < 0) return std::nullopt;
    return query.best;
  }

  /// A triangle near a point, with its plane: |normal · x − offset| bounds x's distance to it from below.
  struct Near {
    int triangle;
    Eigen::Vector3d normal;  ///< unit
    double offset;
    Box3 box;  ///< the triangle's
  };

  /// The triangles within `radius` of p (distances in double precision; the float BVH only
  /// prunes, with a margin), in index order, into `out`; or more than `most` of them, some.
  void near(const Eigen::Vector3d& p, double radius, std::size_t most, std::vector<Near>& out) const {
    out.clear();
    struct Query {
      const TriMesh* mesh;
      Eigen::Vector3d p;
      double radius;
      std::size_t most;
      std::vector<Near>* out;
    } query{&mesh_, p, radius, most, &out};
    ask(p, radius, &query, [](RTCPointQueryFunctionArguments* args) -> bool {
      auto* query = static_cast<Query*>(args->userPtr);
      const auto t = static_cast<Eigen::Index>(args->primID);
      if (distance_to(*query->mesh, t, query->p) > query->radius) return false;
      const Eigen::Vector3d n = query->mesh->unit_normal(t);
      Box3 box;
      for (int k = 0; k < 3; ++k) box.extend(query->mesh->corner(t, k));
      query->out->push_back({static_cast<int>(t), n, n.dot(query->mesh->corner(t, 0)), box});
      if (query->out->size() <= query->most) return false;
      args->query->radius = 0;  // enough: the query ends
      return true;
    });
    std::sort(out.begin(), out.end(), [](const Near& x, const Near& y) { return x.triangle < y.triangle; });
  }

  /// The closest point of the surface within `radius` of p among `triangles` (ties to the lowest
  /// index), which must hold every triangle within `radius` of p. A triangle whose plane or box
  /// lies farther than the best so far is not looked at closer (most of them, on a planar contact).
  std::optional<Hit> closest_among(const std::vector<Near>& triangles, const Eigen::Vector3d& p, double radius) const {
    Hit best{radius, -1};
    const double slack = 1e-12 * (1 + p.cwiseAbs().maxCoeff());  // the planes' rounding
    for (const Near& n : triangles) {                            // in index order: the first of equals stays
      if (std::abs(n.normal.dot(p) - n.offset) > best.distance + slack) continue;
      if (n.box.squaredExteriorDistance(p) > (best.distance + slack) * (best.distance + slack)) continue;
      const double d = distance_to(mesh_, n.triangle, p);
      if (d < best.distance || (d == best.distance && best.triangle < 0)) best = {d, n.triangle, &n.normal};
    }
    if (best.triangle < 0) return std::nullopt;
    return best;
  }

 private:
  /// Embree's point query about p reaching `radius` (widened for the float BVH): visit(args) for
  /// each triangle it does not rule out, args->userPtr = state.
  void ask(const Eigen::Vector3d& p, double radius, void* state, RTCPointQueryFunction visit) const {
    RTCPointQuery q = detail::embree_point_query(p, radius * (1 + 1e-3) + 1e-5 * (1 + p.cwiseAbs().maxCoeff()));
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene_.get(), &q, &context, visit, state);
  }

  const TriMesh& mesh_;
  detail::EmbreeScene scene_;
};

/// A sampled triangle of at least kListFrom samples has the triangles near it listed once; up to
/// kBruteForce of them, its samples look through them all rather than query the BVH each.
constexpr int kListFrom = 8;
constexpr std::size_t kBruteForce = 32;

struct Sample {
  Eigen::Vector3d normal;  // part a's outward normal at the sample
  double area;
};

std::vector<ContactNormal> cluster(const std::vector<Sample>& samples, double cos_angle) {
  std::vector<Eigen::Vector3d> sum;  // area-weighted normal sums
  std::vector<ContactNormal> out;
  for (const Sample& s : samples) {
    std::size_t k = 0;
    for (; k < out.size(); ++k)
      if (out[k].direction.dot(s.normal) >= cos_angle) break;
    if (k == out.size()) {
      out.push_back({s.normal, 0});
      sum.emplace_back(Eigen::Vector3d::Zero());
    }
    out[k].area += s.area;
    sum[k] += s.area * s.normal;
    out[k].direction = sum[k].normalized();
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ContactNormal& p, const ContactNormal& q) { return p.area > q.area; });
  return out;
}

}  // namespace

double default_contact_tolerance(const Assembly& assembly) { return 5e-4 * assembly.bounds().diagonal().norm(); }

/// The parts of R that touch S, in index order.
std::vector<std::size_t> touching(const LiaisonGraph& graph, const std::vector<std::size_t>& S,
                                  const std::vector<std::size_t>& R) {
  std::vector<char> in_s(graph.part_count, 0), in_r(graph.part_count, 0);
  for (std::size_t p : S) in_s[p] = 1;
  for (std::size_t p : R) in_r[p] = 1;
  std::vector<std::size_t> out;
  auto take = [&](const Contact& c) {
    if (in_s[c.a] && in_r[c.b]) out.push_back(c.b);
    if (in_s[c.b] && in_r[c.a]) out.push_back(c.a);
  };
  if (graph.contacts_of.size() == graph.part_count) {
    for (std::size_t p : S)
      for (std::size_t k : graph.contacts_of[p]) take(graph.contacts[k]);
  } else {
    for (const Contact& c : graph.contacts) take(c);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::vector<std::size_t>> connected_pieces(const LiaisonGraph& graph,
                                                       const std::vector<std::size_t>& parts) {
  // union–find over the parts, by position in `parts`
  std::vector<std::ptrdiff_t> slot(graph.part_count, -1);
  for (std::size_t k = 0; k < parts.size(); ++k) slot[parts[k]] = static_cast<std::ptrdiff_t>(k);
  std::vector<std::size_t> parent(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) parent[k] = k;
  auto root = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  auto join = [&](const Contact& c) {
    if (slot[c.a] < 0 || slot[c.b] < 0) return;
    const std::size_t ra = root(static_cast<std::size_t>(slot[c.a])), rb = root(static_cast<std::size_t>(slot[c.b]));
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  };
  // the parts' own contacts where the graph is indexed and they are fewer (the makespan search
  // asks for the pieces of small sets of a 1,000-part tower thousands of times); the pieces are
  // the same whichever order the contacts are joined in
  const bool indexed = graph.contacts_of.size() == graph.part_count;
  std::size_t own = 0;
  if (indexed)
    for (std::size_t p : parts) own += graph.contacts_of[p].size();
  if (indexed && own < graph.contacts.size()) {
    for (std::size_t p : parts)
      for (std::size_t k : graph.contacts_of[p]) join(graph.contacts[k]);
  } else {
    for (const Contact& c : graph.contacts) join(c);
  }
  std::vector<std::size_t> sorted = parts;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::vector<std::size_t>> pieces;
  std::vector<std::ptrdiff_t> piece_of_root(parts.size(), -1);
  for (std::size_t p : sorted) {
    const std::size_t r = root(static_cast<std::size_t>(slot[p]));
    if (piece_of_root[r] < 0) piece_of_root[r] = static_cast<std::ptrdiff_t>(pieces.size()), pieces.emplace_back();
    pieces[static_cast<std::size_t>(piece_of_root[r])].push_back(p);
  }
  return pieces;
}

const Contact* LiaisonGraph::find(std::size_t i, std::size_t j) const {
  const std::size_t a = std::min(i, j), b = std::max(i, j);
  const auto it = std::lower_bound(
      contacts.begin(), contacts.end(), std::make_pair(a, b),
      [](const Contact& c, const std::pair<std::size_t, std::size_t>& key) { return std::make_pair(c.a, c.b) < key; });
  return it != contacts.end() && it->a == a && it->b == b ? &*it : nullptr;
}

std::vector<std::size_t> LiaisonGraph::neighbours(std::size_t i) const {
  std::vector<std::size_t> out;
  auto take = [&](const Contact& c) {
    if (c.a == i) out.push_back(c.b);
    else if (c.b == i) out.push_back(c.a);
  };
  if (contacts_of.size() == part_count && i < part_count) {
    for (std::size_t k : contacts_of[i]) take(contacts[k]);
  } else {
    for (const Contact& c : contacts) take(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

/// The samples of one part's surface that face the other part within the tolerance, from the part
/// named first into the second: one sampled triangle at a time, the other part's triangles near it
/// listed once where it holds many samples (most triangles sampled lie near none, the region being
/// two grown boxes' overlap, and most others near a few); a triangle of few samples, or near many
/// triangles, has its samples query the BVH one by one.
class PairSampler {
 public:
  PairSampler(const Part& sampled, const Part& other, const SurfaceIndex& other_index, bool from_sampled, double tol,
              double cos_facing, std::vector<Sample>& out)
      : sampled_(sampled),
        other_(other),
        index_(other_index),
        from_sampled_(from_sampled),
        tol_(tol),
        cos_facing_(cos_facing),
        out_(out) {}

  /// Whether any of the other part's triangles lie within reach of sampled triangle t.
  bool within_reach(Eigen::Index t, int sample_count) {
    listed_ = false;
    if (sample_count < kListFrom) return true;
    const TriMesh& m = sampled_.mesh;
    const Eigen::Vector3d centre = (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2)) / 3;
    double radius = 0;
    for (int k = 0; k < 3; ++k) radius = std::max(radius, (m.corner(t, k) - centre).norm());
    // (margins for the rounding of samples and centre)
    index_.near(centre, radius * (1 + 1e-9) + tol_ + 1e-12 * (1 + centre.cwiseAbs().maxCoeff()), kBruteForce, near_);
    listed_ = near_.size() <= kBruteForce;
    return !near_.empty();
  }

  /// Keeps sample p of triangle t if the other part's nearest surface within the tolerance faces it.
  void sample(Eigen::Index t, const Eigen::Vector3d& p, double weight) {
    const auto hit = listed_ ? index_.closest_among(near_, p, tol_) : index_.closest(p, tol_);
    if (!hit) return;
    if (t != normal_of_) normal_ = sampled_.mesh.unit_normal(t), normal_of_ = t;
    if (normal_.dot(hit->normal ? *hit->normal : other_.mesh.unit_normal(hit->triangle)) > -cos_facing_) return;
    out_.push_back({from_sampled_ ? normal_ : Eigen::Vector3d(-normal_), weight});
  }

 private:
  const Part &sampled_, &other_;
  const SurfaceIndex& index_;
  const bool from_sampled_;  ///< the sampled part is the pair's first
  const double tol_, cos_facing_;
  std::vector<Sample>& out_;
  std::vector<SurfaceIndex::Near> near_;
  bool listed_ = false;          ///< `near_` holds the current triangle's neighbours
  Eigen::Index normal_of_ = -1;  ///< the sampled triangle whose unit normal `normal_` is
  Eigen::Vector3d normal_;
};

/// The contact search over an assembly (find_contacts): candidate pairs by their grown boxes, a
/// fastened joint's contact from the joint, every other pair's from surface samples.
class ContactSearch {
 public:
  ContactSearch(const Assembly& assembly, const ContactOptions& options)
      : assembly_(assembly),
        options_(options),
        tol_(options.distance_tolerance > 0 ? options.distance_tolerance : default_contact_tolerance(assembly)),
        cos_facing_(std::cos(options.facing_angle_deg * M_PI / 180)),
        cos_cluster_(std::cos(options.cluster_angle_deg * M_PI / 180)) {
    const std::size_t n = assembly.parts.size();
    // broad phase: sort and sweep on x over boxes grown by the tolerance
    grown_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      grown_[i] = assembly.parts[i].mass.bounds;
      grown_[i].min().array() -= tol_;
      grown_[i].max().array() += tol_;
    }
    pairs_ = detail::intersecting_box_pairs(grown_);
    found_.resize(pairs_.size());
    band_.assign(pairs_.size(), options.bore_band_deg);
  }

  LiaisonGraph run() {
    contacts_of_joints();
    find_repeats();
    take_remembered();
    index_examined_parts();
    examine_pairs();
    remember();
    copy_repeats();
    LiaisonGraph graph;
    graph.part_count = assembly_.parts.size();
    graph.distance_tolerance = tol_;
    std::vector<double> bands;
    for (std::size_t k = 0; k < found_.size(); ++k)
      if (found_[k]) graph.contacts.push_back(std::move(*found_[k])), bands.push_back(band_[k]);
    detail::unify_slide_axes(graph.contacts, bands, graph.part_count);
    index_contacts(graph);
    return graph;
  }

 private:
  /// A fastened joint's contact is the fit itself: the faces found inside the interference (thread
  /// flanks, say) would lock what the fit lets slide, so jointed pairs are not sampled.
  void contacts_of_joints() {
    const auto& joints = assembly_.joints;  // sorted by (a, b), as the pairs are
    for (std::size_t k = 0, next = 0; k < pairs_.size(); ++k) {
      const auto [a, b] = pairs_[k];
      while (next < joints.size() && std::make_pair(joints[next].a, joints[next].b) < std::make_pair(a, b)) ++next;
      if (next < joints.size() && joints[next].a == a && joints[next].b == b) {
        const Joint& joint = joints[next];
        found_[k] = Contact{a, b, 0.5 * joint.area, joint_normals(joint),  // one side of the layer
                            joint.kind == JointKind::planar ? Eigen::Vector3d::Zero() : joint.axis};
      }
    }
  }

  /// The pairs to examine: each not a joint and not a repeat of an earlier one
  /// (ContactOptions::share_repeated_pairs), in pair order.
  void find_repeats() {
    std::vector<char> eligible(pairs_.size());
    for (std::size_t k = 0; k < pairs_.size(); ++k) eligible[k] = !found_[k];
    if (options_.share_repeated_pairs) {
      repeat_of_ = detail::repeated_pairs(assembly_, pairs_, eligible);
    } else {
      repeat_of_.resize(pairs_.size());
      std::iota(repeat_of_.begin(), repeat_of_.end(), std::size_t{0});
    }
    for (std::size_t k = 0; k < pairs_.size(); ++k)
      if (eligible[k] && repeat_of_[k] == k) examined_.push_back(k);
  }

  /// The pairs to examine that ContactOptions::memo holds, taken from it and no longer examined.
  void take_remembered() {
    if (!options_.memo) return;
    std::vector<std::size_t> left;
    for (std::size_t k : examined_)
      if (const ContactMemo::Pair* known = options_.memo->find(pairs_[k].first, pairs_[k].second)) {
        found_[k] = known->contact;
        band_[k] = known->band_deg;
      } else {
        left.push_back(k);
      }
    examined_ = std::move(left);
  }

  /// The pairs examined, as sampled, into ContactOptions::memo.
  void remember() {
    if (!options_.memo) return;
    for (std::size_t k : examined_) options_.memo->keep(pairs_[k].first, pairs_[k].second, {found_[k], band_[k]});
  }

  /// An Embree index for every part of a pair examined (either side may be the one queried).
  void index_examined_parts() {
    index_.resize(assembly_.parts.size());
    for (std::size_t k : examined_)
      for (std::size_t p : {pairs_[k].first, pairs_[k].second})
        if (!index_[p]) index_[p] = std::make_unique<SurfaceIndex>(device_.get(), assembly_.parts[p].mesh);
  }

  /// The pairs examined, across threads; each thread keeps its sample buffer from pair to pair
  /// (a fresh one a pair faulted its pages in: a fifth of the time).
  void examine_pairs() {
    std::mutex progress_mutex;
    std::size_t done = 0;
    const std::size_t total = examined_.size(), report_every = std::max<std::size_t>(1, total / 100);
#pragma omp parallel
    {
      std::vector<Sample> samples;
#pragma omp for schedule(dynamic, 4)
      for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(total); ++i) {
        examine(examined_[static_cast<std::size_t>(i)], samples);
        if (options_.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          if (++done % report_every == 0 || done == total) options_.progress(done, total);
        }
      }
    }
  }

  /// Each repeated pair gets the contact of the pair it repeats, translated: the same normals.
  void copy_repeats() {
    for (std::size_t k = 0; k < repeat_of_.size(); ++k) {
      const std::size_t first = repeat_of_[k];
      if (first == k || !found_[first]) continue;
      found_[k] = *found_[first];
      found_[k]->a = pairs_[k].first;
      found_[k]->b = pairs_[k].second;
      band_[k] = band_[first];
    }
  }

  /// Pair k's contact from samples of its smaller part, whose facets are the finer ones near it.
  void examine(std::size_t k, std::vector<Sample>& samples) {
    const auto [a, b] = pairs_[k];
    const Part &pa = assembly_.parts[a], &pb = assembly_.parts[b];
    const bool sample_a = pa.mass.bounds.sizes().maxCoeff() <= pb.mass.bounds.sizes().maxCoeff();
    const Part &sampled = sample_a ? pa : pb, &other = sample_a ? pb : pa;
    samples.clear();
    PairSampler sampler(sampled, other, *index_[sample_a ? b : a], sample_a, tol_, cos_facing_, samples);
    detail::sample_surface_in_box(
        sampled.mesh, grown_[a].intersection(grown_[b]),
        sampled.mass.bounds.sizes().maxCoeff() / options_.samples_across,
        [&](Eigen::Index t, int count) { return sampler.within_reach(t, count); },
        [&](Eigen::Index t, const Eigen::Vector3d& p, double weight) { sampler.sample(t, p, weight); });
    if (!samples.empty()) contact_of(k, samples);
  }

  /// The samples of pair k clustered into its contact normals (the clusters too small to count
  /// left out), and the walls of a bore or slide straightened onto its axis.
  void contact_of(std::size_t k, const std::vector<Sample>& samples) {
    const auto [a, b] = pairs_[k];
    Contact c;
    c.a = a;
    c.b = b;
    const double floor =
        options_.min_area_fraction * std::min(assembly_.parts[a].mass.area, assembly_.parts[b].mass.area);
    for (ContactNormal& cn : cluster(samples, cos_cluster_))
      if (cn.area >= floor) {
        c.area += cn.area;
        c.normals.push_back(cn);
      }
    if (const auto slide = detail::slide_axis(c.normals, options_.bore_band_deg, options_.flank_band_deg)) {
      detail::straighten_walls(c.normals, slide->axis, slide->band_deg);
      c.slide_axis = slide->axis;
      band_[k] = slide->band_deg;
    }
    if (!c.normals.empty()) found_[k] = std::move(c);
  }

  const Assembly& assembly_;
  const ContactOptions& options_;
  const double tol_, cos_facing_, cos_cluster_;
  std::vector<Box3> grown_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::vector<std::size_t> repeat_of_;  ///< per pair, the first it repeats (detail::repeated_pairs), or itself
  std::vector<std::size_t> examined_;   ///< the pairs sampled
  detail::EmbreeDevice device_;
  std::vector<std::unique_ptr<SurfaceIndex>> index_;  ///< after the device: released before it
  std::vector<std::optional<Contact>> found_;
  std::vector<double> band_;  ///< of each contact's walls
};

}  // namespace

LiaisonGraph find_contacts(const Assembly& assembly, const ContactOptions& options) {
  return ContactSearch(assembly, options).run();
}

std::vector<ContactNormal> joint_normals(const Joint& joint) {
  if (joint.kind == JointKind::planar) return {{joint.axis, 0.5 * joint.area}};
  // around the axis: a ring of normals perpendicular to it, which leaves exactly the axis free
  constexpr int kRing = 16;
  const Eigen::Vector3d u = joint.axis.unitOrthogonal(), v = joint.axis.cross(u);
  std::vector<ContactNormal> out;
  for (int k = 0; k < kRing; ++k) {
    const double angle = 2 * M_PI * k / kRing;
    out.push_back({std::cos(angle) * u + std::sin(angle) * v, 0.5 * joint.area / kRing});
  }
  return out;
}

std::vector<Eigen::Vector3d> constraint_normals(const LiaisonGraph& graph, const std::vector<std::size_t>& moving,
                                                const std::vector<char>& is_reference) {
  std::vector<std::size_t> sorted_moving = moving, hits;
  std::sort(sorted_moving.begin(), sorted_moving.end());
  auto is_moving = [&](std::size_t p) { return std::binary_search(sorted_moving.begin(), sorted_moving.end(), p); };
  if (graph.contacts_of.size() == graph.part_count) {
    // through the moving parts' own contacts: the cost follows their contacts, not the assembly
    for (std::size_t s : sorted_moving)
      for (std::size_t k : graph.contacts_of[s]) {
        const Contact& c = graph.contacts[k];
        const std::size_t other = c.a == s ? c.b : c.a;
        if (!is_moving(other) && is_reference[other]) hits.push_back(k);
      }
    std::sort(hits.begin(), hits.end());  // contact order, as a full scan gives
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  } else {
    for (std::size_t k = 0; k < graph.contacts.size(); ++k) {
      const Contact& c = graph.contacts[k];
      if ((is_moving(c.a) && !is_moving(c.b) && is_reference[c.b]) ||
          (is_moving(c.b) && !is_moving(c.a) && is_reference[c.a]))
        hits.push_back(k);
    }
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t k : hits) {
    const Contact& c = graph.contacts[k];
    const bool a_is_reference = !is_moving(c.a);  // normals point from a into b
    for (const auto& cn : c.normals) out.push_back(a_is_reference ? cn.direction : Eigen::Vector3d(-cn.direction));
  }
  return out;
}

std::vector<Eigen::Vector3d> constraint_normals(const LiaisonGraph& graph, const std::vector<std::size_t>& moving,
                                                const std::vector<std::size_t>& reference) {
  std::vector<char> is_reference(graph.part_count, 0);
  for (std::size_t p : reference) is_reference[p] = 1;
  return constraint_normals(graph, moving, is_reference);
}

void index_contacts(LiaisonGraph& graph) {
  graph.contacts_of.assign(graph.part_count, {});
  for (std::size_t k = 0; k < graph.contacts.size(); ++k) {
    graph.contacts_of[graph.contacts[k].a].push_back(k);
    graph.contacts_of[graph.contacts[k].b].push_back(k);
  }
}

}  // namespace blockplan

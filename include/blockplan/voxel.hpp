// Solid voxelisation of an assembly into OctoMap trees: one OcTree per part and one labelled scene
// tree that says which part fills each voxel.
//
// Voxels are OctoMap's own grid cells (centres at VoxelScene::origin + (key − 32768 + ½)·resolution).
// A voxel belongs to a part when its centre lies inside the part's closed mesh; the centres of two
// touching parts never coincide with both, so the part voxels partition the occupied space.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/voxel_options.hpp"

namespace blockplan {

struct VoxelSceneData;  // engine/voxel/voxel_scene_data.hpp: the octrees, keys and label grid

/// A part's voxels, as figures.
struct PartVoxels {
  std::size_t voxel_count = 0;  ///< the part's voxels
  double mesh_volume = 0;       ///< model units³
  double voxel_volume = 0;      ///< voxel_count · resolution³
  double relative_error() const { return (voxel_volume - mesh_volume) / mesh_volume; }
};

/// How the label grid holds the scene (LabelGrid's bricks): for `voxelize`'s report.
struct VoxelGridStats {
  int brick = 0;            ///< voxels along a brick's side
  std::size_t bricks = 0;   ///< bricks that hold parts
  std::size_t uniform = 0;  ///< of them, filled by one part
  std::size_t packed = 0;   ///< holding two bits a voxel (air and up to three parts)
  std::size_t memory_bytes = 0;
};

/// The voxelised assembly: figures and findings here, the occupancy structures behind data()
/// (OctoMap trees, keys and the label grid, which only the engine's stages read). Move-only.
class VoxelScene {
 public:
  VoxelScene();
  ~VoxelScene();
  VoxelScene(VoxelScene&&) noexcept;
  VoxelScene& operator=(VoxelScene&&) noexcept;

  double resolution = 0;
  /// The model point at OctoMap's coordinate origin: trees hold (point − origin). Within a quarter
  /// voxel of zero, placed so that the assembly's bounds centre is a voxel boundary or centre (the
  /// grid is then symmetric about the assembly's mid-planes, as mirrored parts are); a whole number
  /// of voxels further, to about that centre, where the assembly lies beyond the key range from zero
  /// (CAD exports in a vehicle's or a building's coordinates).
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<PartVoxels> parts;  ///< in assembly order
  std::vector<Warning> warnings;
  /// Of `warnings`, those of parts the voxels do not see (a speck with no voxel, a part thinner
  /// than two voxels at the default edge): the planner's exact confirmation answers for them, and
  /// its report names them.
  std::vector<Warning> unseen;
  /// One flag per part: slender for the grid (slender_parts at VoxelOptions::slender_cells), so the
  /// voxel engine traces rays through it on its mesh. Its voxels are in the grid all the same.
  std::vector<char> slender;
  std::size_t slender_count() const;

  std::size_t conflicts() const;  ///< voxels claimed by two parts (kept by the first)
  std::size_t voxel_count() const;
  std::size_t memory_bytes() const;  ///< octrees, key lists and the grid as held now
  VoxelGridStats grid_stats() const;

  /// Index of the part containing `point` (model units), else -1.
  int part_at(const Eigen::Vector3d& point) const;

  const VoxelSceneData& data() const { return *data_; }
  VoxelSceneData& data() { return *data_; }

 private:
  std::unique_ptr<VoxelSceneData> data_;
};

/// The assembly's bounding-box diagonal / 256, or half the thinnest part's smallest extent if that
/// is finer (no part vanishes at the default) — except specks (is_speck), which would drive the
/// edge down for the whole assembly: their neighbours set it. Never finer than
/// coarsest_default_resolution.
double default_resolution(const Assembly& assembly);

/// The finest edge the default may take: the parts fill at most max(2²², 2¹⁶ · parts) voxels
/// (Σ volume / edge³; 256 MiB at a few parts, more for many) and the assembly fits OctoMap's key
/// range about its centre. A part so thin that it needs a finer edge (a 0.2 mm foil on a 1 m frame)
/// is voxelised as well as this edge allows and named in a warning (`thin`); the planner's exact
/// confirmation answers for it, as for a speck. Asked for explicitly, any edge is taken or refused.
double coarsest_default_resolution(const Assembly& assembly);

/// A part far below the assembly's scale: its smallest extent under 1/64 of the assembly's own voxel
/// edge (diagonal / 256), e.g. a 1 µm feature exported beside a 100 mm plate. At the default edge it
/// may get no voxel; it is named in a warning, and the planner's exact confirmation of every free
/// voxel sweep (make_confirmed_engine) answers for it.
bool is_speck(const Assembly& assembly, const Part& part);

/// Parts a grid of edge `resolution` (model units) cannot resolve along a ray: slender ones, whose
/// mean cross-section — volume over the longest side of the bounding box, model units² — is under
/// (cells · resolution)²: screws, pins and axles at an edge the rest of the assembly sets. A ray
/// crosses them in one or two voxels, so whether it meets one at a given distance is a coin toss
/// at the voxel's scale. One flag per part; cells = 0 flags none.
std::vector<char> slender_parts(const Assembly& assembly, double resolution, double cells);

/// What voxelising at `resolution` would take, without doing it.
struct VoxelEstimate {
  std::size_t voxels = 0;  ///< expected count (Σ part volume / resolution³)
  /// expected peak memory: of the scene the planner holds, which follows the parts' surfaces; or,
  /// where every voxel's key or an octree is kept (`keys_or_trees`), of those, which follow volume
  std::size_t bytes = 0;
};
VoxelEstimate estimate_voxels(const Assembly& assembly, double resolution, bool keys_or_trees = false);

/// Half the machine's physical memory: the default of every --memory-budget (voxels, the DIG).
std::size_t default_memory_budget();
/// "1.5 GiB", "12 MiB", "3 KiB": byte counts in messages.
std::string bytes_text(double bytes);

/// Voxelises every part (OpenMP across parts) and builds the labelled scene. Identical trees for any
/// thread count. Throws Error(limit) when the grid exceeds OctoMap's 16-bit key range or the memory
/// estimate exceeds the budget (the message names a resolution that fits), Error(input) when a part
/// gets no voxel at all. Parts losing more than volume_warning of their volume become warnings.
VoxelScene voxelize(const Assembly& assembly, const VoxelOptions& options = {});

/// Writes DIR/<part>.bt (one OcTree per part, built here if the scene holds none) and DIR/scene.ot
/// (a ColorOcTree coloured by part), both readable by octovis, from the parts' keys (a scene voxelised
/// without VoxelOptions::keep_keys is refused). Part names are made file-safe. Returns the files
/// written.
std::vector<std::filesystem::path> write_octrees(const VoxelScene& scene, const Assembly& assembly,
                                                 const std::filesystem::path& dir);

/// A distinct, stable colour for part `index` (golden-angle hues), shared by every picture.
std::array<std::uint8_t, 3> part_colour(std::size_t index);

}  // namespace blockplan

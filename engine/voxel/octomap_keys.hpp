// Internal: OctoMap's key grid as the voxeliser and the voxel engine address it.
#pragma once

namespace blockplan::detail {

/// OctoMap 1.9.7 trees have depth 16: key k covers [k − 32768, k − 32767)·resolution.
constexpr int kKeyOffset = 32768;
constexpr int kKeyMax = 65535;

}  // namespace blockplan::detail

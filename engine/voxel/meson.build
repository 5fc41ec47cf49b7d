# voxel: the parts rasterised into label grids and OctoMap trees (the VoxelScene).
voxel_lib = static_library('blockplan_voxel',
  'column_raster.cpp', 'label_grid.cpp', 'label_octree.cpp', 'octree_build.cpp', 'voxelize.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, octomap_dep, openmp_dep],
  pic : true)
# what other stages may include of this one: the scene's grid and keys (geometry), column rasters
# (assembly); they carry OctoMap's headers
voxel_internals = declare_dependency(include_directories : include_directories('.'), dependencies : octomap_dep)

# geometry: the GeometryEngine's two questions (rays, sweeps) on voxels or on meshes.
# The exact engine's files (Embree) compiled one by one, as the contact search's (contact/).
geometry_exact_lib = static_library('blockplan_geometry_exact',
  'exact_engine.cpp', 'exact_sweep.cpp', 'collision_proof.cpp', 'convex_facets.cpp', 'facet_prism.cpp', 'mesh_rays.cpp', 'box_index.cpp',
  override_options : ['unity=off'],
  include_directories : inc,
  dependencies : [eigen_dep, embree_internals, openmp_dep, mesh_internals, contact_internals],
  pic : true)
geometry_lib = static_library('blockplan_geometry',
  'axis_runs.cpp', 'geometry_engine.cpp', 'voxel_engine.cpp', 'confirmed_engine.cpp', 'remembering_engine.cpp',
  'sweep_memo.cpp', 'copies_engine.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, openmp_dep, voxel_internals, embree_internals, contact_internals],
  link_whole : geometry_exact_lib,
  pic : true)
# what the tests may include of this one (convex_facets.hpp, the exact sweep's facets)
geometry_internals = declare_dependency(include_directories : include_directories('.'))

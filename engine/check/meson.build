# check: the second opinion verify asks for (sampled and penetration sweeps), sharing no code
# with the engines' sweeps.
check_lib = static_library('blockplan_check',
  'feature_edges.cpp', 'footprint.cpp', 'penetration_sweep.cpp', 'sampled_sweep.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, openmp_dep, mesh_internals],
  pic : true)

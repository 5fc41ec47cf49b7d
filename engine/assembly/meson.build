# assembly: parts, joints and units from assembly.json, a folder of meshes or STEP; overlaps.
# The interference test's rays (Embree) in a file of its own, compiled alone (see contact/).
interference_lib = static_library('blockplan_interference',
  'interference.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, embree_internals, mesh_internals, openmp_dep],
  override_options : ['unity=off'],
  pic : true)
assembly_lib = static_library('blockplan_assembly',
  'assembly.cpp', 'file_write.cpp', 'names.cpp', 'text.cpp', 'assembly_load.cpp', 'assembly_write.cpp',
  'box_sweep.cpp', 'overlap.cpp', 'rigid_groups.cpp', 'step_isolated.cpp', 'step_read.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, json_dep, openmp_dep, voxel_internals, module_internals],
  link_whole : interference_lib,
  pic : true)
# OpenCASCADE's translation of STEP: the STEP module (engine/meson.build).
step_module_sources = files('step_translate.cpp')
step_module_deps = [eigen_dep, occt_dep]
# what other stages may include of this one: box_sweep.hpp (contact), rigid_join.hpp (decompose)
assembly_internals = declare_dependency(include_directories : include_directories('.'))

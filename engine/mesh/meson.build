# mesh: triangle meshes, their repair, the mesh file formats and the primitive shapes.
# CGAL stays inside the one file that triangulates polygons with holes.
prism_lib = static_library('blockplan_prism',
  'prism.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, cgal_dep],
  pic : true)
mesh_lib = static_library('blockplan_mesh',
  'mesh.cpp', 'mesh_repair.cpp', 'boundary_repair.cpp', 'primitives.cpp', 'mesh_io.cpp', 'ply_read.cpp',
  'stl_read.cpp', 'obj_read.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, module_internals],
  link_whole : prism_lib,
  # meson 1.0 expects a second unity file of a target of exactly unity_size sources that is linked
  # whole, and fails the build: these eight make one file of nine
  override_options : ['unity_size=9'],
  pic : true)
# Writing meshes goes through PCL (and VTK): the mesh writer module (engine/meson.build).
mesh_writer_module_sources = files('mesh_write_pcl.cpp')
mesh_writer_module_deps = [eigen_dep, pcl_dep]
# what other stages may include of this one: surface_samples.hpp (assembly, contact)
mesh_internals = declare_dependency(include_directories : include_directories('.'))

# mesh: triangle meshes, their repair, the mesh file formats and the primitive shapes.
# PCL (and through it VTK) is seen only by the readers and writers, so the rest of the engine
# compiles without its heavy headers and include paths.
mesh_io_lib = static_library('blockplan_mesh_io',
  'mesh_io.cpp', 'ply_read.cpp', 'stl_read.cpp', 'obj_read.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, pcl_dep],
  pic : true)
# CGAL likewise stays inside the one file that triangulates polygons with holes.
prism_lib = static_library('blockplan_prism',
  'prism.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, cgal_dep],
  pic : true)
mesh_lib = static_library('blockplan_mesh',
  'mesh.cpp', 'mesh_repair.cpp', 'boundary_repair.cpp', 'primitives.cpp',
  include_directories : inc,
  dependencies : [eigen_dep],
  link_whole : [mesh_io_lib, prism_lib],
  pic : true)
# what other stages may include of this one: surface_samples.hpp (assembly, contact)
mesh_internals = declare_dependency(include_directories : include_directories('.'))

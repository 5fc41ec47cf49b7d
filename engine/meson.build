# One static library per stage (engine/<stage>/meson.build), in the order they build on each
# other. Each declares its third-party dependencies, and the stages whose private headers it may
# include by the `<stage>_internals` dependencies it lists (docs/ARCHITECTURE.md, "Folders and what
# each may include"): a private header of a stage it does not list is not on its include path, and
# it fails to build. (tests/test_format.cpp refuses `#include "../"`, the way around that.)
# The heavy dependencies (PCL, VTK, OpenCASCADE, CGAL, Embree, tinygltf) sit in small libraries of
# their own inside their stage, so that only the files that use them see their headers.
error_lib = static_library('blockplan_error', 'error.cpp', include_directories : inc, pic : true)
subdir('mesh')
subdir('voxel')
subdir('embree')
subdir('assembly')
subdir('contact')
subdir('geometry')
subdir('blocking')
subdir('removal')
subdir('check')
subdir('decompose')
subdir('cases')
subdir('render')
subdir('gltf')

blockplan_lib = static_library('blockplan',
  link_whole : [error_lib, mesh_lib, voxel_lib, assembly_lib, contact_lib, geometry_lib, blocking_lib, removal_lib,
                check_lib, decompose_lib, cases_lib, render_lib, gltf_lib],
  pic : true)

# What apps and tests build against: our headers, Eigen (it appears in the public API), OpenMP for
# thread control. OctoMap's, PCL's, Embree's and OpenCASCADE's libraries are linked but their
# headers are not exposed (tests/test_format.cpp fails when a public header includes one).
blockplan_dep = declare_dependency(
  include_directories : inc,
  link_with : blockplan_lib,
  dependencies : [eigen_dep, openmp_dep, octomap_dep.partial_dependency(links : true),
                  pcl_visualization_dep.partial_dependency(links : true),
                  embree_dep.partial_dependency(links : true), occt_dep.partial_dependency(links : true)])

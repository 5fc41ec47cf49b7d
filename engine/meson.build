# One static library per stage (engine/<stage>/meson.build), in the order they build on each
# other. Each declares its third-party dependencies, and the stages whose private headers it may
# include by the `<stage>_internals` dependencies it lists (docs/ARCHITECTURE.md, "Folders and what
# each may include"): a private header of a stage it does not list is not on its include path, and
# it fails to build. (tests/test_format.cpp refuses `#include "../"`, the way around that.)
# CGAL, Embree and tinygltf sit in small libraries of their own inside their stage, so that only
# the files that use them see their headers; OpenCASCADE, PCL and VTK in modules, below.
error_lib = static_library('blockplan_error', 'error.cpp', include_directories : inc, pic : true)
subdir('module')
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
  link_whole : [error_lib, module_lib, mesh_lib, voxel_lib, assembly_lib, contact_lib, geometry_lib, blocking_lib, removal_lib,
                check_lib, decompose_lib, cases_lib, render_lib, gltf_lib],
  pic : true)

# The modules (module/module.hpp): the code that uses OpenCASCADE, PCL's writers and PCL's
# visualizer with VTK, each a shared object that the process loads when it first needs it, so that
# only a process that reads STEP, writes meshes or draws maps those libraries. Built here (where
# module.cpp looks in the build tree), installed in <libdir>/blockplan. Each holds its own copy of
# error.cpp and exports its entry point alone.
blockplan_modules = []
foreach name, spec : {'step' : [step_module_sources, step_module_deps],
                      'mesh-writer' : [mesh_writer_module_sources, mesh_writer_module_deps],
                      'render' : [render_module_sources, render_module_deps]}
  blockplan_modules += shared_module('blockplan-' + name, spec[0], 'error.cpp',
    include_directories : inc,
    dependencies : spec[1] + [module_internals],
    gnu_symbol_visibility : 'hidden',
    install : true,
    install_dir : get_option('libdir') / 'blockplan')
endforeach

# What apps and tests build against: our headers, Eigen (it appears in the public API), OpenMP for
# thread control. OctoMap's and Embree's libraries are linked but their headers are not exposed
# (tests/test_format.cpp fails when a public header includes one).
blockplan_dep = declare_dependency(
  include_directories : inc,
  link_with : blockplan_lib,
  dependencies : [eigen_dep, openmp_dep, octomap_dep.partial_dependency(links : true),
                  embree_dep.partial_dependency(links : true)])

# contact: the liaison graph (Embree), removal cones and their exact classification (CGAL).
# Compiled file by file even in unity builds: as one unit GCC optimises the contact search worse,
# and planning the 1,000-part module grid took 12.3 s instead of 8.4 s.
contact_lib = static_library('blockplan_contact',
  'contact.cpp', 'contact_memo.cpp', 'sliding_walls.cpp', 'freedom.cpp', 'freedom_memo.cpp', 'repeated_pairs.cpp', 'copy_index.cpp',
  'freedom_exact.cpp', 'cone_shape.cpp', 'hull_nearest.cpp',
  override_options : ['unity=off'],
  include_directories : inc,
  dependencies : [eigen_dep, cgal_dep, embree_internals, openmp_dep, assembly_internals, mesh_internals],
  pic : true)
# what other stages may include of this one: repeated_pairs.hpp (decompose: the search's twins),
# copy_index.hpp (geometry: sweeps of copies; removal: resting poses of copies)
contact_internals = declare_dependency(include_directories : include_directories('.'))

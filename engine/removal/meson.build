# removal: whether a set leaves along a straight line and what is left stands (stability: CGAL's
# hulls, in a file of its own, compiled alone).
stability_lib = static_library('blockplan_stability',
  'stability.cpp', 'pose_memo.cpp',
  include_directories : inc,
  # PoseMemo's prefetching thread; contact: which sets are copies of which
  dependencies : [eigen_dep, cgal_dep, dependency('threads'), contact_internals],
  pic : true)
removal_lib = static_library('blockplan_removal',
  'removal.cpp', 'axis_rest.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, openmp_dep],
  link_whole : stability_lib,
  pic : true)

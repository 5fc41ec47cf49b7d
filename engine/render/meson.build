# render: pictures of a plan and its motion. The visualizer (and VTK's rendering) is seen only by
# the one file that draws.
vtk_render_lib = static_library('blockplan_render_vtk',
  'render.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, octomap_dep, pcl_visualization_dep],
  pic : true)
render_lib = static_library('blockplan_render',
  'plan_pictures.cpp', 'plan_motion.cpp',
  include_directories : inc,
  dependencies : [eigen_dep],
  link_whole : vtk_render_lib,
  pic : true)

# render: pictures of a plan and its motion. The drawing (PCL's visualizer and VTK) is the render
# module (engine/meson.build), loaded by render_picture when a process first draws.
render_lib = static_library('blockplan_render',
  'plan_pictures.cpp', 'plan_motion.cpp', 'render_picture.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, module_internals],
  pic : true)
render_module_sources = files('render_vtk.cpp')
render_module_deps = [eigen_dep, pcl_visualization_dep]

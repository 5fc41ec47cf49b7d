# blocking: the disassembly interference graph (DIG) from the engine's rays.
blocking_lib = static_library('blockplan_blocking',
  'blocking.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, openmp_dep],
  pic : true)

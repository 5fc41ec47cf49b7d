# cases: the shipped products, the analytic fixtures and the generated assemblies.
cases_lib = static_library('blockplan_cases',
  'case.cpp', 'fixtures.cpp', 'generate.cpp', 'tiling.cpp', 'random_assembly.cpp', 'products.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, json_dep],
  pic : true)

# decompose: the planner (blocking reduction, the baselines, the makespan search), plans and their
# reports, the line schedule, verify, the study.
decompose_lib = static_library('blockplan_decompose',
  'baselines.cpp', 'blocking_groups.cpp', 'decompose.cpp', 'growth.cpp', 'layer.cpp', 'fallback_stages.cpp',
  'layer_options.cpp', 'makespan_exhaustive.cpp', 'makespan_search.cpp', 'removal_cache.cpp', 'stuck_cores.cpp',
  'node_digs.cpp', 'nuclei.cpp', 'part_set.cpp', 'pipeline.cpp', 'plan.cpp', 'schedule.cpp', 'study.cpp',
  'report.cpp', 'plan_text.cpp', 'verify.cpp', 'subassembly_splits.cpp',
  include_directories : inc,
  dependencies : [eigen_dep, json_dep, openmp_dep, assembly_internals],
  pic : true)
# what the tests may include of this one (the planner's units: layers, node DIGs, the searches)
decompose_internals = declare_dependency(include_directories : include_directories('.'))

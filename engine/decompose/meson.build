# decompose: the planner (blocking reduction, the baselines, the makespan search), plans and their
# reports, the line schedule, verify, the study.
decompose_sources = files(
  'baselines.cpp', 'blocking_groups.cpp', 'decompose.cpp', 'growth.cpp', 'layer.cpp', 'fallback_stages.cpp',
  'layer_options.cpp', 'makespan_exhaustive.cpp', 'makespan_search.cpp', 'removal_cache.cpp', 'stuck_cores.cpp',
  'node_digs.cpp', 'nuclei.cpp', 'part_set.cpp', 'pipeline.cpp', 'plan.cpp', 'schedule.cpp', 'study.cpp',
  'report.cpp', 'plan_text.cpp', 'verify.cpp', 'subassembly_splits.cpp')
# Meson 1.0 takes a unity library's objects for link_whole as count // unity_size + 1 units, one
# more than it builds when the count is a multiple (libblockplan.a then fails with "no known rule to
# make it"): refuse that count here, with the reason, rather than there.
if get_option('unity') == 'on' and decompose_sources.length() % get_option('unity_size') == 0
  error('engine/decompose has a multiple of unity_size sources (@0@): Meson 1.0 would look for one unity object too many; add or merge a source'.format(decompose_sources.length()))
endif
decompose_lib = static_library('blockplan_decompose', decompose_sources,
  include_directories : inc,
  dependencies : [eigen_dep, json_dep, openmp_dep, assembly_internals, contact_internals],
  pic : true)
# what the tests may include of this one (the planner's units: layers, node DIGs, the searches)
decompose_internals = declare_dependency(include_directories : include_directories('.'))

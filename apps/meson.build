cli_sources = files('blockplan.cpp', 'cli/common.cpp', 'cli/progress.cpp', 'cli/info.cpp', 'cli/voxelize.cpp',
  'cli/generate.cpp',
  'cli/contacts.cpp',
  'cli/dig.cpp',
  'cli/removable.cpp',
  'cli/plan.cpp',
  'cli/verify.cpp',
  'cli/simulate.cpp',
  'cli/compare.cpp',
  'cli/study.cpp',
  'cli/render.cpp',
  'cli/init.cpp')

blockplan_exe = executable('blockplan', cli_sources,
  dependencies : [blockplan_dep, cli11_dep, json_dep],
  cpp_args : ['-DBLOCKPLAN_VERSION="' + meson.project_version() + '"'],
  install : true)

executable('blockplan-cases', 'cases.cpp', dependencies : [blockplan_dep, cli11_dep])

if get_option('benchmarks')
  executable('blockplan-bench', 'bench.cpp', 'cli/progress.cpp', 'cli/common.cpp', dependencies : [blockplan_dep, cli11_dep])
endif

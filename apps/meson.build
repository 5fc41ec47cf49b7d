cli_sources = files('blockplan.cpp', 'cli/common.cpp', 'cli/progress.cpp', 'cli/info.cpp', 'cli/voxelize.cpp',
  'cli/generate.cpp',
  'cli/contacts.cpp',
  'cli/dig.cpp',
  'cli/removable.cpp',
  'cli/plan.cpp', 'cli/examples.cpp',
  'cli/verify.cpp',
  'cli/simulate.cpp',
  'cli/compare.cpp',
  'cli/study.cpp',
  'cli/render.cpp',
  'cli/animate.cpp',
  'cli/viewer_page.cpp',
  'cli/init.cpp')

# The viewer page (blockplan view): three.js from npm (scripts/bootstrap runs npm ci in apps/viewer),
# bundled with our script by esbuild into one classic script, inlined into page.html, and compiled
# into the executable, so that the page it writes needs no network and no files beside it.
if not import('fs').exists('viewer/node_modules/three/package.json')
  error('apps/viewer/node_modules has no three.js: run scripts/bootstrap (it runs npm ci in apps/viewer)')
endif
esbuild = find_program('esbuild')
viewer_bundle = custom_target('viewer-bundle',
  input : 'viewer/viewer.js',
  output : 'viewer.bundle.js',
  command : [esbuild, '@INPUT@', '--bundle', '--format=iife', '--minify', '--target=es2020', '--log-level=warning',
             '--outfile=@OUTPUT@'],
  depend_files : files('viewer/package-lock.json'))
viewer_page_cpp = custom_target('viewer-page',
  input : ['viewer/page.html', viewer_bundle],
  output : 'viewer_page_html.cpp',
  command : [find_program('python3'), files('viewer/embed.py'), '@INPUT@', '@OUTPUT@'])
cli_sources += viewer_page_cpp

# Instrumented (scripts/sanitize), the CLI's own code is built at -O0: it compiles 2.4 times
# faster than at the engine's -O1 (22 s against 9 s a unity chunk), and the work it asks for runs
# in the engine, which stays at -O1.
glue_args = get_option('b_sanitize') == 'none' ? [] : ['-O0']
blockplan_exe = executable('blockplan', cli_sources,
  dependencies : [blockplan_dep, cli11_dep, json_dep],
  cpp_args : ['-DBLOCKPLAN_VERSION="' + meson.project_version() + '"'] + glue_args,
  install : true)

executable('blockplan-cases', 'cases.cpp', dependencies : [blockplan_dep, cli11_dep])

if get_option('benchmarks')
  executable('blockplan-bench', 'bench.cpp', 'bench_objectives.cpp', 'cli/progress.cpp', 'cli/common.cpp', dependencies : [blockplan_dep, cli11_dep])
endif

# One doctest file per pipeline stage (tests/test_<stage>.cpp), each a meson test.
test_env = [
  '-DBLOCKPLAN_TEST_TMP="' + meson.current_build_dir() / 'tmp' + '"',
  '-DBLOCKPLAN_EXE="' + blockplan_exe.full_path() + '"',
  '-DBLOCKPLAN_SOURCE_ROOT="' + meson.project_source_root() + '"',
]
# The picture tests decode PNGs with libpng (VTK depends on it; bootstrap installs it by name).
libpng_dep = dependency('libpng')
test_main = static_library('test_main', 'test_main.cpp', dependencies : doctest_dep)

# The longest tests start first, so that the short ones fill the other cores beside them.
priorities = {'scale10k' : 40, 'decompose' : 30, 'pipeline' : 25, 'scale' : 20, 'check' : 15, 'schedule' : 10}
# The STEP tests write their files with OpenCASCADE's modelling (boxes, cylinders, booleans) too.
occt_modelling_dep = declare_dependency(dependencies : [occt_dep, cpp.find_library('TKPrim'), cpp.find_library('TKBO'),
                                                        cpp.find_library('TKShHealing')])
# The planner's stages are tested at their own headers, inside the engine: the decomposer's, the
# exact sweep's facets, the voxel stage's scene data (its octrees, keys and label grid, hence
# OctoMap), the engine's tinygltf, which the glTF test reads files back with, and the module loader.
private_headers = [decompose_internals, gltf_internals, geometry_internals, voxel_internals, module_internals,
                   contact_internals]
# The tests that exercise memory (the parsers, the voxeliser, the sweeps and the planner's core):
# suite 'memory', which scripts/sanitize runs under ASan + UBSan; the native pass runs every suite.
memory_stages = ['mesh', 'assembly', 'step', 'bad', 'interference', 'voxel', 'contact', 'removal', 'check',
                 'decompose', 'gltf', 'pipeline']
other_stages = ['format', 'cases', 'freedom', 'blocking', 'stages', 'paper', 'makespan', 'planning', 'determinism',
                'schedule', 'study', 'scale', 'scale10k', 'cli', 'render']
# Two executables, not one per stage: each test file parses doctest, Eigen and our headers and each
# executable links the whole engine, so 27 of them took a cold build 145 CPU-seconds; built in
# unity, two take 67. The memory stages' executable is all the sanitized pass builds.
# Each stage stays a meson test of its own, its file selected by doctest's --source-file.
test_groups = {'blockplan-memory-tests' : memory_stages, 'blockplan-tests' : other_stages}
test_executables = {}
foreach name, stages : test_groups
  sources = []
  foreach stage : stages
    sources += 'test_' + stage + '.cpp'
  endforeach
  test_executables += {name : executable(name, sources,
    dependencies : [blockplan_dep, doctest_dep, libpng_dep] + private_headers +
                   (name == 'blockplan-memory-tests' ? [occt_modelling_dep] : []),
    link_with : test_main,
    cpp_args : test_env,
    # the tests' own code is glue around the engine (optimised in its library): -O1 compiles it a
    # quarter faster than -O2, and the suite runs as fast (at -O0 instrumented, the sanitized
    # tests took 370 s instead of 217: the engine's inline code they compile runs slow)
    override_options : ['optimization=1'])}
endforeach
# Instrumented, the cases marked test::native_only (tests/support.hpp) took 86 of the sanitized
# pass's 316 test-seconds; the native pass runs them, and their code runs instrumented in the
# smaller cases beside them.
sanitized_exclusion = get_option('b_sanitize') == 'none' ? [] : ['--test-suite-exclude=native-only']
memory_targets = [blockplan_exe, test_executables['blockplan-memory-tests']] + blockplan_modules
foreach stage : memory_stages + other_stages
  exe = test_executables[stage in memory_stages ? 'blockplan-memory-tests' : 'blockplan-tests']
  # 'slow': the scale tests, left out of the sanitizer run (scripts/sanitize), which is several times slower
  # Tests run side by side, each with as many OpenMP threads as cores: OpenMP threads that spin
  # while they wait then take the cores from the other tests (the suite took 6 minutes instead of 3).
  test(stage, exe, args : ['--source-file=*/test_' + stage + '.cpp'] + sanitized_exclusion, depends : [blockplan_exe] + blockplan_modules, timeout : 900,
    is_parallel : true,
    suite : [stage.startswith('scale') ? 'slow' : 'fast'] + (stage in memory_stages ? ['memory'] : []),
    priority : priorities.get(stage, 0), env : ['OMP_WAIT_POLICY=PASSIVE'])
endforeach

# The viewer page in headless Chromium (tests/test_viewer.mjs; playwright-core and three.js come from
# apps/viewer/node_modules, Chromium from Debian). Suite 'browser': the sanitized run leaves it out, as
# the page is the same whatever the build.
test('viewer', find_program('node'),
  args : [files('test_viewer.mjs'), blockplan_exe.full_path(), meson.project_source_root(), meson.current_build_dir() / 'tmp'],
  depends : blockplan_exe, timeout : 900, is_parallel : true, suite : 'browser', priority : 15)

# Every plan.json matches docs/plan.schema.json (tests/plan_schema.py): the plans of each kind it
# writes, and every plan the suite left in its scratch folder, so it runs last and alone.
# (Debian's python3-jsonschema: the first python3 on the PATH may be another one, without it)
schema_python = import('python').find_installation('python3', modules : ['jsonschema'], required : false)
if not schema_python.found()
  schema_python = import('python').find_installation('/usr/bin/python3', modules : ['jsonschema'])
endif
test('plan_schema', schema_python,
  args : [files('plan_schema.py'), files('../docs/plan.schema.json'), blockplan_exe.full_path(),
          meson.project_source_root(), meson.current_build_dir() / 'tmp'],
  depends : blockplan_exe, timeout : 300, is_parallel : false, suite : 'fast', priority : -100)

if get_option('fuzz')
  subdir('fuzz')
endif
# what the sanitized pass builds: `ninja memory-tests` (with the fuzz targets when they are on)
alias_target('memory-tests', memory_targets)

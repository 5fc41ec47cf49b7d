# One doctest executable per pipeline stage (tests/test_<stage>.cpp), each a meson test.
test_env = [
  '-DBLOCKPLAN_TEST_TMP="' + meson.current_build_dir() / 'tmp' + '"',
  '-DBLOCKPLAN_EXE="' + blockplan_exe.full_path() + '"',
  '-DBLOCKPLAN_SOURCE_ROOT="' + meson.project_source_root() + '"',
]
# The picture tests decode PNGs with libpng (VTK depends on it; bootstrap installs it by name).
libpng_dep = dependency('libpng')
test_main = static_library('test_main', 'test_main.cpp', dependencies : doctest_dep)

# The longest tests start first, so that the short ones fill the other cores beside them.
priorities = {'scale10k' : 40, 'decompose' : 30, 'pipeline' : 25, 'scale' : 20, 'schedule' : 10}
# The STEP tests write their files with OpenCASCADE's modelling (boxes, cylinders, booleans) too.
occt_modelling_dep = declare_dependency(dependencies : [occt_dep, cpp.find_library('TKPrim'), cpp.find_library('TKBO'),
                                                        cpp.find_library('TKShHealing')])
foreach stage : ['format', 'mesh', 'assembly', 'step', 'interference', 'voxel', 'cases', 'contact', 'freedom', 'blocking', 'removal', 'check', 'stages', 'paper', 'makespan', 'decompose', 'planning', 'schedule', 'study', 'scale', 'scale10k', 'cli', 'render', 'bad', 'pipeline']
  exe = executable('test_' + stage, 'test_' + stage + '.cpp',
    dependencies : [blockplan_dep, doctest_dep] + (stage == 'render' ? [libpng_dep] : []) +
                   (stage == 'step' ? [occt_modelling_dep] : []),
    link_with : test_main,
    # the planner's stages are tested at their own headers, inside the engine
    include_directories : stage in ['stages', 'paper'] ? [include_directories('../engine/decompose')] : [],
    cpp_args : test_env)
  # 'slow': the scale tests, left out of the sanitizer run (scripts/sanitize), which is several times slower
  # Tests run side by side, each with as many OpenMP threads as cores: OpenMP threads that spin
  # while they wait then take the cores from the other tests (the suite took 6 minutes instead of 3).
  test(stage, exe, depends : blockplan_exe, timeout : 900, is_parallel : true,
    suite : stage.startswith('scale') ? 'slow' : 'fast', priority : priorities.get(stage, 0),
    env : ['OMP_WAIT_POLICY=PASSIVE'])
endforeach

if get_option('fuzz')
  subdir('fuzz')
endif

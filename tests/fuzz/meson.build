# libFuzzer targets (clang only): the engine is built with -fsanitize=fuzzer-no-link by .ci/run's
# sanitizer build, and only these executables link libFuzzer's main.
foreach target : ['assembly_json', 'mesh']
  executable('fuzz_' + target, 'fuzz_' + target + '.cpp',
    dependencies : [blockplan_dep],
    cpp_args : ['-fsanitize=fuzzer'],
    link_args : ['-fsanitize=fuzzer'])
endforeach

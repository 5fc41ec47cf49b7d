# libFuzzer targets (clang only): scripts/sanitize builds the engine with -fsanitize=fuzzer-no-link,
# and only these executables link libFuzzer's main. Each is also a meson test (suite 'fuzz'): a
# bounded run from the seed corpus that fails on any crash, leak, sanitizer report or out-of-memory.
# New inputs go to a directory in the build tree (libFuzzer writes to the first corpus it is given),
# so the repo's corpus is only read. libFuzzer's own exit code for a finding is 77, which meson counts
# as a skip, so -error_exitcode=1 makes a finding a failure; -seed=1 makes a run repeatable.
fuzz_seconds = get_option('fuzz_seconds')
foreach target : ['assembly_json', 'mesh', 'pipeline', 'step']
  exe = executable('fuzz_' + target, 'fuzz_' + target + '.cpp',
    dependencies : [blockplan_dep],
    cpp_args : ['-fsanitize=fuzzer'],
    link_args : ['-fsanitize=fuzzer'])
  memory_targets += exe
  found = meson.current_build_dir() / 'found' / target
  # the targets write their inputs to files in the temporary directory: the build tree's, not /tmp,
  # where each run's directory stayed behind
  scratch = meson.current_build_dir() / 'tmp'
  run_command('mkdir', '-p', found, scratch, check : true)
  test('fuzz_' + target, exe,
    args : ['-max_total_time=' + fuzz_seconds.to_string(), '-rss_limit_mb=4096', '-print_final_stats=1',
            '-error_exitcode=1', '-seed=1',
            '-artifact_prefix=' + meson.current_build_dir() / 'crash-' + target + '-',
            found, meson.current_source_dir() / 'corpus' / target],
    env : ['TMPDIR=' + scratch], suite : 'fuzz', timeout : fuzz_seconds + 300, priority : 20)
endforeach

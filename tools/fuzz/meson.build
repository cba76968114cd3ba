# tools/fuzz: libFuzzer harnesses for every loader and the console's line
# reader. With -Dfuzz=true (clang; tools/fuzz/run sets up build-fuzz/) each
# becomes a fuzzer; otherwise each is linked with replay.c and the suite
# replays the saved inputs under tests/data/fuzz/<name>/ (seeds and every
# crash fuzzing found), in the normal and the sanitizer builds.
fuzz_args = ['-DADAPT_ASSETS_BUILD_DIR="' + assets_build_dir + '"']
fuzz_inc = include_directories('.', '../adapt')
fuzz_harnesses = {
  'gltf' : [files('fuzz_gltf.c'), []],
  'bvh' : [files('fuzz_bvh.c'), []],
  'obj' : [files('fuzz_obj.c'), []],
  'graph' : [files('fuzz_graph.c'), [cjson_dep]],
  'steersuite' : [files('fuzz_steersuite.c'), []],
  'console' : [files('fuzz_console.c', '../adapt/console_lines.c'), []],
}
foreach name, h : fuzz_harnesses
  if get_option('fuzz')
    executable('fuzz_' + name, h[0], c_args : fuzz_args, include_directories : fuzz_inc,
      link_args : ['-fsanitize=fuzzer'], dependencies : [adapt_dep] + h[1])
  elif get_option('tests')
    exe = executable('replay_' + name, h[0] + files('replay.c'), c_args : fuzz_args, include_directories : fuzz_inc,
      dependencies : [adapt_dep] + h[1])
    test('fuzz-replay-' + name, exe, args : [src_root / 'tests' / 'data' / 'fuzz' / name],
      suite : 'robustness', depends : builtin_assets, timeout : 120, env : test_env)
  endif
endforeach

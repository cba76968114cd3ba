# The test suite: cmocka C tests, busted Lua specs, end-to-end CLI checks.
# `meson test -C build` runs them all.
thirdparty_dir = src_root / '..' / 'shared' / 'thirdparty'
test_args = ['-DADAPT_THIRDPARTY_DIR="' + thirdparty_dir + '"',
             '-DADAPT_ASSETS_BUILD_DIR="' + assets_build_dir + '"',
             '-DADAPT_SOURCE_ASSETS="' + assets_source_dir + '"']
test_inc = include_directories('c')

# Sanitizer settings for every test: UBSan findings fail the test; LSan
# ignores leaks inside Mesa/X11 (see sanitizer/lsan.supp). Tests that open a
# GLX window turn leak detection off: Mesa's DRI driver leaks and is unloaded
# before LSan can name it, so it cannot be suppressed by library name.
lsan = 'suppressions=' + src_root / 'tests' / 'sanitizer' / 'lsan.supp' + ':print_suppressions=0'
test_env = environment()
test_env.set('UBSAN_OPTIONS', 'halt_on_error=1:print_stacktrace=1')
test_env.set('LSAN_OPTIONS', lsan)
window_env = environment()
window_env.set('UBSAN_OPTIONS', 'halt_on_error=1:print_stacktrace=1')
window_env.set('ASAN_OPTIONS', 'detect_leaks=0')
sanitize = get_option('b_sanitize')
lua_env = environment()
lua_env.set('UBSAN_OPTIONS', 'halt_on_error=1:print_stacktrace=1')
lua_env.set('LSAN_OPTIONS', lsan)
if sanitize.contains('address')
  # stock lua5.4 is not instrumented: the ASan runtime must be loaded first
  preload = run_command(cc.cmd_array() + ['-print-file-name=libasan.so'], check : true).stdout().strip()
  if sanitize.contains('undefined')
    preload += ':' + run_command(cc.cmd_array() + ['-print-file-name=libubsan.so'], check : true).stdout().strip()
  endif
  lua_env.set('LD_PRELOAD', preload)
endif

# Core tests link adapt_core only (no GL, no windowing); render tests link
# adapt_render; the steering test links the scenario tools.
c_tests = {'math' : [], 'skeleton' : [], 'pose' : [], 'clip' : [], 'gltf' : [], 'world' : [], 'blend' : [], 'graph' : [],
  'coord' : [], 'ik' : [], 'nav' : [], 'locomotion' : [adapt_measure_dep], 'procedural' : [], 'rig' : [],
  'render' : [adapt_render_dep], 'steer' : [adapt_steer_dep]}
foreach name, deps : c_tests
  exe = executable('test_' + name, 'c/test_' + name + '.c',
    c_args : test_args, include_directories : test_inc,
    dependencies : [adapt_dep, cmocka_dep] + deps)
  test(name, exe, suite : 'c', depends : builtin_assets, timeout : 120, env : test_env)
endforeach

# hostile input: generated files for every loader (tests/robustness)
robustness_exe = executable('test_hostile_loaders', 'robustness/loaders.c',
  c_args : test_args, include_directories : test_inc, dependencies : [adapt_dep, cmocka_dep])
test('hostile-loaders', robustness_exe, suite : 'robustness', depends : builtin_assets, timeout : 300, env : test_env)

xvfb_run = find_program('xvfb-run', required : false)
window_exe = executable('test_window', 'c/test_window.c',
  c_args : test_args, include_directories : test_inc,
  dependencies : [adapt_render_dep, cmocka_dep])
if xvfb_run.found()
  test('window', xvfb_run, args : ['-a', '-s', '-screen 0 1280x1024x24', window_exe],
    suite : 'c', depends : builtin_assets, timeout : 120, env : window_env)
else
  test('window', window_exe, suite : 'c', depends : builtin_assets, timeout : 120, env : window_env)
endif

lua54 = find_program('lua5.4')
# the layering rules of ARCHITECTURE.md, on the source tree
test('architecture', lua54, args : [src_root / 'tests' / 'arch' / 'layers.lua', src_root], suite : 'arch')
busted = find_program('busted')
test('lua-specs', lua54,
  args : [busted.full_path(), '--lpath=' + src_root / 'lua' / '?.lua;' + src_root / 'lua' / '?/init.lua',
          '--cpath=' + build_root / 'bindings' / '?.so', '--output=utfTerminal', src_root / 'tests' / 'lua'],
  workdir : src_root, suite : 'lua', depends : [adapt_core_module, builtin_assets], timeout : 300, env : lua_env)
# hostile input at the Lua boundary: numbers, steps pulled from under, budgets
test('hostile-lua', lua54,
  args : [busted.full_path(), '--lpath=' + src_root / 'lua' / '?.lua;' + src_root / 'lua' / '?/init.lua',
          '--cpath=' + build_root / 'bindings' / '?.so', '--output=utfTerminal', src_root / 'tests' / 'robustness'],
  workdir : src_root, suite : 'robustness', depends : [adapt_core_module, builtin_assets], timeout : 300, env : lua_env)

cli_checks = ['demo_headless', 'default_script', 'every', 'determinism', 'missing_script', 'missing_asset',
              'lua_error', 'usage', 'bench', 'bench_plot', 'batch', 'rig', 'no_display', 'no_render', 'run_help', 'window', 'graph', 'procedural_scene', 'behavior_trace', 'theater_scene', 'footsteps_scene', 'rigs_scene', 'narrative_scene', 'adapt_test', 'realtime_console', 'inspector', 'lua_budget', 'sandbox', 'conversation_scene', 'console', 'console_socket', 'trees', 'trace_graph', 'overlay', 'bml']
# every chapter of docs/tutorial runs as its page says (the tutorial cannot rot)
# (its last chapter runs busted through adapt test: stock lua5.4, hence lua_env)
test('tutorial', find_program('scene/tutorial_test.sh'), args : [adapt_exe.full_path()],
  suite : 'scene', depends : [builtin_assets, adapt_core_module], timeout : 300, env : lua_env)

foreach check : cli_checks
  env = test_env
  if check == 'window'
    env = window_env
  elif check == 'adapt_test' # runs busted: stock lua5.4
    env = lua_env
  endif
  test('cli-' + check, find_program('scene/cli_test.sh'), args : [adapt_exe.full_path(), check],
    suite : 'scene', depends : [builtin_assets, adapt_core_module], timeout : 300, env : env)
endforeach

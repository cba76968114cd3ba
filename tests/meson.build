# The test suite: cmocka C tests, busted Lua specs, end-to-end CLI checks.
# `meson test -C build` runs them all.
thirdparty_dir = src_root / '..' / 'shared' / 'thirdparty'
test_args = ['-DADAPT_THIRDPARTY_DIR="' + thirdparty_dir + '"',
             '-DADAPT_ASSETS_BUILD_DIR="' + assets_build_dir + '"']
test_inc = include_directories('c')

c_tests = ['math', 'skeleton', 'pose', 'clip', 'gltf', 'world', 'render']
foreach name : c_tests
  exe = executable('test_' + name, 'c/test_' + name + '.c',
    c_args : test_args, include_directories : test_inc,
    dependencies : [adapt_dep, cmocka_dep])
  test(name, exe, suite : 'c', depends : builtin_assets, timeout : 120)
endforeach

xvfb_run = find_program('xvfb-run', required : false)
window_exe = executable('test_window', 'c/test_window.c',
  c_args : test_args, include_directories : test_inc,
  dependencies : [adapt_dep, cmocka_dep])
if xvfb_run.found()
  test('window', xvfb_run, args : ['-a', '-s', '-screen 0 1280x1024x24', window_exe],
    suite : 'c', depends : builtin_assets, timeout : 120)
else
  test('window', window_exe, suite : 'c', depends : builtin_assets, timeout : 120)
endif

lua54 = find_program('lua5.4')
busted = find_program('busted')
test('lua-specs', lua54,
  args : [busted.full_path(), '--lpath=' + src_root / 'lua' / '?.lua;' + src_root / 'lua' / '?/init.lua',
          '--cpath=' + build_root / 'bindings' / '?.so', '--output=utfTerminal', src_root / 'tests' / 'lua'],
  workdir : src_root, suite : 'lua', depends : [adapt_core_module, builtin_assets], timeout : 300)

cli_checks = ['demo_headless', 'default_script', 'every', 'determinism', 'missing_script', 'missing_asset',
              'lua_error', 'usage', 'bench', 'no_display', 'window']
foreach check : cli_checks
  test('cli-' + check, find_program('scene/cli_test.sh'), args : [adapt_exe.full_path(), check],
    suite : 'scene', depends : builtin_assets, timeout : 300)
endforeach

# The `adapt` command: host, console, graph tool, benchmarks. The executable
# itself is declared in the top-level meson.build so it lands at build/adapt.
adapt_sources = files('main.c', 'host.c', 'bench.c', 'graph_cmd.c', 'bench_nav.c', 'bench_detour.cpp', 'bench_steer.c',
  'bench_lua.c', 'console.c', 'console_lines.c', 'batch.c', 'bench_footsteps.c', 'inspector.c', 'rig_cmd.c')
adapt_c_args = ['-DADAPT_VERSION="' + meson.project_version() + '"',
  '-DADAPT_LUA_DIR="' + src_root / 'lua' + '"',
  '-DADAPT_SOURCE_DIR="' + src_root + '"',
  '-DADAPT_CORE_DIR="' + build_root / 'bindings' + '"',
  '-DADAPT_ASSETS_BUILD_DIR="' + assets_build_dir + '"',
  '-DADAPT_ASSET_DIRS="' + assets_build_dir + ':' + assets_source_dir + '"',
  '-DADAPT_SOURCE_ASSETS_DIR="' + assets_source_dir + '"']

project('adapt', ['c', 'cpp'],
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=c11', 'cpp_std=c++17', 'warning_level=2', 'buildtype=debugoptimized', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
cxx = meson.get_compiler('cpp')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-D_DEFAULT_SOURCE', language : 'c')

m_dep = cc.find_library('m')
dl_dep = cc.find_library('dl', required : false)
lua_dep = dependency('lua5.4')
cjson_dep = dependency('libcjson')
stb_dep = dependency('stb')
tinygltf_dep = dependency('tinygltf')
tinyobj_dep = dependency('tinyobjloader')
expat_dep = dependency('expat')
glfw_dep = dependency('glfw3')
osmesa_dep = dependency('osmesa')
# librecast-dev ships no pkg-config file
recast_dep = declare_dependency(dependencies : [
  cxx.find_library('Recast'), cxx.find_library('Detour'), cxx.find_library('DetourCrowd'),
  cxx.find_library('DetourTileCache')],
  include_directories : include_directories('/usr/include/recastnavigation'))
cmocka_dep = dependency('cmocka', required : get_option('tests'))

src_root = meson.current_source_dir()
build_root = meson.current_build_dir()

subdir('runtime')
subdir('assets')
subdir('bindings')
# the `adapt` command, at build/adapt
adapt_exe = executable('adapt',
  files('tools/adapt/main.c', 'tools/adapt/host.c', 'tools/adapt/bench.c', 'tools/adapt/graph_cmd.c', 'tools/adapt/bench_nav.c', 'tools/adapt/bench_steer.c', 'tools/adapt/bench_behavior.c', 'tools/adapt/console.c'),
  c_args : ['-DADAPT_VERSION="' + meson.project_version() + '"',
            '-DADAPT_LUA_DIR="' + src_root / 'lua' + '"',
            '-DADAPT_SOURCE_DIR="' + src_root + '"',
            '-DADAPT_ASSETS_BUILD_DIR="' + assets_build_dir + '"',
            '-DADAPT_ASSET_DIRS="' + assets_build_dir + ':' + assets_source_dir + '"',
            '-DADAPT_SOURCE_ASSETS_DIR="' + assets_source_dir + '"'],
  dependencies : [adapt_lua_dep, lua_dep],
  install : true)
if get_option('tests')
  subdir('tests')
endif

project('adapt', ['c', 'cpp'],
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=c11', 'cpp_std=c++17', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
cxx = meson.get_compiler('cpp')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-D_DEFAULT_SOURCE', language : 'c')

m_dep = cc.find_library('m')
threads_dep = dependency('threads')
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
# libcivetweb-dev (no pkg-config file): the embeddable HTTP server of the
# browser inspector (adapt run --inspect-port), chosen for being small, in C,
# in Debian, and serving from its own threads without taking over main()
civetweb_dep = declare_dependency(dependencies : [cc.find_library('civetweb'), dependency('threads')])

src_root = meson.current_source_dir()
build_root = meson.current_build_dir()

subdir('runtime')
subdir('assets')
subdir('bindings')
subdir('tools')
adapt_exe = executable('adapt', adapt_sources,
  c_args : adapt_c_args, cpp_args : adapt_c_args,
  dependencies : [adapt_lua_dep, lua_dep, adapt_render_dep, adapt_steer_dep, adapt_measure_dep, recast_dep, cjson_dep, civetweb_dep],
  include_directories : include_directories('tools'),
  install : true)
if get_option('tests')
  subdir('tests')
endif
subdir('tools/fuzz')

# The runtime, as layered libraries (see ARCHITECTURE.md):
#   adapt_core    core/ anim/ nav/ io/ world/ -- no GL, no windowing, no Lua
#   adapt_render  render/ -- the one GL renderer, GLFW window, OSMesa, PNG
# C++ appears only in the tinygltf, tinyobjloader and Recast/Detour shims.
# Headers are included by their folder: #include "anim/adapt_coord.h".
runtime_inc = include_directories('.')
core_sources = []
core_headers = {}

subdir('core')
subdir('anim')
subdir('nav')
subdir('io')
subdir('world')

libadapt_core = library('adapt_core', core_sources,
  include_directories : [runtime_inc, choreographers_inc],
  dependencies : [m_dep, threads_dep, tinygltf_dep, stb_dep, cjson_dep, recast_dep, tinyobj_dep, expat_dep],
  install : true)
adapt_dep = declare_dependency(link_with : libadapt_core, include_directories : runtime_inc,
  dependencies : [m_dep, threads_dep, cjson_dep])

subdir('render')

libadapt_render = library('adapt_render', render_sources,
  include_directories : runtime_inc,
  dependencies : [adapt_dep, stb_dep, osmesa_dep, glfw_dep, dl_dep],
  install : true)
adapt_render_dep = declare_dependency(link_with : libadapt_render, include_directories : runtime_inc,
  dependencies : [adapt_dep])

foreach dir, headers : core_headers
  install_headers(headers, subdir : 'adapt' / dir)
endforeach
install_headers(render_headers, subdir : 'adapt' / 'render')
pkg = import('pkgconfig')
pkg.generate(libadapt_core, name : 'adapt', description : 'ADAPT runtime for purposeful virtual humans (no GL)',
  subdirs : 'adapt')
pkg.generate(libadapt_render, name : 'adapt-render', description : 'ADAPT renderer: GL 3.3, GLFW window, OSMesa offscreen',
  requires : ['adapt'], subdirs : 'adapt')

# libadapt: the C core. C++ appears only in the tinygltf and Detour shims.
runtime_inc = include_directories('.')

runtime_sources = files(
  'adapt_status.c',
  'adapt_math.c',
  'adapt_skeleton.c',
  'adapt_pose.c',
  'adapt_clip.c',
  'adapt_model.c',
  'adapt_gltf.cpp',
)

runtime_headers = files(
  'adapt_status.h', 'adapt_math.h', 'adapt_skeleton.h', 'adapt_pose.h', 'adapt_clip.h', 'adapt_model.h',
)

libadapt = library('adapt', runtime_sources,
  include_directories : runtime_inc,
  dependencies : [m_dep, tinygltf_dep, cjson_dep, stb_dep],
  install : true)

adapt_dep = declare_dependency(link_with : libadapt, include_directories : runtime_inc,
  dependencies : [m_dep])

install_headers(runtime_headers, subdir : 'adapt')
pkg = import('pkgconfig')
pkg.generate(libadapt, name : 'adapt', description : 'ADAPT runtime for purposeful virtual humans',
  subdirs : 'adapt')

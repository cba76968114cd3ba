# libadapt: the C core. C++ appears only in the tinygltf and Detour shims.
runtime_inc = include_directories('.')

runtime_sources = files(
  'adapt_status.c',
  'adapt_math.c',
  'adapt_skeleton.c',
  'adapt_pose.c',
  'adapt_clip.c',
  'adapt_analysis.c',
  'adapt_model.c',
  'adapt_gltf.cpp',
  'adapt_blend.c',
  'adapt_choreo.c',
  'adapt_locomotion.c',
  'adapt_gesture.c',
  'adapt_sitting.c',
  'adapt_ik.c',
  'adapt_footik.c',
  'adapt_gaze.c',
  'adapt_reach.c',
  'adapt_bvh.c',
  'adapt_recording.c',
  'adapt_reaction.c',
  'adapt_body.c',
  'adapt_graph.c',
  'adapt_coord.c',
  'adapt_nav.c',
  'adapt_nav_detour.cpp',
  'adapt_nav_local.c',
  'adapt_obj.cpp',
  'adapt_steer.c',
  'adapt_world.c',
  'adapt_trace.c',
  'adapt_gl.c',
  'adapt_render.c',
  'adapt_image.c',
  'adapt_offscreen.c',
  'adapt_window.c',
)

runtime_headers = files(
  'adapt_status.h', 'adapt_math.h', 'adapt_skeleton.h', 'adapt_pose.h', 'adapt_clip.h', 'adapt_analysis.h', 'adapt_ik.h', 'adapt_bvh.h', 'adapt_model.h',
  'adapt_world.h', 'adapt_trace.h', 'adapt_gl.h', 'adapt_render.h', 'adapt_image.h', 'adapt_offscreen.h',
  'adapt_window.h', 'adapt_blend.h', 'adapt_choreo.h', 'adapt_graph.h', 'adapt_coord.h', 'adapt_nav.h', 'adapt_obj.h', 'adapt_steer.h',
)

libadapt = library('adapt', runtime_sources,
  include_directories : runtime_inc,
  dependencies : [m_dep, tinygltf_dep, cjson_dep, stb_dep, osmesa_dep, glfw_dep, recast_dep, tinyobj_dep, expat_dep],
  install : true)

adapt_dep = declare_dependency(link_with : libadapt, include_directories : runtime_inc,
  dependencies : [m_dep, cjson_dep])

install_headers(runtime_headers, subdir : 'adapt')
pkg = import('pkgconfig')
pkg.generate(libadapt, name : 'adapt', description : 'ADAPT runtime for purposeful virtual humans',
  subdirs : 'adapt')

# Lua bindings: a static library the `adapt` host links, and the C module
# adapt/core.so that stock lua5.4 (and busted) can require. They link the
# core only: no GL library is loaded by `require "adapt"`.
asset_dirs = assets_build_dir + ':' + assets_source_dir
binding_sources = files('lua_adapt.c', 'lua_common.c', 'lua_world.c', 'lua_assets.c', 'lua_character.c', 'lua_coord.c',
  'lua_body.c', 'lua_nav.c', 'lua_props.c', 'lua_graph.c', 'lua_choreo.c', 'lua_json.c', 'lua_watch.c', 'lua_bml.c',
  'lua_footsteps.c')
binding_args = ['-DADAPT_ASSET_DIRS="' + asset_dirs + '"', '-DADAPT_VERSION="' + meson.project_version() + '"']
bindings_inc = include_directories('.')

lua_headers_dep = lua_dep.partial_dependency(compile_args : true, includes : true)
libadapt_lua = static_library('adapt_lua', binding_sources,
  c_args : binding_args,
  dependencies : [adapt_dep, lua_headers_dep],
  pic : true)
adapt_lua_dep = declare_dependency(link_with : libadapt_lua, include_directories : bindings_inc,
  dependencies : [adapt_dep, lua_dep])

subdir('adapt')

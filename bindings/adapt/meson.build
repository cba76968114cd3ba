# build/bindings/adapt/core.so, found by package.cpath "build/bindings/?.so"
adapt_core_module = shared_module('core', [],
  name_prefix : '',
  link_whole : libadapt_lua,
  dependencies : [adapt_dep, lua_headers_dep])
# (no liblua here: Debian's lua5.4 interpreter links Lua statically and
# provides the API symbols to the modules it loads)

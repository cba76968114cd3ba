# The built-in node types: THE list. Each name has adapt_<name>.h and
# adapt_<name>.c here, the .c defining `const adapt_choreo_type
# adapt_<name>_type`. A new choreographer or filter is that file pair plus
# its name below: the registry (anim/adapt_choreo.c) is generated from this
# list as the X-macro ADAPT_BUILTIN_TYPES in adapt_builtin_types.h.
choreographers = [
  'clip_player', 'passthrough', 'clamp', 'condition',      # basic
  'locomotion', 'gesture', 'sitting', 'jump', 'recording', # generators
  'gaze', 'reach', 'reaction', 'head',                     # transformers
  'foot_ik',                                               # filters
]

x_list = ''
choreo_headers = []
foreach name : choreographers
  core_sources += files('adapt_' + name + '.c')
  choreo_headers += files('adapt_' + name + '.h')
  x_list += ' X(' + name + ')'
endforeach
core_headers += {'anim/choreographers' : choreo_headers}
builtin_conf = configuration_data()
builtin_conf.set('ADAPT_BUILTIN_LIST', x_list)
configure_file(output : 'adapt_builtin_types.h', configuration : builtin_conf,
  input : 'adapt_builtin_types.h.in')
choreographers_inc = include_directories('.')

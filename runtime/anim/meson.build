# anim/: the choreographer interface and registry, the pose graph, the
# coordinator; choreographers/ holds the built-in node types.
core_sources += files('adapt_choreo.c', 'adapt_graph.c', 'adapt_coord.c')
core_headers += {'anim' : files('adapt_choreo.h', 'adapt_graph.h', 'adapt_coord.h')}
subdir('choreographers')

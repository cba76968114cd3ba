# world/: the world (slots, step, time, RNG), assets, ground, props,
# characters, the Body layer, cameras and the JSON-lines trace.
core_sources += files('adapt_world.c', 'adapt_assets.c', 'adapt_ground.c', 'adapt_props.c', 'adapt_character.c', 'adapt_body.c',
  'adapt_camera.c', 'adapt_trace.c')
core_headers += {'world' : files('adapt_world.h', 'adapt_assets.h', 'adapt_ground.h', 'adapt_props.h', 'adapt_character.h',
  'adapt_body.h', 'adapt_camera.h', 'adapt_trace.h')}

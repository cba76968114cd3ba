# The built-in assets are generated at build time from readable source.
gen_assets = executable('gen_assets',
  files('humanoid/gen_assets.c', 'humanoid/rig.c', 'humanoid/clips.c', 'humanoid/gait.c', 'tools/glb_writer.c'),
  dependencies : [adapt_dep, cjson_dep],
  native : true)

builtin_assets = custom_target('builtin_assets',
  output : ['humanoid.glb', 'plaza.glb'],
  command : [gen_assets, '@OUTDIR@'],
  build_by_default : true,
  install : true,
  install_dir : get_option('datadir') / 'adapt' / 'assets')

assets_build_dir = meson.current_build_dir()
assets_source_dir = meson.current_source_dir()

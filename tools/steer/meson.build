# The standard steering scenarios, the runner and SteerBench-style metrics.
libadapt_steer = static_library('adapt_steer', files('adapt_steer.c'), dependencies : [adapt_dep])
adapt_steer_dep = declare_dependency(link_with : libadapt_steer, include_directories : include_directories('..'),
  dependencies : [adapt_dep])

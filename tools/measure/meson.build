# Measures shared by the benchmarks and the tests (planted-foot slide).
libadapt_measure = static_library('adapt_measure', files('adapt_transitions.c'), dependencies : [adapt_dep])
adapt_measure_dep = declare_dependency(link_with : libadapt_measure, include_directories : include_directories('.'),
  dependencies : [adapt_dep])

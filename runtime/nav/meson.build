# nav/: the navigation interface, its generic layer, and the backends
# (Recast/Detour/DetourCrowd through a C++ shim; local steering in C).
core_sources += files('adapt_nav.c', 'adapt_nav_detour.cpp', 'adapt_nav_local.c', 'adapt_footplan.c')
core_headers += {'nav' : files('adapt_nav.h', 'adapt_footplan.h')}

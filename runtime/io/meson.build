# io/: loaders -- glTF (C++ shim over tinygltf), BVH, OBJ (tinyobjloader),
# SteerSuite scenarios and BML blocks (expat). Each checks its input before it allocates.
core_sources += files('adapt_gltf.cpp', 'adapt_bvh.c', 'adapt_obj.cpp', 'adapt_scenario.c', 'adapt_bml.c', 'adapt_rig.c')
core_headers += {'io' : files('adapt_gltf.h', 'adapt_bvh.h', 'adapt_obj.h', 'adapt_scenario.h', 'adapt_bml.h', 'adapt_rig.h')}

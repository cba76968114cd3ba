# core/: math, skeleton, pose, clip (and its analysis), model data, blend, IK,
# status. Includes nothing from the other layers.
core_sources += files('adapt_status.c', 'adapt_math.c', 'adapt_skeleton.c', 'adapt_pose.c', 'adapt_clip.c',
  'adapt_analysis.c', 'adapt_model.c', 'adapt_blend.c', 'adapt_ik.c', 'adapt_pool.c', 'adapt_footstep.c', 'adapt_retarget.c')
core_headers += {'core' : files('adapt_status.h', 'adapt_math.h', 'adapt_skeleton.h', 'adapt_pose.h', 'adapt_clip.h',
  'adapt_analysis.h', 'adapt_model.h', 'adapt_blend.h', 'adapt_ik.h', 'adapt_handle.h', 'adapt_edge.hpp', 'adapt_pool.h', 'adapt_footstep.h', 'adapt_retarget.h')}

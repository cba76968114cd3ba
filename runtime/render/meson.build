# render/: a leaf library the core never needs -- the GL 3.3 renderer, the
# GLFW window, OSMesa offscreen contexts, the GL loader and PNG images.
render_sources = files('adapt_gl.c', 'adapt_render.c', 'adapt_image.c', 'adapt_plot.c', 'adapt_offscreen.c', 'adapt_window.c')
render_headers = files('adapt_gl.h', 'adapt_render.h', 'adapt_image.h', 'adapt_plot.h', 'adapt_font.h', 'adapt_offscreen.h', 'adapt_window.h')

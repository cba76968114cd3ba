/*
** adapt_offscreen.c -- OSMesa context.
*/
#include "render/adapt_offscreen.h"

#include <GL/osmesa.h>
#include <stdlib.h>

struct adapt_offscreen {
  OSMesaContext ctx;
  unsigned char *buffer;
  int width, height;
};

static adapt_gl_proc offscreen_getproc(const char *name) { return (adapt_gl_proc)OSMesaGetProcAddress(name); }

adapt_gl_getproc adapt_offscreen_getproc(void) { return offscreen_getproc; }

adapt_offscreen *adapt_offscreen_make(int width, int height, adapt_error *err) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "offscreen: size %dx%d is outside 1..8192", width, height);
    return NULL;
  }
  adapt_offscreen *o = calloc(1, sizeof *o);
  if (!o) { adapt_error_set(err, ADAPT_ERR_NOMEM, "offscreen: out of memory"); return NULL; }
  const int attribs[] = {
    OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
    OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0,
  };
  o->ctx = OSMesaCreateContextAttribs(attribs, NULL);
  if (!o->ctx) {
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "offscreen: OSMesa could not create a GL 3.3 core context");
    free(o);
    return NULL;
  }
  o->width = width;
  o->height = height;
  o->buffer = malloc((size_t)width * (size_t)height * 4);
  if (!o->buffer) {
    OSMesaDestroyContext(o->ctx);
    free(o);
    adapt_error_set(err, ADAPT_ERR_NOMEM, "offscreen: out of memory for a %dx%d buffer", width, height);
    return NULL;
  }
  if (!adapt_offscreen_make_current(o)) {
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "offscreen: OSMesaMakeCurrent failed");
    adapt_offscreen_destroy(o);
    return NULL;
  }
  return o;
}

bool adapt_offscreen_make_current(adapt_offscreen *o) {
  return OSMesaMakeCurrent(o->ctx, o->buffer, GL_UNSIGNED_BYTE, o->width, o->height) == GL_TRUE;
}

void adapt_offscreen_destroy(adapt_offscreen *o) {
  if (!o) return;
  if (OSMesaGetCurrentContext() == o->ctx) OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(o->ctx);
  free(o->buffer);
  free(o);
}

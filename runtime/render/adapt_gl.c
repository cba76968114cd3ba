/*
** adapt_gl.c -- run-time loading of the GL functions.
*/
#include "render/adapt_gl.h"

#include <string.h>

bool adapt_gl_load(adapt_gl *gl, adapt_gl_getproc getproc, adapt_error *err) {
  memset(gl, 0, sizeof *gl);
#define ADAPT_GL_LOAD(type, name)                                                         \
  gl->name = (type)getproc("gl" #name);                                                  \
  if (!gl->name) {                                                                        \
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "OpenGL: function gl%s is missing", #name); \
    return false;                                                                         \
  }
  ADAPT_GL_FUNCTIONS(ADAPT_GL_LOAD)
#undef ADAPT_GL_LOAD
  return true;
}

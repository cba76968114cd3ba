/*
** adapt_gl.h -- the OpenGL 3.3 core functions the renderer uses, loaded at run
** time through the context's own getproc (glfwGetProcAddress for the window,
** OSMesaGetProcAddress headless), so one renderer serves both and the runtime
** never links libGL directly.
*/
#ifndef ADAPT_GL_H
#define ADAPT_GL_H

#include <GL/glcorearb.h>
#include <stdbool.h>

#include "core/adapt_status.h"

typedef void (*adapt_gl_proc)(void);
typedef adapt_gl_proc (*adapt_gl_getproc)(const char *name);

#define ADAPT_GL_FUNCTIONS(X) \
  X(PFNGLVIEWPORTPROC, Viewport) X(PFNGLCLEARCOLORPROC, ClearColor) X(PFNGLCLEARPROC, Clear) \
  X(PFNGLENABLEPROC, Enable) X(PFNGLDISABLEPROC, Disable) X(PFNGLDEPTHFUNCPROC, DepthFunc) \
  X(PFNGLDEPTHMASKPROC, DepthMask) X(PFNGLBLENDFUNCPROC, BlendFunc) X(PFNGLPOLYGONOFFSETPROC, PolygonOffset) \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) X(PFNGLGENBUFFERSPROC, GenBuffers) \
  X(PFNGLBINDBUFFERPROC, BindBuffer) X(PFNGLBUFFERDATAPROC, BufferData) X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer) X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer) \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) X(PFNGLCREATESHADERPROC, CreateShader) \
  X(PFNGLSHADERSOURCEPROC, ShaderSource) X(PFNGLCOMPILESHADERPROC, CompileShader) \
  X(PFNGLGETSHADERIVPROC, GetShaderiv) X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram) X(PFNGLATTACHSHADERPROC, AttachShader) \
  X(PFNGLLINKPROGRAMPROC, LinkProgram) X(PFNGLGETPROGRAMIVPROC, GetProgramiv) \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) X(PFNGLDELETESHADERPROC, DeleteShader) \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram) X(PFNGLUSEPROGRAMPROC, UseProgram) \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) X(PFNGLUNIFORM1IPROC, Uniform1i) X(PFNGLUNIFORM1FPROC, Uniform1f) \
  X(PFNGLUNIFORM2FPROC, Uniform2f) X(PFNGLUNIFORM3FPROC, Uniform3f) X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv) \
  X(PFNGLDRAWELEMENTSPROC, DrawElements) X(PFNGLDRAWARRAYSPROC, DrawArrays) \
  X(PFNGLGENTEXTURESPROC, GenTextures) X(PFNGLBINDTEXTUREPROC, BindTexture) \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures) X(PFNGLTEXBUFFERPROC, TexBuffer) \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture) X(PFNGLREADPIXELSPROC, ReadPixels) \
  X(PFNGLPIXELSTOREIPROC, PixelStorei) X(PFNGLGETSTRINGPROC, GetString) X(PFNGLGETERRORPROC, GetError) \
  X(PFNGLFINISHPROC, Finish) X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) X(PFNGLREADBUFFERPROC, ReadBuffer) \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D) X(PFNGLTEXPARAMETERIPROC, TexParameteri) X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)

typedef struct adapt_gl {
#define ADAPT_GL_FIELD(type, name) type name;
  ADAPT_GL_FUNCTIONS(ADAPT_GL_FIELD)
#undef ADAPT_GL_FIELD
} adapt_gl;

/* Fills gl from getproc; false with err naming the first missing function. */
bool adapt_gl_load(adapt_gl *gl, adapt_gl_getproc getproc, adapt_error *err);

#endif

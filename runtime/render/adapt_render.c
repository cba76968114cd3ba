/*
** adapt_render.c -- GL 3.3 core renderer.
*/
#include "render/adapt_render.h"

#include "render/adapt_font.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_GPU_MODELS 64

typedef struct gpu_mesh {
  GLuint vao, vbo, ibo;
  int index_count;
  int skin;
  GLuint texture;           /* its base colour, 0: none */
} gpu_mesh;

typedef struct gpu_model {
  const adapt_model *model;
  uint64_t serial;          /* the model's: a new model at a freed one's address is not it */
  int mesh_count;
  gpu_mesh *meshes;
  int texture_count;
  GLuint *textures;         /* the model's, uploaded once */
} gpu_model;

typedef struct line_vertex { float pos[3]; float color[3]; } line_vertex;

struct adapt_renderer {
  adapt_gl gl;
  GLuint mesh_prog, line_prog;
  GLint u_view_proj, u_model, u_skinned, u_joint_base, u_joints, u_tint, u_eye, u_base, u_textured, u_fog;
  GLint ul_view_proj, ul_point_size;
  GLuint joint_tbo, joint_tex;
  GLuint line_vao, line_vbo;
  gpu_model models[MAX_GPU_MODELS];
  int model_count;
  line_vertex *lines;       /* pairs */
  line_vertex *text;        /* overlay triangles, pixel coordinates */
  int text_count, text_cap;
  int line_count, line_cap; /* vertices */
  line_vertex *points;
  int point_count, point_cap;
  float *joint_buf;         /* matrices for the current frame */
  size_t joint_buf_cap;     /* floats */
  char name[128];
};

static void gpu_model_free(adapt_renderer *r, gpu_model *g);

static const char *mesh_vs =
  "#version 330 core\n"
  "layout(location=0) in vec3 a_pos;\n"
  "layout(location=1) in vec3 a_normal;\n"
  "layout(location=2) in vec4 a_color;\n"
  "layout(location=3) in uvec4 a_joints;\n"
  "layout(location=4) in vec4 a_weights;\n"
  "layout(location=5) in vec2 a_uv;\n"
  "uniform mat4 u_view_proj, u_model;\n"
  "uniform int u_skinned, u_joint_base;\n"
  "uniform samplerBuffer u_joints;\n"
  "uniform vec3 u_tint;\n"
  "out vec3 v_normal; out vec3 v_color; out vec3 v_world; out vec2 v_uv;\n"
  "mat4 joint(uint i) {\n"
  "  int b = (u_joint_base + int(i)) * 4;\n"
  "  return mat4(texelFetch(u_joints, b), texelFetch(u_joints, b + 1), texelFetch(u_joints, b + 2), texelFetch(u_joints, b + 3));\n"
  "}\n"
  "void main() {\n"
  "  mat4 skin = mat4(1.0);\n"
  "  if (u_skinned != 0)\n"
  "    skin = a_weights.x * joint(a_joints.x) + a_weights.y * joint(a_joints.y) +\n"
  "           a_weights.z * joint(a_joints.z) + a_weights.w * joint(a_joints.w);\n"
  "  mat4 m = u_model * skin;\n"
  "  vec4 wp = m * vec4(a_pos, 1.0);\n"
  "  v_world = wp.xyz;\n"
  "  v_normal = mat3(m) * a_normal;\n"
  "  v_color = a_color.a < 0.75 ? u_tint : a_color.rgb;\n"
  "  v_uv = a_uv;\n"
  "  gl_Position = u_view_proj * wp;\n"
  "}\n";

static const char *mesh_fs =
  "#version 330 core\n"
  "in vec3 v_normal; in vec3 v_color; in vec3 v_world; in vec2 v_uv;\n"
  "uniform vec3 u_eye;\n"
  "uniform vec2 u_fog;\n"
  "uniform sampler2D u_base;\n"
  "uniform int u_textured;\n"
  "out vec4 frag;\n"
  "void main() {\n"
  "  vec3 n = normalize(v_normal);\n"
  "  if (!gl_FrontFacing) n = -n;\n"
  "  vec3 key = normalize(vec3(0.45, 0.8, 0.35));\n"
  "  float diffuse = max(dot(n, key), 0.0);\n"
  "  float sky = 0.5 + 0.5 * n.y;\n"
  "  vec3 base = u_textured != 0 ? v_color * texture(u_base, v_uv).rgb : v_color;\n"
  "  vec3 c = base * (0.22 + 0.28 * sky + 0.62 * diffuse);\n"
  "  float fog = clamp((length(v_world - u_eye) - u_fog.x) / (u_fog.y - u_fog.x), 0.0, 0.7);\n"
  "  frag = vec4(mix(c, vec3(0.72, 0.80, 0.88), fog), 1.0);\n"
  "}\n";

static const char *line_vs =
  "#version 330 core\n"
  "layout(location=0) in vec3 a_pos;\n"
  "layout(location=1) in vec3 a_color;\n"
  "uniform mat4 u_view_proj;\n"
  "uniform float u_point_size;\n"
  "out vec3 v_color;\n"
  "void main() { v_color = a_color; gl_Position = u_view_proj * vec4(a_pos, 1.0); gl_PointSize = u_point_size; }\n";

static const char *line_fs =
  "#version 330 core\n"
  "in vec3 v_color; out vec4 frag;\n"
  "void main() { frag = vec4(v_color, 1.0); }\n";

static GLuint compile(adapt_gl *gl, GLenum type, const char *src, adapt_error *err) {
  GLuint s = gl->CreateShader(type);
  gl->ShaderSource(s, 1, &src, NULL);
  gl->CompileShader(s);
  GLint ok = 0;
  gl->GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    gl->GetShaderInfoLog(s, sizeof log, NULL, log);
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "renderer: shader compile failed: %s", log);
    gl->DeleteShader(s);
    return 0;
  }
  return s;
}

static GLuint link(adapt_gl *gl, const char *vs, const char *fs, adapt_error *err) {
  GLuint v = compile(gl, GL_VERTEX_SHADER, vs, err);
  if (!v) return 0;
  GLuint f = compile(gl, GL_FRAGMENT_SHADER, fs, err);
  if (!f) { gl->DeleteShader(v); return 0; }
  GLuint p = gl->CreateProgram();
  gl->AttachShader(p, v);
  gl->AttachShader(p, f);
  gl->LinkProgram(p);
  gl->DeleteShader(v);
  gl->DeleteShader(f);
  GLint ok = 0;
  gl->GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024];
    gl->GetProgramInfoLog(p, sizeof log, NULL, log);
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "renderer: shader link failed: %s", log);
    gl->DeleteProgram(p);
    return 0;
  }
  return p;
}

adapt_renderer *adapt_renderer_make(adapt_gl_getproc getproc, adapt_error *err) {
  adapt_renderer *r = calloc(1, sizeof *r);
  if (!r) { adapt_error_set(err, ADAPT_ERR_NOMEM, "renderer: out of memory"); return NULL; }
  if (!adapt_gl_load(&r->gl, getproc, err)) { free(r); return NULL; }
  adapt_gl *gl = &r->gl;
  const char *name = (const char *)gl->GetString(GL_RENDERER);
  snprintf(r->name, sizeof r->name, "%s", name ? name : "unknown");
  r->mesh_prog = link(gl, mesh_vs, mesh_fs, err);
  if (!r->mesh_prog) { free(r); return NULL; }
  r->line_prog = link(gl, line_vs, line_fs, err);
  if (!r->line_prog) { gl->DeleteProgram(r->mesh_prog); free(r); return NULL; }
  r->u_view_proj = gl->GetUniformLocation(r->mesh_prog, "u_view_proj");
  r->u_model = gl->GetUniformLocation(r->mesh_prog, "u_model");
  r->u_skinned = gl->GetUniformLocation(r->mesh_prog, "u_skinned");
  r->u_joint_base = gl->GetUniformLocation(r->mesh_prog, "u_joint_base");
  r->u_joints = gl->GetUniformLocation(r->mesh_prog, "u_joints");
  r->u_tint = gl->GetUniformLocation(r->mesh_prog, "u_tint");
  r->u_eye = gl->GetUniformLocation(r->mesh_prog, "u_eye");
  r->u_base = gl->GetUniformLocation(r->mesh_prog, "u_base");
  r->u_textured = gl->GetUniformLocation(r->mesh_prog, "u_textured");
  r->u_fog = gl->GetUniformLocation(r->mesh_prog, "u_fog");
  r->ul_view_proj = gl->GetUniformLocation(r->line_prog, "u_view_proj");
  r->ul_point_size = gl->GetUniformLocation(r->line_prog, "u_point_size");
  gl->GenBuffers(1, &r->joint_tbo);
  gl->GenTextures(1, &r->joint_tex);
  gl->GenVertexArrays(1, &r->line_vao);
  gl->GenBuffers(1, &r->line_vbo);
  gl->BindVertexArray(r->line_vao);
  gl->BindBuffer(GL_ARRAY_BUFFER, r->line_vbo);
  gl->EnableVertexAttribArray(0);
  gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(line_vertex), (void *)offsetof(line_vertex, pos));
  gl->EnableVertexAttribArray(1);
  gl->VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(line_vertex), (void *)offsetof(line_vertex, color));
  gl->BindVertexArray(0);
  return r;
}

void adapt_renderer_destroy(adapt_renderer *r) {
  if (!r) return;
  adapt_gl *gl = &r->gl;
  for (int i = 0; i < r->model_count; i++) gpu_model_free(r, &r->models[i]);
  gl->DeleteBuffers(1, &r->joint_tbo);
  gl->DeleteTextures(1, &r->joint_tex);
  gl->DeleteVertexArrays(1, &r->line_vao);
  gl->DeleteBuffers(1, &r->line_vbo);
  gl->DeleteProgram(r->mesh_prog);
  gl->DeleteProgram(r->line_prog);
  free(r->lines);
  free(r->text);
  free(r->points);
  free(r->joint_buf);
  free(r);
}

const char *adapt_renderer_name(const adapt_renderer *r) { return r->name; }

static void gpu_model_free(adapt_renderer *r, gpu_model *g) {
  adapt_gl *gl = &r->gl;
  for (int k = 0; k < g->mesh_count; k++) {
    gpu_mesh *m = &g->meshes[k];
    gl->DeleteVertexArrays(1, &m->vao);
    gl->DeleteBuffers(1, &m->vbo);
    gl->DeleteBuffers(1, &m->ibo);
  }
  if (g->texture_count) gl->DeleteTextures(g->texture_count, g->textures);
  free(g->textures);
  free(g->meshes);
  memset(g, 0, sizeof *g);
}

/* The GPU copy of m, made on first use. A copy whose model has gone (its
** address now holds a model with another serial) is replaced; when the
** table is full, the oldest copy makes room. */
static gpu_model *gpu_model_for(adapt_renderer *r, const adapt_model *m) {
  for (int i = 0; i < r->model_count; i++)
    if (r->models[i].model == m) {
      if (r->models[i].serial == m->serial) return &r->models[i];
      gpu_model_free(r, &r->models[i]);
      r->models[i] = r->models[--r->model_count];
      break;
    }
  if (r->model_count == MAX_GPU_MODELS) {
    gpu_model_free(r, &r->models[0]);
    memmove(&r->models[0], &r->models[1], sizeof(gpu_model) * (MAX_GPU_MODELS - 1));
    r->model_count--;
  }
  gpu_model *g = &r->models[r->model_count];
  memset(g, 0, sizeof *g);
  g->meshes = calloc((size_t)m->mesh_count + 1, sizeof(gpu_mesh));
  if (!g->meshes) return NULL;
  g->textures = calloc((size_t)m->texture_count + 1, sizeof(GLuint));
  if (!g->textures) { free(g->meshes); return NULL; }
  r->model_count++;
  g->model = m;
  g->serial = m->serial;
  g->mesh_count = m->mesh_count;
  adapt_gl *gl = &r->gl;
  /* base-colour images: mipmapped, repeated (glTF's default sampler) */
  g->texture_count = m->texture_count;
  if (m->texture_count) gl->GenTextures(m->texture_count, g->textures);
  gl->ActiveTexture(GL_TEXTURE1);
  for (int t = 0; t < m->texture_count; t++) {
    const adapt_texture *src = &m->textures[t];
    gl->BindTexture(GL_TEXTURE_2D, g->textures[t]);
    gl->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, src->width, src->height, 0, GL_RGBA, GL_UNSIGNED_BYTE, src->rgba);
    gl->GenerateMipmap(GL_TEXTURE_2D);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }
  gl->BindTexture(GL_TEXTURE_2D, 0);
  gl->ActiveTexture(GL_TEXTURE0);
  for (int k = 0; k < m->mesh_count; k++) {
    const adapt_mesh *src = &m->meshes[k];
    gpu_mesh *dst = &g->meshes[k];
    dst->index_count = src->index_count;
    dst->skin = src->skin;
    dst->texture = src->texture >= 0 && src->texture < m->texture_count ? g->textures[src->texture] : 0;
    gl->GenVertexArrays(1, &dst->vao);
    gl->BindVertexArray(dst->vao);
    gl->GenBuffers(1, &dst->vbo);
    gl->BindBuffer(GL_ARRAY_BUFFER, dst->vbo);
    gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(adapt_vertex) * (size_t)src->vertex_count), src->vertices, GL_STATIC_DRAW);
    gl->GenBuffers(1, &dst->ibo);
    gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, dst->ibo);
    gl->BufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(uint32_t) * (size_t)src->index_count), src->indices, GL_STATIC_DRAW);
    GLsizei stride = sizeof(adapt_vertex);
    gl->EnableVertexAttribArray(0);
    gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void *)offsetof(adapt_vertex, pos));
    gl->EnableVertexAttribArray(1);
    gl->VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, (void *)offsetof(adapt_vertex, normal));
    gl->EnableVertexAttribArray(2);
    gl->VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, (void *)offsetof(adapt_vertex, color));
    gl->EnableVertexAttribArray(3);
    gl->VertexAttribIPointer(3, 4, GL_UNSIGNED_SHORT, stride, (void *)offsetof(adapt_vertex, joints));
    gl->EnableVertexAttribArray(4);
    gl->VertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, stride, (void *)offsetof(adapt_vertex, weights));
    gl->EnableVertexAttribArray(5);
    gl->VertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, stride, (void *)offsetof(adapt_vertex, uv));
  }
  gl->BindVertexArray(0);
  return g;
}

static bool push_vertex(line_vertex **buf, int *count, int *cap, adapt_vec3 p, adapt_vec3 c) {
  if (*count == *cap) {
    int ncap = *cap ? *cap * 2 : 1024;
    line_vertex *nb = realloc(*buf, sizeof(line_vertex) * (size_t)ncap);
    if (!nb) return false;
    *buf = nb;
    *cap = ncap;
  }
  line_vertex *v = &(*buf)[(*count)++];
  v->pos[0] = p.x; v->pos[1] = p.y; v->pos[2] = p.z;
  v->color[0] = c.x; v->color[1] = c.y; v->color[2] = c.z;
  return true;
}

void adapt_renderer_text(adapt_renderer *r, float x, float y, float scale, const char *text, adapt_vec3 rgb) {
  /* stb_easy_font gives quads (4 vertices of 16 bytes each); we keep triangles */
  static char quads[16 * 4 * 2048];
  char line[1024];
  float ly = y;
  for (const char *p = text; *p;) {
    size_t n = strcspn(p, "\n");
    if (n >= sizeof line) n = sizeof line - 1;
    memcpy(line, p, n);
    line[n] = '\0';
    unsigned char col[4] = {255, 255, 255, 255};
    int q = stb_easy_font_print(0, 0, line, col, quads, sizeof quads);
    for (int k = 0; k < q; k++) {
      const float *v[4];
      for (int c = 0; c < 4; c++) v[c] = (const float *)(quads + (size_t)(k * 4 + c) * 16);
      static const int tri[6] = {0, 1, 2, 0, 2, 3};
      for (int t = 0; t < 6; t++)
        if (!push_vertex(&r->text, &r->text_count, &r->text_cap, adapt_v3(x + v[tri[t]][0] * scale, ly + v[tri[t]][1] * scale, 0), rgb)) return;
    }
    ly += 12.0f * scale;
    p += n;
    if (*p == '\n') p++;
  }
}

/* The overlay: text triangles over everything, pixel coordinates from the top left. */
static void draw_text(adapt_renderer *r, int width, int height) {
  if (r->text_count < 3) { r->text_count = 0; return; }
  adapt_gl *gl = &r->gl;
  float ortho[16] = {2.0f / (float)width, 0, 0, 0, 0, -2.0f / (float)height, 0, 0, 0, 0, 1, 0, -1, 1, 0, 1};
  gl->Disable(GL_DEPTH_TEST);
  gl->UseProgram(r->line_prog);
  gl->UniformMatrix4fv(r->ul_view_proj, 1, GL_FALSE, ortho);
  gl->BindVertexArray(r->line_vao);
  gl->BindBuffer(GL_ARRAY_BUFFER, r->line_vbo);
  gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(line_vertex) * (size_t)r->text_count), r->text, GL_STREAM_DRAW);
  gl->DrawArrays(GL_TRIANGLES, 0, r->text_count - r->text_count % 3);
  gl->BindVertexArray(0);
  gl->Enable(GL_DEPTH_TEST);
  r->text_count = 0;
}

void adapt_renderer_line(adapt_renderer *r, adapt_vec3 a, adapt_vec3 b, adapt_vec3 rgb) {
  if (push_vertex(&r->lines, &r->line_count, &r->line_cap, a, rgb) &&
      !push_vertex(&r->lines, &r->line_count, &r->line_cap, b, rgb))
    r->line_count--; /* keep pairs */
}

void adapt_renderer_point(adapt_renderer *r, adapt_vec3 p, float size, adapt_vec3 rgb) {
  (void)size; /* one size per frame for now: the largest queued */
  push_vertex(&r->points, &r->point_count, &r->point_cap, p, rgb);
}

adapt_vec3 adapt_contribution_colour(int slot) {
  static const float colours[8][3] = {
    {0.95f, 0.20f, 0.15f}, {0.15f, 0.40f, 0.95f}, {0.15f, 0.85f, 0.25f}, {1.00f, 0.85f, 0.10f},
    {0.85f, 0.20f, 0.90f}, {0.10f, 0.90f, 0.90f}, {1.00f, 0.55f, 0.10f}, {1.00f, 1.00f, 1.00f},
  };
  const float *c = colours[(slot < 0 ? 0 : slot) % 8];
  return adapt_v3(c[0], c[1], c[2]);
}

adapt_vec3 adapt_character_tint(int index) {
  static const float palette[10][3] = {
    {0.85f, 0.30f, 0.25f}, {0.25f, 0.45f, 0.80f}, {0.30f, 0.65f, 0.35f}, {0.90f, 0.65f, 0.20f},
    {0.60f, 0.35f, 0.70f}, {0.20f, 0.65f, 0.70f}, {0.85f, 0.45f, 0.60f}, {0.55f, 0.55f, 0.55f},
    {0.60f, 0.40f, 0.25f}, {0.75f, 0.80f, 0.30f},
  };
  const float *c = palette[(index < 0 ? -index : index) % 10];
  return adapt_v3(c[0], c[1], c[2]);
}

static void ensure_joint_buf(adapt_renderer *r, size_t floats) {
  if (floats <= r->joint_buf_cap) return;
  size_t cap = r->joint_buf_cap ? r->joint_buf_cap : 4096;
  while (cap < floats) cap *= 2;
  float *nb = realloc(r->joint_buf, cap * sizeof(float));
  if (!nb) return;
  r->joint_buf = nb;
  r->joint_buf_cap = cap;
}

static void draw_debug(adapt_renderer *r, const float vp[16]) {
  adapt_gl *gl = &r->gl;
  gl->UseProgram(r->line_prog);
  gl->UniformMatrix4fv(r->ul_view_proj, 1, GL_FALSE, vp);
  gl->Uniform1f(r->ul_point_size, 6.0f);
  gl->BindVertexArray(r->line_vao);
  gl->BindBuffer(GL_ARRAY_BUFFER, r->line_vbo);
  if (r->line_count >= 2) {
    gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(line_vertex) * (size_t)r->line_count), r->lines, GL_STREAM_DRAW);
    gl->DrawArrays(GL_LINES, 0, r->line_count & ~1);
  }
  if (r->point_count > 0) {
    gl->Enable(GL_PROGRAM_POINT_SIZE);
    gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(line_vertex) * (size_t)r->point_count), r->points, GL_STREAM_DRAW);
    gl->DrawArrays(GL_POINTS, 0, r->point_count);
    gl->Disable(GL_PROGRAM_POINT_SIZE);
  }
  gl->BindVertexArray(0);
  r->line_count = r->point_count = 0;
}

static void nav_line(void *ud, adapt_vec3 a, adapt_vec3 b, adapt_vec3 rgb) { adapt_renderer_line(ud, a, b, rgb); }

/* One mesh, with its base-colour texture on unit 1 when it has one. */
static void draw_mesh(adapt_renderer *r, const gpu_mesh *m) {
  adapt_gl *gl = &r->gl;
  gl->Uniform1i(r->u_textured, m->texture != 0);
  if (m->texture) {
    gl->ActiveTexture(GL_TEXTURE1);
    gl->BindTexture(GL_TEXTURE_2D, m->texture);
    gl->ActiveTexture(GL_TEXTURE0);
  }
  gl->BindVertexArray(m->vao);
  gl->DrawElements(GL_TRIANGLES, m->index_count, GL_UNSIGNED_INT, 0);
}

void adapt_renderer_draw(adapt_renderer *r, const adapt_world *w, const adapt_camera *cam, int width, int height,
                         const adapt_render_options *opt) {
  const adapt_world *w_ = w;
  adapt_gl *gl = &r->gl;
  adapt_render_options o = opt ? *opt : (adapt_render_options){0};
  float vp[16];
  adapt_camera_view_proj(cam, width, height, vp);
  gl->BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl->Viewport(0, 0, width, height);
  gl->ClearColor(0.72f, 0.80f, 0.88f, 1.0f);
  gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl->Enable(GL_DEPTH_TEST);
  gl->DepthFunc(GL_LEQUAL);

  gl->UseProgram(r->mesh_prog);
  gl->UniformMatrix4fv(r->u_view_proj, 1, GL_FALSE, vp);
  gl->Uniform3f(r->u_eye, cam->eye.x, cam->eye.y, cam->eye.z);
  gl->Uniform1i(r->u_joints, 0);
  gl->Uniform1i(r->u_base, 1);
  float fog_near, fog_far;
  adapt_camera_fog(w, cam, &fog_near, &fog_far);
  gl->Uniform2f(r->u_fog, fog_near, fog_far);
  gl->Uniform3f(r->u_tint, 0.5f, 0.5f, 0.5f);

  /* environment: pushed back a little so the grid and debug lines show */
  gl->Enable(GL_POLYGON_OFFSET_FILL);
  gl->PolygonOffset(1.0f, 1.0f);
  gl->Uniform1i(r->u_skinned, 0);
  for (int i = 0; i < adapt_world_environment_count(w); i++) {
    const adapt_environment_item *e = adapt_world_environment(w, i);
    gpu_model *g = gpu_model_for(r, e->model);
    if (!g) continue;
    float m[16];
    adapt_m4_from_trs(m, e->transform.t, e->transform.r, adapt_v3(1, 1, 1));
    gl->UniformMatrix4fv(r->u_model, 1, GL_FALSE, m);
    for (int k = 0; k < g->mesh_count; k++) {
      draw_mesh(r, &g->meshes[k]);
    }
  }
  gl->Disable(GL_POLYGON_OFFSET_FILL);

  /* characters: every skin matrix of the frame in one texture buffer */
  adapt_character_id ids[1024];
  int n = adapt_world_characters(w, ids, 1024);
  if (n > 1024) n = 1024;
  size_t total = 0;
  for (int i = 0; i < n; i++) {
    const adapt_model *m = adapt_world_character_const(w, ids[i])->model;
    for (int s = 0; s < m->skin_count; s++) total += (size_t)m->skins[s].joint_count;
  }
  ensure_joint_buf(r, total * 16 + 16);
  int bases[1024][4];
  size_t at = 0;
  float (*mats)[16] = malloc(sizeof(float[16]) * ADAPT_MAX_JOINTS);
  for (int i = 0; i < n && mats && r->joint_buf_cap >= total * 16; i++) {
    const adapt_character *c = adapt_world_character_const(w, ids[i]);
    const adapt_model *m = c->model;
    adapt_l2m_job l2m = {m->skeleton, c->local, NULL, mats};
    adapt_l2m_run(&l2m);
    for (int s = 0; s < m->skin_count && s < 4; s++) {
      bases[i][s] = (int)(at / 16);
      for (int k = 0; k < m->skins[s].joint_count; k++, at += 16)
        adapt_m4_mul(&r->joint_buf[at], mats[m->skins[s].joints[k]], m->skins[s].inverse_bind[k]);
    }
  }
  free(mats);
  gl->BindBuffer(GL_TEXTURE_BUFFER, r->joint_tbo);
  gl->BufferData(GL_TEXTURE_BUFFER, (GLsizeiptr)(at ? at * sizeof(float) : 64), at ? r->joint_buf : NULL, GL_STREAM_DRAW);
  gl->ActiveTexture(GL_TEXTURE0);
  gl->BindTexture(GL_TEXTURE_BUFFER, r->joint_tex);
  gl->TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, r->joint_tbo);
  for (int i = 0; i < n && at > 0; i++) {
    const adapt_character *c = adapt_world_character_const(w, ids[i]);
    gpu_model *g = gpu_model_for(r, c->model);
    if (!g) continue;
    adapt_xform root = adapt_character_root(c);
    float m[16];
    adapt_m4_from_trs(m, root.t, root.r, adapt_v3(1, 1, 1));
    gl->UniformMatrix4fv(r->u_model, 1, GL_FALSE, m);
    adapt_vec3 tint = adapt_character_tint(i);
    gl->Uniform3f(r->u_tint, tint.x, tint.y, tint.z);
    for (int k = 0; k < g->mesh_count; k++) {
      int skin = g->meshes[k].skin;
      gl->Uniform1i(r->u_skinned, skin >= 0 && skin < 4);
      gl->Uniform1i(r->u_joint_base, skin >= 0 && skin < 4 ? bases[i][skin] : 0);
      if (skin < 0) { /* a static mesh inside a character model: place it with the skeleton's space */
        gl->UniformMatrix4fv(r->u_model, 1, GL_FALSE, m);
      }
      draw_mesh(r, &g->meshes[k]);
    }
  }
  gl->BindVertexArray(0);

  if (!o.hide_grid) { /* 1 m grid over 30 m, axes in colour */
    for (int i = -15; i <= 15; i++) {
      adapt_vec3 c = i == 0 ? adapt_v3(0.35f, 0.35f, 0.35f) : adapt_v3(0.45f, 0.48f, 0.44f);
      adapt_renderer_line(r, adapt_v3((float)i, 0.002f, -15), adapt_v3((float)i, 0.002f, 15), i == 0 ? adapt_v3(0.2f, 0.3f, 0.8f) : c);
      adapt_renderer_line(r, adapt_v3(-15, 0.002f, (float)i), adapt_v3(15, 0.002f, (float)i), i == 0 ? adapt_v3(0.8f, 0.25f, 0.2f) : c);
    }
  }
  if (o.navigation && adapt_world_nav_const(w_)) adapt_nav_debug_draw(adapt_world_nav_const(w_), nav_line, r);
  const adapt_marker_line *marks;
  for (int i = 0, n = adapt_world_lines(w_, &marks); i < n; i++) adapt_renderer_line(r, marks[i].a, marks[i].b, marks[i].rgb);
  adapt_prop_id props[ADAPT_MAX_PROPS];
  int prop_count = adapt_world_props(w_, props, ADAPT_MAX_PROPS);
  for (int i = 0; i < prop_count && i < ADAPT_MAX_PROPS; i++) { /* props: a ring of lines around each */
    const adapt_prop *p = adapt_world_prop(w_, props[i]);
    for (int k = 0; k < 12; k++) {
      float a0 = (float)k * ADAPT_PI / 6, a1 = (float)(k + 1) * ADAPT_PI / 6;
      for (int plane = 0; plane < 2; plane++) {
        adapt_vec3 u = plane ? adapt_v3(1, 0, 0) : adapt_v3(0, 0, 1), v = adapt_v3(0, 1, 0);
        adapt_renderer_line(r, adapt_v3_add(p->position, adapt_v3_add(adapt_v3_scale(u, p->radius * cosf(a0)), adapt_v3_scale(v, p->radius * sinf(a0)))),
                            adapt_v3_add(p->position, adapt_v3_add(adapt_v3_scale(u, p->radius * cosf(a1)), adapt_v3_scale(v, p->radius * sinf(a1)))),
                            adapt_v3(0.95f, 0.85f, 0.1f));
      }
    }
  }
  if (o.contributions) { /* DESIGN's Figure 2: each joint in the mix of its choreographers' colours */
    float *w = malloc(sizeof(float) * ADAPT_MAX_JOINTS * ADAPT_MAX_NODES);
    for (int i = 0; i < n && w; i++) {
      const adapt_character *c = adapt_world_character_const(w_, ids[i]);
      const adapt_graph *g = adapt_coord_graph(c->coord);
      const adapt_skeleton *s = c->model->skeleton;
      int S = g->slot_count;
      if (!adapt_coord_contributions(c->coord, w, ADAPT_MAX_JOINTS * ADAPT_MAX_NODES)) continue;
      adapt_xform root = adapt_character_root(c);
      const adapt_xform *model_pose = adapt_character_model_pose(c);
      adapt_vec3 col[ADAPT_MAX_JOINTS];
      for (int j = 0; j < s->joint_count; j++) {
        col[j] = adapt_v3(0, 0, 0);
        for (int k = 0; k < S; k++) col[j] = adapt_v3_add(col[j], adapt_v3_scale(adapt_contribution_colour(k), w[j * S + k]));
        adapt_renderer_point(r, adapt_xform_point(root, model_pose[j].t), 8.0f, col[j]);
        if (s->parents[j] >= 0)
          adapt_renderer_line(r, adapt_xform_point(root, model_pose[s->parents[j]].t), adapt_xform_point(root, model_pose[j].t), col[j]);
      }
    }
    free(w);
    gl->Disable(GL_DEPTH_TEST);
  }
  if (o.skeletons) {
    for (int i = 0; i < n; i++) {
      const adapt_character *c = adapt_world_character_const(w, ids[i]);
      adapt_xform root = adapt_character_root(c);
      const adapt_xform *model_pose = adapt_character_model_pose(c);
      const adapt_skeleton *s = c->model->skeleton;
      for (int j = 1; j < s->joint_count; j++)
        if (s->parents[j] >= 0)
          adapt_renderer_line(r, adapt_xform_point(root, model_pose[s->parents[j]].t), adapt_xform_point(root, model_pose[j].t),
                              adapt_v3(1, 1, 0.2f));
    }
    gl->Disable(GL_DEPTH_TEST);
  }
  draw_debug(r, vp);
  gl->Enable(GL_DEPTH_TEST);
  draw_text(r, width, height);
}

void adapt_renderer_read_pixels(adapt_renderer *r, int width, int height, uint8_t *rgba) {
  adapt_gl *gl = &r->gl;
  gl->Finish();
  gl->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  /* GL rows start at the bottom */
  size_t row = (size_t)width * 4;
  uint8_t *tmp = malloc(row);
  if (!tmp) return;
  for (int y = 0; y < height / 2; y++) {
    uint8_t *a = rgba + (size_t)y * row, *b = rgba + (size_t)(height - 1 - y) * row;
    memcpy(tmp, a, row); memcpy(a, b, row); memcpy(b, tmp, row);
  }
  free(tmp);
  for (size_t i = 0; i < (size_t)width * height; i++) rgba[i * 4 + 3] = 255;
}

/*
** glb_writer.c -- see glb_writer.h.
*/
#include "glb_writer.h"

#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void die(const char *msg) {
  fprintf(stderr, "asset generator: %s\n", msg);
  exit(1);
}

void glb_init(glb_writer *w, const char *generator) {
  memset(w, 0, sizeof *w);
  w->root = cJSON_CreateObject();
  cJSON *asset = cJSON_AddObjectToObject(w->root, "asset");
  cJSON_AddStringToObject(asset, "version", "2.0");
  cJSON_AddStringToObject(asset, "generator", generator);
  w->nodes = cJSON_AddArrayToObject(w->root, "nodes");
  w->meshes = cJSON_AddArrayToObject(w->root, "meshes");
  w->materials = cJSON_AddArrayToObject(w->root, "materials");
  w->skins = cJSON_AddArrayToObject(w->root, "skins");
  w->animations = cJSON_AddArrayToObject(w->root, "animations");
  w->accessors = cJSON_AddArrayToObject(w->root, "accessors");
  w->views = cJSON_AddArrayToObject(w->root, "bufferViews");
}

static size_t append(glb_writer *w, const void *data, size_t len) {
  while (w->bin_len % 4) w->bin_len++; /* 4-byte alignment for every view */
  if (w->bin_len + len > w->bin_cap) {
    size_t cap = w->bin_cap ? w->bin_cap : 65536;
    while (cap < w->bin_len + len) cap *= 2;
    unsigned char *nb = realloc(w->bin, cap);
    if (!nb) die("out of memory");
    memset(nb + w->bin_cap, 0, cap - w->bin_cap);
    w->bin = nb;
    w->bin_cap = cap;
  }
  size_t off = w->bin_len;
  memcpy(w->bin + off, data, len);
  w->bin_len += len;
  return off;
}

static int comps_of(const char *type) {
  if (!strcmp(type, "SCALAR")) return 1;
  if (!strcmp(type, "VEC2")) return 2;
  if (!strcmp(type, "VEC3")) return 3;
  if (!strcmp(type, "VEC4")) return 4;
  if (!strcmp(type, "MAT4")) return 16;
  die("unknown accessor type");
  return 0;
}

int glb_accessor(glb_writer *w, const void *data, int count, const char *type, int component, int with_minmax, int target) {
  int comps = comps_of(type);
  size_t csize = component == 5123 ? 2 : 4;
  size_t len = (size_t)count * comps * csize;
  size_t off = append(w, data, len);
  cJSON *view = cJSON_CreateObject();
  cJSON_AddNumberToObject(view, "buffer", 0);
  cJSON_AddNumberToObject(view, "byteOffset", (double)off);
  cJSON_AddNumberToObject(view, "byteLength", (double)len);
  if (target) cJSON_AddNumberToObject(view, "target", target);
  cJSON_AddItemToArray(w->views, view);
  cJSON *acc = cJSON_CreateObject();
  cJSON_AddNumberToObject(acc, "bufferView", cJSON_GetArraySize(w->views) - 1);
  cJSON_AddNumberToObject(acc, "componentType", component);
  cJSON_AddNumberToObject(acc, "count", count);
  cJSON_AddStringToObject(acc, "type", type);
  if (with_minmax && component == 5126) {
    const float *f = data;
    cJSON *mn = cJSON_AddArrayToObject(acc, "min"), *mx = cJSON_AddArrayToObject(acc, "max");
    for (int c = 0; c < comps; c++) {
      float lo = FLT_MAX, hi = -FLT_MAX;
      for (int i = 0; i < count; i++) {
        float v = f[i * comps + c];
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
      cJSON_AddItemToArray(mn, cJSON_CreateNumber(lo));
      cJSON_AddItemToArray(mx, cJSON_CreateNumber(hi));
    }
  }
  cJSON_AddItemToArray(w->accessors, acc);
  return cJSON_GetArraySize(w->accessors) - 1;
}

int glb_add_node(glb_writer *w, cJSON *node) {
  cJSON_AddItemToArray(w->nodes, node);
  return cJSON_GetArraySize(w->nodes) - 1;
}

void glb_add_child(glb_writer *w, int parent, int child) {
  cJSON *p = cJSON_GetArrayItem(w->nodes, parent);
  cJSON *children = cJSON_GetObjectItem(p, "children");
  if (!children) children = cJSON_AddArrayToObject(p, "children");
  cJSON_AddItemToArray(children, cJSON_CreateNumber(child));
}

int glb_add_material(glb_writer *w, const char *name, float r, float g, float b) {
  cJSON *m = cJSON_CreateObject();
  cJSON_AddStringToObject(m, "name", name);
  cJSON *pbr = cJSON_AddObjectToObject(m, "pbrMetallicRoughness");
  float c[4] = {r, g, b, 1};
  cJSON_AddItemToObject(pbr, "baseColorFactor", cJSON_CreateFloatArray(c, 4));
  cJSON_AddNumberToObject(pbr, "metallicFactor", 0);
  cJSON_AddNumberToObject(pbr, "roughnessFactor", 1);
  cJSON_AddItemToArray(w->materials, m);
  return cJSON_GetArraySize(w->materials) - 1;
}

void glb_set_scene(glb_writer *w, const int *roots, int count) {
  cJSON_AddNumberToObject(w->root, "scene", 0);
  cJSON *scenes = cJSON_AddArrayToObject(w->root, "scenes");
  cJSON *s = cJSON_CreateObject();
  cJSON *nodes = cJSON_AddArrayToObject(s, "nodes");
  for (int i = 0; i < count; i++) cJSON_AddItemToArray(nodes, cJSON_CreateNumber(roots[i]));
  cJSON_AddItemToArray(scenes, s);
}

static void put_u32(FILE *f, uint32_t v) {
  unsigned char b[4] = {(unsigned char)v, (unsigned char)(v >> 8), (unsigned char)(v >> 16), (unsigned char)(v >> 24)};
  fwrite(b, 1, 4, f);
}

void glb_write(glb_writer *w, const char *path) {
  while (w->bin_len % 4) w->bin_len++;
  cJSON *buffers = cJSON_AddArrayToObject(w->root, "buffers");
  cJSON *b = cJSON_CreateObject();
  cJSON_AddNumberToObject(b, "byteLength", (double)w->bin_len);
  cJSON_AddItemToArray(buffers, b);
  /* glTF forbids empty arrays */
  const char *maybe_empty[] = {"skins", "animations", "materials", "meshes"};
  for (int i = 0; i < 4; i++)
    if (cJSON_GetArraySize(cJSON_GetObjectItem(w->root, maybe_empty[i])) == 0) cJSON_DeleteItemFromObject(w->root, maybe_empty[i]);
  char *json = cJSON_PrintUnformatted(w->root);
  if (!json) die("out of memory");
  size_t jlen = strlen(json), jpad = (4 - jlen % 4) % 4;
  FILE *f = fopen(path, "wb");
  if (!f) { fprintf(stderr, "asset generator: cannot write %s\n", path); exit(1); }
  uint32_t total = (uint32_t)(12 + 8 + jlen + jpad + 8 + w->bin_len);
  put_u32(f, 0x46546C67u); put_u32(f, 2); put_u32(f, total);
  put_u32(f, (uint32_t)(jlen + jpad)); put_u32(f, 0x4E4F534Au);
  fwrite(json, 1, jlen, f);
  for (size_t i = 0; i < jpad; i++) fputc(' ', f);
  put_u32(f, (uint32_t)w->bin_len); put_u32(f, 0x004E4942u);
  fwrite(w->bin, 1, w->bin_len, f);
  if (fclose(f) != 0) { fprintf(stderr, "asset generator: error writing %s\n", path); exit(1); }
  free(json);
  free(w->bin);
  cJSON_Delete(w->root);
  memset(w, 0, sizeof *w);
}

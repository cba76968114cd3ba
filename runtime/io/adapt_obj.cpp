/*
** adapt_obj.cpp -- OBJ loading through tinyobjloader (C++ shim). Exceptions
** stop at the extern "C" edge.
*/
#include <tiny_obj_loader.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

extern "C" {
#include "io/adapt_obj.h"
}
#include "core/adapt_edge.hpp"

extern "C" void adapt_triangles_free(adapt_triangles *t) {
  if (!t) return;
  std::free(t->vertices);
  std::free(t->indices);
  std::memset(t, 0, sizeof *t);
}

extern "C" bool adapt_obj_load(const char *path, adapt_triangles *out, adapt_error *err) {
  std::memset(out, 0, sizeof *out);
  ADAPT_EDGE_TRY
  try {
    tinyobj::ObjReaderConfig cfg;
    cfg.triangulate = true;
    cfg.vertex_color = false;
    cfg.mtl_search_path = "";
    tinyobj::ObjReader reader;
    std::FILE *probe = std::fopen(path, "rb");
    if (!probe) { adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot open file", path); return false; }
    std::fclose(probe);
    if (!reader.ParseFromFile(path, cfg)) {
      std::string e = reader.Error();
      while (!e.empty() && (e.back() == '\n' || e.back() == '\r')) e.pop_back();
      adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: %s", path, e.empty() ? "not a valid OBJ file" : e.c_str());
      return false;
    }
    const tinyobj::attrib_t &a = reader.GetAttrib();
    std::vector<int> idx;
    int nv = (int)(a.vertices.size() / 3);
    for (const tinyobj::shape_t &s : reader.GetShapes())
      for (const tinyobj::index_t &i : s.mesh.indices) {
        if (i.vertex_index < 0 || i.vertex_index >= nv) {
          adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: shape '%s' uses vertex %d of %d", path, s.name.c_str(), i.vertex_index + 1, nv);
          return false;
        }
        idx.push_back(i.vertex_index);
      }
    if (nv < 3 || idx.size() < 3) { adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: no triangles", path); return false; }
    out->vertices = (float *)std::malloc(sizeof(float) * a.vertices.size());
    out->indices = (int *)std::malloc(sizeof(int) * idx.size());
    if (!out->vertices || !out->indices) { adapt_triangles_free(out); adapt_error_set(err, ADAPT_ERR_NOMEM, "%s: out of memory", path); return false; }
    for (size_t i = 0; i < a.vertices.size(); i++) out->vertices[i] = (float)a.vertices[i];
    std::memcpy(out->indices, idx.data(), sizeof(int) * idx.size());
    out->vertex_count = nv;
    out->triangle_count = (int)(idx.size() / 3);
    return true;
  } catch (...) {
    adapt_triangles_free(out);
    throw;
  }
  ADAPT_EDGE_CATCH(err, path, false)
}

/*
** adapt_gltf.h -- the glTF 2.0 loader (a C++ shim over tinygltf; no
** exception leaves it).
**
** Reads .gltf (with its buffers beside it) or .glb into an adapt_model: the
** first skin's joints as the skeleton (depth-first), every animation as a
** clip (LINEAR, STEP and CUBICSPLINE samplers), meshes with their skins, and
** the clip analysis (core/adapt_analysis.h). Every accessor is bounds-checked
** before it is read.
*/
#ifndef ADAPT_GLTF_H
#define ADAPT_GLTF_H

#include "core/adapt_model.h"

/* NULL with err naming the file and what was wrong. Every count and offset
** in the file is checked before anything is allocated for it; hierarchy
** walks are iterative and linear. Buffer and image URIs must resolve inside
** the model's own folder; only regular files are read. */
adapt_model *adapt_model_load(const char *path, adapt_error *err);
/* As adapt_model_load, with URIs also allowed inside `roots` (root_count
** folders; a world passes its asset folders). */
adapt_model *adapt_model_load_within(const char *path, const char *const *roots, int root_count, adapt_error *err);

#endif

/*
** adapt_assets.h -- a world's assets: where named assets are found, and the
** caches that load each model and each pose graph once per world.
**
** Search order for a name: a name with a '/' or a .glb/.gltf ending is first
** tried as a path (relative to the working directory); then, in each asset
** folder of the world's desc in order, NAME, NAME.glb and NAME.gltf. Models
** and graphs are owned by the world and shared by every character made from
** them; they live until the world is destroyed.
*/
#ifndef ADAPT_ASSETS_H
#define ADAPT_ASSETS_H

#include <stddef.h>

#include "world/adapt_character.h"

/* Resolves a name to a readable file path in out (cap bytes). False with
** err listing where it looked. */
bool adapt_world_resolve_asset(const adapt_world *world, const char *name, char *out, size_t cap, adapt_error *err);
/* Loads (once) and returns a model; NULL with err on failure. A skinned
** model stands as every character does (io/adapt_rig.h: metres, +y up,
** facing +z): by the rig profile rig names (NULL: the model's own
** NAME.rig.json beside it, if any) and what the file implies; a profile that
** is malformed, or names joints or clips the model lacks, fails the load
** with the key. */
const adapt_model *adapt_world_load_model(adapt_world *world, const char *name, adapt_error *err);
const adapt_model *adapt_world_load_model_rig(adapt_world *world, const char *name, const char *rig, adapt_error *err);
/* The model with the clips of the model named clips retargeted onto it
** (core/adapt_retarget.h; NULL: its own), `scale` times its size
** (core/adapt_model.h's adapt_model_scaled), made once per world, profile,
** clips and scale; scale 1 and no clips is the model itself. */
const adapt_model *adapt_world_load_model_scaled(adapt_world *world, const char *name, const char *rig, const char *clips, float scale,
                                                 adapt_error *err);

/* The node types graphs may use; add your own before spawning. */
adapt_registry *adapt_world_registry(adapt_world *world);
/* Loads (once per source and model) a graph: doc (a parsed document, with
** source naming where it came from and key its identity; NULL key: source)
** wins over graph (an asset name or path of a JSON file); with neither, the
** default graph of the model (anim/adapt_graph.h). */
adapt_graph *adapt_world_load_graph(adapt_world *world, const adapt_model *model, const char *graph,
                                    const cJSON *doc, const char *source, const char *key, adapt_error *err);
/* The model's own graph file, "<model>.graph.json" among the assets for a
** named model or beside the file for a path; false when there is none. */
bool adapt_world_model_graph_file(const adapt_world *world, const char *model, char *out, size_t cap);
/* The (shared, world-owned) graph of a character; rearranging it affects
** every character of the type. */
adapt_graph *adapt_world_graph_of(adapt_world *world, adapt_character_id id);

#endif

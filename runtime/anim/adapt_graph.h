/*
** adapt_graph.h -- the pose dataflow graph of a character type.
**
** A graph is authored once per character type, as JSON or as a Lua table of
** the same shape, validated when built, and shared by every character of
** that type (each character holds only its own shadows, weights and
** choreographer state: see adapt_coord.h). The schema:
**
**   { "name": "humanoid", "output": "NODE",
**     "weights": { "gaze": 0, ... },          initial values (optional)
**     "nodes": [
**       { "name": "walk", "choreographer": "clip_player",
**         "params": { "clip": "walk" }, "shadow": { "all": true } },
**       { "name": "look", "choreographer": "passthrough", "input": "body",
**         "shadow": { "below": "spine", "exclude_below": ["clavicle_l"] } },
**       { "name": "body", "blend": [ { "from": "walk" }, { "from": "wave", "weight": "gesture" } ] },
**       { "name": "limits", "filter": "clamp", "input": "body", "params": { ... } } ] }
**
** Shadows select joints by "joints" (names), "below" (a subtree, or a list of
** subtree roots), "parts" (body-part tags: "arm.l", ...) or "all", minus
** "exclude", "exclude_below" and "exclude_parts". Without a shadow a node
** covers what its type's coverage says, else every joint.
**
** Blend inputs are { from, weight } where weight is a weight name, a
** constant number, or absent (constant 1); a string is short for { from }.
** In a two-input blend whose first input has no weight and whose second has a
** named weight w, the first gets 1 - w: the (1-w, w) node of DESIGN section 3.
**
** Errors name the source (file) and the node: a cycle, an input naming no
** node, an unknown type or joint, a weight that no blend input uses, a
** generator given an input, a transformer or filter without one, an unknown
** field (typos are caught).
*/
#ifndef ADAPT_GRAPH_H
#define ADAPT_GRAPH_H

#include <cjson/cJSON.h>

#include "core/adapt_blend.h"
#include "anim/adapt_choreo.h"

#define ADAPT_MAX_NODES 64
#define ADAPT_MAX_WEIGHTS 64

typedef enum adapt_node_kind { ADAPT_NODE_CHOREO = 0, ADAPT_NODE_BLEND } adapt_node_kind;

typedef struct adapt_graph_input {
  int from;          /* node index */
  int weight;        /* weight index, -1 for a constant */
  float constant;
  bool complement;   /* weight is 1 - weights[weight] */
} adapt_graph_input;

typedef struct adapt_graph_node {
  char name[ADAPT_NAME_MAX];
  adapt_node_kind kind;
  const adapt_choreo_type *type;   /* choreographer or filter; NULL for blends */
  cJSON *params;                   /* owned copy, may be NULL */
  int input;                       /* transformer/filter input, else -1 */
  int input_count;                 /* blends */
  adapt_graph_input inputs[ADAPT_MAX_BLEND_INPUTS];
  adapt_joint_mask mask;           /* shadow (choreographers) or output coverage (others) */
  int slot;                        /* choreographers and filters: instance index, else -1 */
  size_t state_offset;             /* into a character's state block */
} adapt_graph_node;

typedef struct adapt_graph {
  char name[ADAPT_NAME_MAX];
  char source[512];
  const adapt_skeleton *skeleton;
  const adapt_model *model;
  int node_count;
  adapt_graph_node nodes[ADAPT_MAX_NODES];
  int output;
  int order[ADAPT_MAX_NODES];      /* evaluation order, computed once (and on rearrangement) */
  int weight_count;
  char weight_names[ADAPT_MAX_WEIGHTS][ADAPT_NAME_MAX];
  float weight_initial[ADAPT_MAX_WEIGHTS];
  int slot_count;                  /* nodes with instance state */
  bool main_thread;                /* some node's type must run on the stepping thread */
  int slot_node[ADAPT_MAX_NODES];  /* node of each slot */
  size_t state_bytes;              /* per character */
  size_t shadow_joints;            /* covered joints over all shadows, per character */
  unsigned version;                /* bumped by every rearrangement */
} adapt_graph;

/* Builds from a parsed document. source names it in errors (a path, or
** "script.lua:12" for a Lua table). model gives the skeleton and clips. */
adapt_graph *adapt_graph_build(const cJSON *doc, const char *source, const adapt_model *model,
                               const adapt_registry *registry, adapt_error *err);
/* Reads and builds a JSON file. */
adapt_graph *adapt_graph_load(const char *path, const adapt_model *model, const adapt_registry *registry,
                              adapt_error *err);
/* The fallback graph for a model without one, from what the rig has:
** "locomotion" over every joint (velocity-driven when a clip walks on both
** feet, else a clip player); beside it "sitting" and "jump" when the rig
** has sit_down, sit_idle and stand_up, or jump, clips (the clip library
** retargeted onto it has them); foot IK when both feet are tagged;
** "gesture" when it has gesture clips; "gaze" over the spine and head;
** "reach" and "reach_l" over each arm -- each layer only when its
** choreographer starts on the rig, weight 0 until used. */
adapt_graph *adapt_graph_default(const adapt_model *model, const adapt_registry *registry, adapt_error *err);
void adapt_graph_destroy(adapt_graph *graph);

int adapt_graph_find_node(const adapt_graph *graph, const char *name);
int adapt_graph_find_weight(const adapt_graph *graph, const char *name);

/*
** Rearranges the graph: nodes a and b (both choreographers, or both filters)
** trade places, each taking the other's input and the other's consumers, and
** each keeping its own weight. Used to change priority at run time; the
** characters sharing the graph keep their state. On error (the result would
** have a cycle) the graph is unchanged.
*/
bool adapt_graph_swap(adapt_graph *graph, const char *a, const char *b, adapt_error *err);

/* Graphviz DOT text; caller frees. */
char *adapt_graph_dot(const adapt_graph *graph);

/*
** Automatic derivation (DESIGN section 3): for each mask, depth C_d (the
** largest number of joints from the root to a covered joint, counting both
** ends) and coverage C_v (covered joints); specificity S = C_d / C_v.
** order[] receives the indices sorted by ascending S (ties keep their input
** order): broad choreographers first, specialized ones later.
*/
typedef struct adapt_specificity { int depth, coverage; float specificity; } adapt_specificity;
void adapt_graph_specificity(const adapt_skeleton *skeleton, const adapt_joint_mask *mask, adapt_specificity *out);
void adapt_graph_derive_order(const adapt_skeleton *skeleton, const adapt_joint_mask *masks, int count, int *order);
/* Builds a graph document from a list of choreographer node objects: sorted
** by specificity, chained by two-input blends "blend_<node>" whose weight is
** named after the node; transformers take the previous blend as input.
** Returns a new document (caller deletes) or NULL with err. */
cJSON *adapt_graph_derive(const cJSON *nodes, const char *name, const char *source, const adapt_model *model,
                          const adapt_registry *registry, adapt_error *err);

/* Parses a shadow specification into mask; node and source only for errors. */
bool adapt_graph_parse_shadow(const cJSON *spec, const adapt_skeleton *skeleton, const char *source, const char *node,
                              adapt_joint_mask *mask, adapt_error *err);

#endif

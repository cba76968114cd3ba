/*
** world_state.h -- the state of a world, private to world/ (as lstate.h is
** to Lua). Each module owns one part and is the only file that writes it:
**
**   adapt_world.c      slots, time, rng, nav, stats, notes, lines
**   adapt_assets.c     assets (paths, models, graphs, registry)
**   adapt_ground.c     ground (environment, triangle cache)
**   adapt_props.c      props
**   adapt_character.c  the characters' movement fields (adapt_character.h)
*/
#ifndef ADAPT_WORLD_STATE_H
#define ADAPT_WORLD_STATE_H

#include "core/adapt_pool.h"
#include "world/adapt_world.h"

#define WORLD_MAX_MODELS 64
#define WORLD_MAX_GRAPHS 64

typedef struct world_slot {
  uint16_t generation;
  bool alive;
  uint32_t order;               /* spawn counter, for stable iteration */
  adapt_character c;
} world_slot;

typedef struct world_assets {
  char paths[ADAPT_MAX_ASSET_PATHS][512];
  int path_count;
  struct { char path[512]; adapt_model *model; } models[WORLD_MAX_MODELS];
  int model_count;
  struct { char key[600]; const adapt_model *model; adapt_graph *graph; } graphs[WORLD_MAX_GRAPHS];
  int graph_count;
  adapt_registry registry;
} world_assets;

typedef struct world_ground {
  adapt_environment_item items[ADAPT_MAX_ENVIRONMENT];
  adapt_model *owned[ADAPT_MAX_ENVIRONMENT]; /* items[i]'s model when the world made it (blocks) */
  int count;
  float *tris;                  /* cached triangles, world space, 9 floats each */
  int tri_count, built_from;    /* triangles, and the item count they were made from */
} world_ground;

typedef struct world_prop {
  uint16_t generation;
  bool alive;
  adapt_prop p;
} world_prop;

/* Areas marked for the navmeshes built from now on, and the cost tables
** (filter 0 the default; the others made for per-character costs). */
#define WORLD_MAX_AREA_BOXES 256
typedef struct world_areas {
  char names[ADAPT_NAV_MAX_AREAS][32];       /* kind k + 1 is names[k] */
  int kind_count;
  adapt_nav_area boxes[WORLD_MAX_AREA_BOXES];
  int box_count;
  float costs[ADAPT_NAV_MAX_FILTERS][ADAPT_NAV_MAX_AREAS]; /* per table and kind; 0: unset (1) */
  int filter_count;                          /* tables in use, the default counted */
  adapt_nav_link links[ADAPT_NAV_MAX_LINKS]; /* built into the navmeshes from now on */
  int link_count;
} world_areas;

struct adapt_world {
  adapt_hit hits[ADAPT_MAX_HITS];   /* a ring: hit number k at hits[k % ADAPT_MAX_HITS] (adapt_props.c) */
  int hit_total;
  double dt, time;
  int64_t frame;
  uint64_t rng[4];
  world_slot *slots;
  int slot_count, slot_cap;
  uint32_t spawn_counter;
  adapt_coord_scratch *scratch[ADAPT_MAX_THREADS]; /* evaluation scratch, one per animating thread */
  adapt_pool *pool;              /* NULL: one thread */
  int *animate, animate_cap;     /* this step's slots animated on the pool */
  /* names of the characters that left since adapt_world_changes last
     ran, kept once it has run (before that nobody asks) */
  char (*gone)[ADAPT_NAME_MAX];
  int gone_count, gone_cap;
  bool reports_changes;
  bool track_contributions;
  adapt_coord_stats stats;
  adapt_nav *nav;
  world_areas areas;
  cJSON *trace_notes;            /* this frame's notes for the trace (an array), or NULL */
  adapt_marker_line *lines;      /* ADAPT_MAX_MARKER_LINES once allocated */
  int line_count;
  world_assets assets;
  world_ground ground;
  world_prop props[ADAPT_MAX_PROPS];
  int props_alive;               /* how many of them are: none, and the step passes them by */
  double (*clock)(void);         /* the profiler's, or NULL */
  adapt_world_profile profile;
};

/* Between modules. */
world_slot *world_slot_of(const adapt_world *w, adapt_character_id id);
adapt_character_id world_id_of(const adapt_world *w, const world_slot *s);
void world_assets_init(adapt_world *w, const adapt_world_desc *desc);
void world_assets_free(adapt_world *w);
void world_ground_free(adapt_world *w);    /* the triangle cache */
void world_ground_destroy(adapt_world *w); /* and the blocks */
/* The character module: a new character's movement fields; what the others
** see of it (before anyone is animated); the step in two parts, moving the
** root (on the stepping thread: it may touch navigation) and animating
** (any thread: it reads only itself, snapshots, the ground); its pose
** evaluated (dt 0 at spawn). */
void world_character_init(adapt_character *c);
void world_character_seen(adapt_character *c);
void world_character_move(adapt_world *w, adapt_character *c, float dt);
void world_character_animate(adapt_world *w, adapt_character *c, float dt, adapt_coord_scratch *scratch);
void world_character_pose(adapt_world *w, adapt_character *c, float dt, adapt_coord_scratch *scratch, adapt_root_motion *root_motion);
/* Builds the ground's triangle cache now if the environment changed, so
** that animating threads only read it. */
void world_ground_prepare(adapt_world *w);
/* The props module's two passes of a step: flight and hits before the
** characters move; held props following their joints after. */
void world_props_fly(adapt_world *w);
void world_props_follow(adapt_world *w);

#endif

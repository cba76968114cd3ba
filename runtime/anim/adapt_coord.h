/*
** adapt_coord.h -- the coordinator: one character's instance of a pose graph.
**
** The coordinator is the single point of contact with a character's
** choreographers. It owns their state and shadow poses, the character's
** weights (moving toward their targets at a bounded rate), the broadcast
** flags and the event queue, and evaluates the graph once per step:
**
**   1. weights move toward their targets (default 2.0 per second);
**   2. working back from the output, nodes whose weight is at epsilon (and
**      who fill no joint another input leaves uncovered) are bypassed:
**      their choreographers are not updated (level of detail for free),
**      unless their type reports them busy;
**   3. in the graph's order, generators update their shadow, transformers
**      re-solve on the pose they are handed, filters adjust, blends mix;
**   4. the output pose (rest for joints nothing covers) and the root travel
**      of the joints' contributors come out.
**
** Evaluation uses a caller-owned scratch (one per world, reused by every
** character), so a character's memory is only its state, shadows and weights.
*/
#ifndef ADAPT_COORD_H
#define ADAPT_COORD_H

#include "anim/adapt_graph.h"

#define ADAPT_DEFAULT_WEIGHT_RATE 2.0f
#define ADAPT_MAX_FLAGS 16   /* per character; names up to 31 bytes */
#define ADAPT_MAX_EVENTS 16  /* queued per character; when full the oldest is dropped */

typedef struct adapt_coord_scratch adapt_coord_scratch;

/* Scratch for graphs up to node_count nodes on joint_count-joint skeletons. */
adapt_coord_scratch *adapt_coord_scratch_make(void);
void adapt_coord_scratch_destroy(adapt_coord_scratch *s);

typedef struct adapt_coord_frame {
  adapt_vec3 position, velocity; /* the character's root, world */
  float heading;
  float dt;
  bool (*ground)(const void *ud, float x, float z, float y, float *height); /* optional */
  const void *ground_ud;                                                    /* also for character_point */
  bool (*character_point)(const void *ud, uint32_t character, const char *joint, adapt_vec3 *out); /* optional */
} adapt_coord_frame;

typedef struct adapt_coord_event {
  char name[ADAPT_NAME_MAX];
  char node[ADAPT_NAME_MAX];
} adapt_coord_event;

typedef struct adapt_coord_stats {
  int updated, skipped;          /* choreographers (and filters) in the last step */
} adapt_coord_stats;

adapt_coord *adapt_coord_make(const adapt_graph *graph, adapt_error *err);
void adapt_coord_destroy(adapt_coord *c);
const adapt_graph *adapt_coord_graph(const adapt_coord *c);

/*
** Relays a command. node NULL: to every node whose type accepts the command
** (at least one must). Returns how many nodes took it, or -1 with err.
*/
int adapt_coord_send(adapt_coord *c, const char *node, const adapt_message *msg, adapt_error *err);

/* Weights by name: target and rate (per second; <= 0 keeps the current
** rate). set_now also jumps the current value. Values are clamped to >= 0. */
bool adapt_coord_set_weight(adapt_coord *c, const char *name, float target, float rate, adapt_error *err);
bool adapt_coord_set_weight_now(adapt_coord *c, const char *name, float value, adapt_error *err);
bool adapt_coord_weight(const adapt_coord *c, const char *name, float *current, float *target);

float adapt_coord_flag(const adapt_coord *c, const char *name);
bool adapt_coord_set_flag(adapt_coord *c, const char *name, float value);
/* Takes the oldest queued event; false when none. */
bool adapt_coord_pop_event(adapt_coord *c, adapt_coord_event *out);
int adapt_coord_event_count(const adapt_coord *c);
/* How many events were ever queued (it only grows, wrapping): a new one raised is a new count. */
uint32_t adapt_coord_events_raised(const adapt_coord *c);
/* Queues an event from outside the graph (the world's prop hits). */
void adapt_coord_raise_event(adapt_coord *c, const char *name, const char *node);

/* What the graph moves the root by in one step: travel, horizontal, in the
** skeleton's root space; turn, radians about up (counter-clockwise seen from
** above, as headings grow). Blends mix their inputs' by the root joint's weights. */
typedef struct adapt_root_motion {
  adapt_vec3 travel;
  float turn;
} adapt_root_motion;

/* Evaluates one step. out: joint_count local transforms. root_motion (may be
** NULL): the root travel and turn the graph's output asks for. */
void adapt_coord_update(adapt_coord *c, const adapt_coord_frame *frame, adapt_coord_scratch *scratch, adapt_xform *out,
                        adapt_root_motion *root_motion);
adapt_coord_stats adapt_coord_last_stats(const adapt_coord *c);
/* Whether choreographer (or filter) node `node` was updated in the last step;
** false for bypassed ones and for blends. */
bool adapt_coord_node_ran(const adapt_coord *c, int node);

/* Debug view (DESIGN's joint colours): when on, each update records how much
** each choreographer node contributed to each output joint. contributions()
** copies joint_count * slot_count weights (slot order = graph->slot_node). */
void adapt_coord_track_contributions(adapt_coord *c, bool on);
bool adapt_coord_contributions(const adapt_coord *c, float *out, int cap);

/* Bytes this character's coordinator holds (state + shadows + weights). */
size_t adapt_coord_bytes(const adapt_coord *c);

#endif

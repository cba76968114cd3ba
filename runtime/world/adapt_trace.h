/*
** adapt_trace.h -- the JSON-lines trace of a running world.
**
** One line per traced frame, written with cJSON:
**   {"frame":N,"t":SECONDS,"characters":[{"name":..,"pos":[x,y,z],"heading":RAD}, ...]}
** followed by "notes": [...] when scripts noted something for this frame
** (the behavior scheduler notes node statuses: {"tick", "path", "status"}).
** With poses, each character also carries "pose": [[px,py,pz,qx,qy,qz,qw], ...],
** its local joint transforms in skeleton order (the 28-byte pose, as numbers).
** Numbers are rounded to 6 decimals, so traces are compact and, for the same
** build, script and seed, byte-identical.
*/
#ifndef ADAPT_TRACE_H
#define ADAPT_TRACE_H

#include <stdbool.h>
#include <stdio.h>

#include "world/adapt_world.h"

typedef struct adapt_trace adapt_trace;

/* Opens (truncates) path; "-" is standard output. */
adapt_trace *adapt_trace_open(const char *path, bool with_pose, adapt_error *err);
/* Also write each character's graph state: "graph": {"weights": {name: value},
** "updated": [nodes], "bypassed": [nodes]} (the animation inspector, headless). */
void adapt_trace_set_graph(adapt_trace *trace, bool with_graph);
/* Appends the world's current frame. False on a write error (err says why). */
bool adapt_trace_frame(adapt_trace *trace, const adapt_world *world, adapt_error *err);
bool adapt_trace_close(adapt_trace *trace, adapt_error *err);

/* The frame as one JSON line without the newline; caller frees with free(). */
char *adapt_trace_format(const adapt_world *world, bool with_pose);
char *adapt_trace_format_ex(const adapt_world *world, bool with_pose, bool with_graph);

#endif

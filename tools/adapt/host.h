/*
** host.h -- the `adapt` program's scene host: runs a scene script in a
** window or headless, writes frames and traces. Private to tools/adapt.
*/
#ifndef ADAPT_HOST_H
#define ADAPT_HOST_H

#include <stdbool.h>

typedef struct run_options {
  const char *script;       /* scripts/demo.lua when NULL */
  bool headless;
  bool no_render;           /* no GL context at all: steps, traces and consoles only */
  long long frames;         /* -1: not given */
  double seconds;           /* < 0: not given */
  const char *out_dir;      /* NULL: "out" */
  bool out_given;
  int every;                /* 0: only the last frame */
  int width, height;
  long long seed;           /* -1: the script's own */
  long long threads;        /* threads animating characters in every world; 0: the script's own */
  const char *trace_path;
  bool trace_pose;
  bool trace_graph;         /* each character's weights and updated/bypassed nodes */
  bool quiet;
  bool console;             /* --console: Lua from stdin (and console_port) between steps */
  int realtime;             /* 1 --realtime, -1 --no-realtime, 0: real time in a window or with a console */
  int console_port;         /* 0: stdin only */
  int inspect_port;         /* --inspect-port P: the browser inspector on 127.0.0.1:P (0: none) */
  long long lua_budget;     /* --lua-budget N: instructions per call into Lua (0: the default; < 0: none) */
  long long lua_memory_mb;  /* --lua-memory MB: the scene's Lua heap at most (0: no limit) */
  bool sandbox;             /* --sandbox: no processes, C libraries or binary chunks; writes under out_dir only */
  bool overlay;             /* --overlay: the inspector over every frame (key I toggles) */
  const char *inspect_name; /* --inspect NAME: the overlay inspects that character (implies --overlay) */
  const char *trees_prefix; /* --trees PREFIX: behavior trees to PREFIX.json/.dot at the end */
  const char *summary_path; /* --summary FILE.json: the run's outcome and the script's `summary` */
  const char *script_args[4]; /* arg[1..script_argc] for the script (adapt bml: the file, the character) */
  int script_argc;
  bool bml;                 /* adapt bml: the script is the source tree's scripts/bml.lua */
} run_options;

struct lua_State;
/* A fresh Lua state's package.path for `script`: its folder, the source
** tree's lua/, events/ and scripts/ (by module name), then the defaults; and
** adapt.core preloaded (it is built in). The benchmark runner shares it. */
void host_lua_paths(struct lua_State *L, const char *script);

/* Runs a scene; returns the process exit status (0 ok, 1 script error,
** 2 missing file or asset, 3 rendering unavailable). */
int host_run(const run_options *opt);

#endif

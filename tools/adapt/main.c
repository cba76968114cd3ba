/*
** main.c -- the `adapt` command.
*/
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench.h"

int graph_main(int argc, char **argv);
int rig_main(int argc, char **argv);
int batch_main(const char *self, int argc, char **argv);
#include "host.h"

#ifndef ADAPT_VERSION
#define ADAPT_VERSION "0"
#endif
#ifndef ADAPT_CORE_DIR
#define ADAPT_CORE_DIR "build/bindings"
#endif

static const char usage[] =
  "usage:\n"
  "  adapt run [FILE.lua] [options]   run a scene (default: scripts/demo.lua)\n"
  "  adapt graph FILE.json [--model NAME] [--order] [--derive] [--dot]\n"
  "                                   validate a pose graph, print its order, derivation or DOT\n"
  "  adapt rig MODEL.glb [--profile P.json] [--write OUT.rig.json]\n"
  "                                   what the loader infers about a rig (tags, up, forward,\n"
  "                                   scale, clips); --write saves a starting profile\n"
  "  adapt bml FILE.xml [--character NAME] [run options]\n"
  "                                   run a BML block on the default scene (headless unless a\n"
  "                                   display exists), printing its feedback\n"
  "  adapt bench NAME | --list        run a benchmark\n"
  "  adapt test FILE_spec.lua...      run scene tests (busted, with adapt, adapt.testing,\n"
  "                                   events/ and scripts/ on the paths); busted's options pass on\n"
  "  adapt --help | --version\n"
  "\n"
  "run options:\n"
  "  --headless           render offscreen (OSMesa) even when a display exists\n"
  "  --no-render          make no GL context and write no frames (traces, consoles, batch runs)\n"
  "  --frames N           stop after N steps\n"
  "  --seconds S          stop after S seconds of simulation time\n"
  "  --out DIR            folder for PNG frames (default: out)\n"
  "  --every K            also write every K-th frame (default: only the last, headless)\n"
  "  --size WxH           image or window size (default 1280x720)\n"
  "  --seed N             seed for every world the script creates\n"
  "  --threads N          threads animating characters (1..16; same results for any N)\n"
  "  --trace FILE.jsonl   write one JSON line per step ('-' for stdout)\n"
  "  --trace-pose         include every joint's 7 floats in the trace\n"
  "  --trace-graph        include each character's weights and updated/bypassed choreographers\n"
  "  --quiet              no progress or informational lines\n"
  "  --console            evaluate Lua lines from stdin in the running scene\n"
  "  --console-port P     also from editors over 127.0.0.1:P (implies --console)\n"
  "  --inspect NAME       the inspector overlay on every frame, showing that character\n"
  "  --lua-budget N       instructions each call into Lua may take (default 50000000): a\n"
  "                       runaway callback, leaf or console line fails alone, the scene goes on\n"
  "  --sandbox            the scene, its reloads and the console without os.execute, io.popen,\n"
  "                       package.loadlib, C modules or binary chunks, writing under --out only\n"
  "  --lua-memory MB      the scene's Lua heap at most: past it, the call that asked fails\n"
  "                       with \"not enough memory\" and the scene goes on\n"
  "  --inspect-port P     the live inspector in a browser at http://127.0.0.1:P/ (trees, graph\n"
  "                       weights, events, a console line; real time)\n"
  "  --realtime           keep simulation time to the wall clock (the default in a window or\n"
  "                       with a console; --no-realtime runs as fast as it can); the console's\n"
  "                       pause(), step(n) and resume() stop and step the scene\n"
  "  --overlay            draw the inspector (trees, graph, reload errors) over the frames\n"
  "  --trees PREFIX       at the end, every active behavior tree to PREFIX.json and PREFIX.dot\n"
  "  --summary FILE.json  at the end, the run's outcome (status, frames, times) and the\n"
  "                       script's global `summary` (a table, or a function returning one)\n"
  "\n"
  "batch (many seeds or scenes as independent headless runs; see README, Batch runs):\n"
  "  adapt batch SCENE.lua... --seeds 1-8 [--frames N | --seconds S] [--out DIR] [-- RUN OPTIONS]\n"
  "                       print one 'adapt run' command per (scene, seed), for GNU parallel\n"
  "  adapt batch --collect DIR   tabulate the runs' summaries (DIR/*.json)\n"
  "\n"
  "Window keys: Space pause, . single step (paused), S skeletons, N navigation, C joint\n"
  "colours by choreographer, R reload modules, I inspector, Tab next character, F re-frame,\n"
  "Esc quit.\n"
  "Mouse: left-drag orbit, right-drag pan, wheel zoom.\n";

static int bad(const char *msg, const char *arg) {
  fprintf(stderr, "adapt: %s%s%s\n%s", msg, arg ? " " : "", arg ? arg : "", usage);
  return 2;
}

static int parse_long(const char *s, long long *out) {
  char *end;
  long long v = strtoll(s, &end, 10);
  if (!*s || *end) return 0;
  *out = v;
  return 1;
}

static int cmd_run_with(int argc, char **argv, const run_options *base);
static int cmd_run(int argc, char **argv) { return cmd_run_with(argc, argv, NULL); }

/* adapt bml FILE.xml [--character NAME] [run options]: scripts/bml.lua with
** arg[1] the file and arg[2] the character. */
static int cmd_bml(int argc, char **argv) {
  run_options o;
  memset(&o, 0, sizeof o);
  o.bml = true;
  if (argc >= 1 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"))) {
    fputs("usage: adapt bml FILE.xml [--character NAME] [run options]\n"
          "  runs a BML block on the default scene's plaza (headless unless a display exists),\n"
          "  printing its feedback; the run options are adapt run's (adapt run --help)\n", stdout);
    return 0;
  }
  if (argc < 1 || argv[0][0] == '-') return bad("bml needs a BML file first", NULL);
  const char *file = argv[0], *character = "ada";
  char **rest = malloc(sizeof(char *) * (size_t)(argc + 1));
  if (!rest) return 1;
  int n = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--character") == 0) {
      if (i + 1 >= argc) { free(rest); return bad("--character needs a name", NULL); }
      character = argv[++i];
    } else if (argv[i][0] != '-') {
      free(rest);
      return bad("bml takes one BML file; extra argument", argv[i]);
    } else {
      rest[n++] = argv[i];
      if (i + 1 < argc && argv[i + 1][0] != '-') rest[n++] = argv[++i]; /* an option's value */
    }
  }
  o.script_args[0] = file;
  o.script_args[1] = character;
  o.script_argc = 2;
  int status = cmd_run_with(n, rest, &o);
  free(rest);
  return status;
}

static int cmd_run_with(int argc, char **argv, const run_options *base) {
  run_options o;
  memset(&o, 0, sizeof o);
  if (base) o = *base;
  o.frames = -1;
  o.seconds = -1;
  o.seed = -1;
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    const char *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) { fputs(usage, stdout); return 0; }
    if (strcmp(a, "--headless") == 0) o.headless = 1;
    else if (strcmp(a, "--no-render") == 0) o.headless = o.no_render = 1;
    else if (strcmp(a, "--trace-pose") == 0) o.trace_pose = 1;
    else if (strcmp(a, "--trace-graph") == 0) o.trace_graph = 1;
    else if (strcmp(a, "--quiet") == 0) o.quiet = 1;
    else if (strcmp(a, "--console") == 0) o.console = 1;
    else if (strcmp(a, "--realtime") == 0) o.realtime = 1;
    else if (strcmp(a, "--sandbox") == 0) o.sandbox = 1;
    else if (strcmp(a, "--no-realtime") == 0) o.realtime = -1;
    else if (strcmp(a, "--overlay") == 0) o.overlay = 1;
    else if (strcmp(a, "--console-port") == 0) {
      long long port;
      if (!v || !parse_long(v, &port) || port < 1 || port > 65535) return bad("--console-port needs a port 1..65535, got", v ? v : "nothing");
      o.console = 1;
      o.console_port = (int)port;
      i++;
    }
    else if (strcmp(a, "--frames") == 0) {
      if (!v || !parse_long(v, &o.frames) || o.frames < 0) return bad("--frames needs a count >= 0, got", v ? v : "nothing");
      i++;
    } else if (strcmp(a, "--seconds") == 0) {
      char *end;
      if (!v || (o.seconds = strtod(v, &end), *end) || o.seconds < 0) return bad("--seconds needs a number >= 0, got", v ? v : "nothing");
      i++;
    } else if (strcmp(a, "--every") == 0) {
      long long k;
      if (!v || !parse_long(v, &k) || k < 1 || k > 1000000000) return bad("--every needs a count >= 1, got", v ? v : "nothing");
      o.every = (int)k;
      i++;
    } else if (strcmp(a, "--threads") == 0) {
      if (!v || !parse_long(v, &o.threads) || o.threads < 1 || o.threads > 16) return bad("--threads needs an integer 1..16, got", v ? v : "nothing");
      i++;
    } else if (strcmp(a, "--seed") == 0) {
      if (!v || !parse_long(v, &o.seed) || o.seed < 0) return bad("--seed needs an integer >= 0, got", v ? v : "nothing");
      i++;
    } else if (strcmp(a, "--size") == 0) {
      if (!v || sscanf(v, "%dx%d", &o.width, &o.height) != 2 || o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        return bad("--size needs WxH between 16 and 8192, got", v ? v : "nothing");
      i++;
    } else if (strcmp(a, "--out") == 0) {
      if (!v) return bad("--out needs a folder", NULL);
      o.out_dir = v;
      o.out_given = 1;
      i++;
    } else if (strcmp(a, "--lua-budget") == 0) {
      if (!v || !parse_long(v, &o.lua_budget) || o.lua_budget < 1000) return bad("--lua-budget needs a count of instructions >= 1000, got", v ? v : "nothing");
      i++;
    } else if (strcmp(a, "--lua-memory") == 0) {
      if (!v || !parse_long(v, &o.lua_memory_mb) || o.lua_memory_mb < 1 || o.lua_memory_mb > 1 << 20) return bad("--lua-memory needs megabytes 1..1048576, got", v ? v : "nothing");
      i++;
    } else if (strcmp(a, "--inspect-port") == 0) {
      long long port;
      if (!v || !parse_long(v, &port) || port < 1 || port > 65535) return bad("--inspect-port needs a port 1..65535, got", v ? v : "nothing");
      o.inspect_port = (int)port;
      i++;
    } else if (strcmp(a, "--inspect") == 0) {
      if (!v) return bad("--inspect needs a character's name", NULL);
      o.inspect_name = v;
      o.overlay = 1;
      i++;
    } else if (strcmp(a, "--trees") == 0) {
      if (!v) return bad("--trees needs a file prefix", NULL);
      o.trees_prefix = v;
      i++;
    } else if (strcmp(a, "--summary") == 0) {
      if (!v) return bad("--summary needs a file", NULL);
      o.summary_path = v;
      i++;
    } else if (strcmp(a, "--trace") == 0) {
      if (!v) return bad("--trace needs a file", NULL);
      o.trace_path = v;
      i++;
    } else if (a[0] == '-' && a[1]) {
      return bad("unknown option", a);
    } else if (!o.script) {
      o.script = a;
    } else {
      return bad("one script at a time; extra argument", a);
    }
  }
  return host_run(&o);
}

/* adapt test FILE...: busted with the paths a scene test needs -- the
** runtime's Lua (adapt, adapt.testing), the source tree (events.*,
** scripts.*), the test's own folder, and the built core module. */
static int cmd_test(int argc, char **argv) {
  if (argc < 1 || !strcmp(argv[0], "--help") || !strcmp(argv[0], "-h")) {
    fputs("usage: adapt test FILE_spec.lua... [busted options]\n"
          "  runs busted on the files with adapt, adapt.testing, events/ and scripts/ on the Lua paths\n", argc < 1 ? stderr : stdout);
    return argc < 1 ? 2 : 0;
  }
  static char lpath[4096], cpath[1024];
  snprintf(lpath, sizeof lpath, "--lpath=%s/?.lua;%s/?/init.lua;%s/?.lua;./?.lua", ADAPT_LUA_DIR, ADAPT_LUA_DIR, ADAPT_SOURCE_DIR);
  snprintf(cpath, sizeof cpath, "--cpath=%s/?.so", ADAPT_CORE_DIR);
  char **args = calloc((size_t)argc + 5, sizeof *args);
  if (!args) return bad("out of memory", NULL);
  int n = 0;
  args[n++] = "busted";
  args[n++] = lpath;
  args[n++] = cpath;
  args[n++] = "--output=utfTerminal";
  for (int i = 0; i < argc; i++) args[n++] = argv[i];
  args[n] = NULL;
  execvp("busted", args);
  fprintf(stderr, "adapt test: cannot run busted (%s): install it (Debian: lua-busted)\n", strerror(errno));
  free(args);
  return 2;
}

int main(int argc, char **argv) {
  if (argc < 2) { fputs(usage, stderr); return 2; }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) { fputs(usage, stdout); return 0; }
  if (strcmp(argv[1], "--version") == 0) { printf("adapt %s\n", ADAPT_VERSION); return 0; }
  if (strcmp(argv[1], "run") == 0) return cmd_run(argc - 2, argv + 2);
  if (strcmp(argv[1], "bench") == 0) return bench_main(argc - 2, argv + 2);
  if (strcmp(argv[1], "bml") == 0) return cmd_bml(argc - 2, argv + 2);
  if (strcmp(argv[1], "graph") == 0) return graph_main(argc - 2, argv + 2);
  if (strcmp(argv[1], "rig") == 0) return rig_main(argc - 2, argv + 2);
  if (strcmp(argv[1], "batch") == 0) return batch_main(argv[0], argc - 2, argv + 2);
  if (strcmp(argv[1], "test") == 0) return cmd_test(argc - 2, argv + 2);
  if (strstr(argv[1], ".lua")) return cmd_run(argc - 1, argv + 1); /* adapt FILE.lua */
  return bad("unknown command", argv[1]);
}

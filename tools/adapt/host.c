/*
** host.c -- see host.h.
**
** The host installs itself as the Lua binding's after-step hook, so every
** step a script takes (world:run, world:step) is traced and, in a window,
** drawn; headless, every K-th and the last frame are written as PNG. When the
** script returns, the host keeps the most recent world running: headless for
** the frame budget (when the script took no steps itself), in a window until
** it is closed.
*/
#include "host.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <lauxlib.h>
#include <lualib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "render/adapt_image.h"
#include "adapt_lua.h"
#include "lua_json.h"
#include "render/adapt_offscreen.h"
#include "render/adapt_render.h"
#include "world/adapt_trace.h"
#include "console.h"
#include "inspector.h"
#include "render/adapt_window.h"

#ifndef ADAPT_LUA_DIR
#define ADAPT_LUA_DIR "lua"
#endif
#ifndef ADAPT_SOURCE_DIR
#define ADAPT_SOURCE_DIR "."
#endif

#define DEFAULT_HEADLESS_FRAMES 300

typedef struct orbit {
  adapt_vec3 target;
  float yaw, pitch, distance;
} orbit;

typedef struct host {
  const run_options *opt;
  adapt_lua_host lua;
  adapt_window *window;
  adapt_offscreen *offscreen;
  adapt_renderer *renderer;
  adapt_trace *trace;
  int width, height;
  long long budget;         /* frames, -1 unlimited */
  long long frames;         /* steps seen */
  long long last_written;   /* frame of the last PNG, -1 none */
  char stem[128];           /* script name without folder and .lua */
  bool paused, single_step, manual_camera, skeletons_key, navigation_key, failed;
  long long steps_allowed;     /* step(n) at the console while paused: steps left to take */
  bool realtime;               /* simulation time kept to the wall clock (windows; --realtime; consoles) */
  bool reload_requested;       /* key R: reload every watched module between steps */
  console *console;            /* --console, or NULL */
  inspector *inspector;        /* --inspect-port, or NULL */
  size_t memory_limit, memory_used; /* --lua-memory: the Lua heap's ceiling (0: none) and use */
  bool inspector_warned;
  lua_State *L;                /* the scene's state, for the inspector */
  bool overlay;                /* the inspector overlay is on */
  int selected;                /* the inspected character, 1-based */
  orbit cam;
  double wall_start, sim_start;
  double run_start;            /* wall clock at the start, for --summary */
  uint8_t *pixels;
  bool progress;
  char error[1024];            /* the first Lua error, for --summary */
} host;

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static adapt_camera orbit_camera(const orbit *o) {
  adapt_camera c;
  c.target = o->target;
  float cp = cosf(o->pitch);
  c.eye = adapt_v3_add(o->target, adapt_v3(o->distance * cp * sinf(o->yaw), o->distance * sinf(o->pitch), o->distance * cp * cosf(o->yaw)));
  c.fovy = 50.0f * ADAPT_PI / 180.0f;
  return c;
}

static orbit orbit_from(const adapt_camera *c) {
  orbit o;
  adapt_vec3 d = adapt_v3_sub(c->eye, c->target);
  o.target = c->target;
  o.distance = adapt_v3_length(d);
  if (o.distance < 0.1f) o.distance = 0.1f;
  o.pitch = asinf(d.y / o.distance);
  o.yaw = atan2f(d.x, d.z);
  return o;
}

static adapt_camera current_camera(host *h, adapt_lua_world *w) {
  if (h->manual_camera) return orbit_camera(&h->cam);
  if (w->has_camera) return w->camera;
  return adapt_camera_frame_world(w->world);
}

static void draw(host *h, adapt_lua_world *w) {
  adapt_camera cam = current_camera(h, w);
  adapt_render_options o = {0};
  o.skeletons = w->skeletons != h->skeletons_key;
  o.contributions = adapt_world_tracking_contributions(w->world);
  o.navigation = w->navigation != h->navigation_key;
  if (h->overlay && h->L) { /* the inspector: adapt.inspect.text(world, selected) */
    lua_State *L = h->L;
    int top = lua_gettop(L);
    lua_getglobal(L, "require");
    lua_pushstring(L, "adapt.inspect");
    if (lua_pcall(L, 1, 1, 0) == LUA_OK) {
      lua_getfield(L, -1, "text");
      if (adapt_lua_push_current_world(L)) {
        if (h->opt->inspect_name && h->selected == 1) lua_pushstring(L, h->opt->inspect_name); /* until Tab moves on */
        else lua_pushinteger(L, h->selected);
        if (lua_pcall(L, 2, 1, 0) == LUA_OK && lua_isstring(L, -1))
          adapt_renderer_text(h->renderer, 12, 12, 1.5f, lua_tostring(L, -1), adapt_v3(0.08f, 0.08f, 0.1f));
        else if (lua_isstring(L, -1))
          adapt_renderer_text(h->renderer, 12, 12, 1.5f, lua_tostring(L, -1), adapt_v3(0.7f, 0.1f, 0.1f));
      }
    }
    lua_settop(L, top);
  }
  adapt_renderer_draw(h->renderer, w->world, &cam, h->width, h->height, &o);
}

static bool ensure_dir(const char *dir) {
  char tmp[1024];
  snprintf(tmp, sizeof tmp, "%s", dir);
  for (char *p = tmp + 1; *p; p++)
    if (*p == '/') { *p = '\0'; mkdir(tmp, 0777); *p = '/'; }
  return mkdir(tmp, 0777) == 0 || errno == EEXIST;
}

static bool write_frame(host *h, adapt_lua_world *w) {
  if (!h->renderer) return true; /* --no-render */
  const char *dir = h->opt->out_dir ? h->opt->out_dir : "out";
  if (!ensure_dir(dir)) { fprintf(stderr, "adapt: cannot create %s: %s\n", dir, strerror(errno)); h->failed = true; return false; }
  if (h->offscreen) { adapt_offscreen_make_current(h->offscreen); draw(h, w); }
  /* in a window the frame just drawn is still in the back buffer */
  adapt_renderer_read_pixels(h->renderer, h->width, h->height, h->pixels);
  char path[1200];
  snprintf(path, sizeof path, "%s/%s_%06lld.png", dir, h->stem, (long long)adapt_world_frame(w->world));
  adapt_error err;
  if (!adapt_image_write_png(path, h->pixels, h->width, h->height, &err)) {
    fprintf(stderr, "adapt: %s\n", err.message);
    h->failed = true;
    return false;
  }
  if (h->progress) fprintf(stderr, "\r\033[K");
  printf("adapt: wrote %s\n", path); /* the run's result, even with --quiet */
  fflush(stdout);
  h->last_written = adapt_world_frame(w->world);
  return true;
}

/* Keys 1..9: adapt.command("1".."9"), which fires the triggers given
** command = that name (a scene's own interruptions, started by hand). */
static void key_command(lua_State *L, int digit) {
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "loaded");
  lua_getfield(L, -1, "adapt");
  if (lua_istable(L, -1)) {
    lua_getfield(L, -1, "command");
    char name[2] = {(char)('0' + digit), 0};
    lua_pushstring(L, name);
    if (lua_isfunction(L, -2) && lua_pcall(L, 1, 1, 0) == LUA_OK) fprintf(stderr, "adapt: key %d: %d trigger%s fired\n", digit, (int)lua_tointeger(L, -1), lua_tointeger(L, -1) == 1 ? "" : "s");
    else if (lua_isstring(L, -1)) fprintf(stderr, "adapt: key %d: %s\n", digit, lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  lua_pop(L, 3);
}

static void handle_input(host *h, adapt_lua_world *w, bool *quit) {
  adapt_window_input in;
  adapt_window_poll(h->window, &in);
  for (int i = 0; i < in.key_count; i++) {
    switch (in.keys[i]) {
      case ADAPT_KEY_ESCAPE: *quit = true; break;
      case ADAPT_KEY_SPACE: h->paused = !h->paused; h->wall_start = now_seconds(); h->sim_start = adapt_world_time(w->world); break;

      case ADAPT_KEY_PERIOD: if (h->paused) h->single_step = true; break;
      case ADAPT_KEY_S: h->skeletons_key = !h->skeletons_key; break;
      case ADAPT_KEY_N: h->navigation_key = !h->navigation_key; break;
      case ADAPT_KEY_F: h->manual_camera = false; break;
      case ADAPT_KEY_R: h->reload_requested = true; break;
      case ADAPT_KEY_I: h->overlay = !h->overlay; break;
      case ADAPT_KEY_TAB: h->selected++; break;
      case ADAPT_KEY_C: adapt_world_track_contributions(w->world, !adapt_world_tracking_contributions(w->world)); break;
      case ADAPT_KEY_1: case ADAPT_KEY_2: case ADAPT_KEY_3: case ADAPT_KEY_4: case ADAPT_KEY_5:
      case ADAPT_KEY_6: case ADAPT_KEY_7: case ADAPT_KEY_8: case ADAPT_KEY_9:
        if (h->L) key_command(h->L, 1 + (int)(in.keys[i] - ADAPT_KEY_1));
        break;
      default: break;
    }
  }
  if (in.orbit_dx || in.orbit_dy || in.pan_dx || in.pan_dy || in.zoom) {
    if (!h->manual_camera) { adapt_camera c = current_camera(h, w); h->cam = orbit_from(&c); h->manual_camera = true; }
    h->cam.yaw -= in.orbit_dx * 0.008f;
    h->cam.pitch += in.orbit_dy * 0.008f;
    if (h->cam.pitch > 1.5f) h->cam.pitch = 1.5f;
    if (h->cam.pitch < -0.2f) h->cam.pitch = -0.2f;
    h->cam.distance *= powf(0.9f, in.zoom);
    if (h->cam.distance < 0.5f) h->cam.distance = 0.5f;
    adapt_camera c = orbit_camera(&h->cam);
    adapt_vec3 fwd = adapt_v3_normalize(adapt_v3_sub(c.target, c.eye));
    adapt_vec3 right = adapt_v3_normalize(adapt_v3_cross(fwd, adapt_v3(0, 1, 0)));
    adapt_vec3 up = adapt_v3_cross(right, fwd);
    float k = h->cam.distance * 0.0015f;
    h->cam.target = adapt_v3_add(h->cam.target, adapt_v3_add(adapt_v3_scale(right, -in.pan_dx * k), adapt_v3_scale(up, in.pan_dy * k)));
  }
  if (adapt_window_should_close(h->window)) *quit = true;
}

/* The after-step hook. */
/* Key R: every module the scene loaded from a file, reloaded (adapt.reload). */
static void reload_all(lua_State *L) {
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "loaded");
  lua_getfield(L, -1, "adapt.reload");
  if (lua_istable(L, -1)) {
    lua_getfield(L, -1, "all");
    if (lua_isfunction(L, -1) && lua_pcall(L, 0, 1, 0) == LUA_OK)
      fprintf(stderr, "adapt: reloaded %d module%s\n", (int)lua_tointeger(L, -1), lua_tointeger(L, -1) == 1 ? "" : "s");
    else if (lua_isstring(L, -1))
      fprintf(stderr, "adapt: reload: %s\n", lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  lua_pop(L, 3);
}

/* The browser inspector between steps: the scene's state for GET /state
** (10 times a second of simulation), and the lines POST /eval sent. */
static void serve_inspector(host *h, lua_State *L) {
  if (!h->inspector || !adapt_lua_push_current_world(L)) return;
  int world = lua_gettop(L);
  if (h->frames % 6 == 0 || h->frames <= 1) {
    /* the function that makes the JSON, compiled once and kept in the registry */
    if (lua_getfield(L, LUA_REGISTRYINDEX, "adapt.inspector_state") != LUA_TFUNCTION) {
      lua_pop(L, 1);
      if (luaL_dostring(L, "local inspect, core = require 'adapt.inspect', require 'adapt.core'\n"
                           "return function(w) return core.json(inspect.state(w)) end") == LUA_OK) {
        lua_pushvalue(L, -1);
        lua_setfield(L, LUA_REGISTRYINDEX, "adapt.inspector_state");
      }
    }
    if (lua_isfunction(L, -1)) {
      lua_pushvalue(L, world);
      if (lua_pcall(L, 1, 1, 0) == LUA_OK) {
        size_t n;
        const char *json = lua_tolstring(L, -1, &n);
        if (json) inspector_publish(h->inspector, json, n);
      } else if (!h->inspector_warned) {
        fprintf(stderr, "adapt: inspector: %s\n", lua_tostring(L, -1));
        h->inspector_warned = true;
      }
    }
    lua_settop(L, world);
  }
  char *line;
  while ((line = inspector_take_line(h->inspector))) {
    char *answer = console_evaluate(L, world, line);
    inspector_answer(h->inspector, answer ? answer : "error: out of memory\n");
    free(answer);
    free(line);
  }
  lua_settop(L, world - 1);
}

/* ---- --sandbox ----------------------------------------------------------------
** No os.execute, io.popen, package.loadlib or C modules from files; load,
** loadfile and dofile read text only (no binary chunks); io.open, os.remove
** and os.rename write only under the --out folder. */

static char sandbox_root[4096]; /* the --out folder, resolved */

/* Whether path names something inside the --out folder (its folder resolved). */
static bool sandbox_inside(const char *path) {
  char dir[4096], real[4096];
  snprintf(dir, sizeof dir, "%s", path);
  char *slash = strrchr(dir, '/');
  if (slash) { if (slash == dir) slash[1] = '\0'; else *slash = '\0'; } else snprintf(dir, sizeof dir, ".");
  if (!realpath(dir, real)) return false;
  size_t n = strlen(sandbox_root);
  return strncmp(real, sandbox_root, n) == 0 && (real[n] == '\0' || real[n] == '/');
}

static int sandbox_refuse(lua_State *L, const char *what, const char *path) {
  luaL_pushfail(L);
  lua_pushfstring(L, "sandbox: %s '%s' is outside %s (adapt run --sandbox writes under --out only)", what, path, sandbox_root);
  return 2;
}

static int l_sandbox_open(lua_State *L) { /* io.open(path, mode) */
  const char *path = luaL_checkstring(L, 1), *mode = luaL_optstring(L, 2, "r");
  if (strpbrk(mode, "wa+") && !sandbox_inside(path)) return sandbox_refuse(L, "writing", path);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

static int l_sandbox_remove(lua_State *L) { /* os.remove and os.rename: both paths inside */
  int n = lua_gettop(L);
  for (int i = 1; i <= n && i <= 2; i++)
    if (!sandbox_inside(luaL_checkstring(L, i))) return sandbox_refuse(L, "changing", lua_tostring(L, i));
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

static int l_sandbox_text_only(lua_State *L) { /* load/loadfile/dofile with mode "t" */
  int n = lua_gettop(L), mode_arg = (int)lua_tointeger(L, lua_upvalueindex(2));
  if (mode_arg > 0) {
    while (lua_gettop(L) < mode_arg) lua_pushnil(L);
    lua_pushliteral(L, "t");
    lua_replace(L, mode_arg);
    n = lua_gettop(L);
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

static void wrap(lua_State *L, const char *lib, const char *name, lua_CFunction f, int mode_arg) {
  if (lib) lua_getglobal(L, lib); else lua_pushglobaltable(L);
  lua_getfield(L, -1, name);
  if (mode_arg >= 0) { lua_pushinteger(L, mode_arg); lua_pushcclosure(L, f, 2); } else lua_pushcclosure(L, f, 1);
  lua_setfield(L, -2, name);
  lua_pop(L, 1);
}

static bool sandbox(lua_State *L, const char *out_dir) {
  if (!ensure_dir(out_dir) || !realpath(out_dir, sandbox_root)) { fprintf(stderr, "adapt: --sandbox: cannot use %s: %s\n", out_dir, strerror(errno)); return false; }
  static const char *const gone[][2] = {{"os", "execute"}, {"io", "popen"}, {"package", "loadlib"}, {"os", "exit"}};
  for (size_t i = 0; i < sizeof gone / sizeof gone[0]; i++) {
    lua_getglobal(L, gone[i][0]);
    lua_pushnil(L);
    lua_setfield(L, -2, gone[i][1]);
    lua_pop(L, 1);
  }
  /* C modules from files: only the preloaded ones (adapt.core is built in) */
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "searchers");
  lua_pushnil(L); lua_rawseti(L, -2, 4);
  lua_pushnil(L); lua_rawseti(L, -2, 3);
  lua_pop(L, 2);
  wrap(L, "io", "open", l_sandbox_open, -1);
  wrap(L, "os", "remove", l_sandbox_remove, -1);
  wrap(L, "os", "rename", l_sandbox_remove, -1);
  wrap(L, NULL, "load", l_sandbox_text_only, 3);
  wrap(L, NULL, "loadfile", l_sandbox_text_only, 2);
  /* dofile through the text-only loadfile */
  return luaL_dostring(L, "local loadfile = loadfile\n"
                          "dofile = function(f) local chunk = assert(loadfile(f)); return chunk() end") == LUA_OK;
}

/* The Lua heap with a ceiling (--lua-memory): an allocation past it fails,
** which Lua raises as "not enough memory" in the call that asked. */
static void *limited_alloc(void *ud, void *ptr, size_t osize, size_t nsize) {
  host *h = ud;
  size_t old = ptr ? osize : 0;
  if (nsize == 0) { free(ptr); h->memory_used -= old; return NULL; }
  if (nsize > old && h->memory_used + (nsize - old) > h->memory_limit) return NULL;
  void *p = realloc(ptr, nsize);
  if (p) h->memory_used = h->memory_used - old + nsize;
  return p;
}

static void poll_console(host *h, lua_State *L) {
  if (h->console && adapt_lua_push_current_world(L)) {
    console_poll(h->console, L, -1);
    lua_pop(L, 1);
  }
  serve_inspector(h, L);
}

/* Console controls: pause(), resume(), step(n = 1) (while paused: n more
** steps, then paused again). The host is the upvalue. */
static int l_host_pause(lua_State *L) {
  host *h = lua_touserdata(L, lua_upvalueindex(1));
  h->paused = true;
  h->steps_allowed = 0;
  lua_pushliteral(L, "paused");
  return 1;
}
static int l_host_resume(lua_State *L) {
  host *h = lua_touserdata(L, lua_upvalueindex(1));
  h->paused = false;
  h->wall_start = now_seconds(); /* real time from here */
  h->sim_start = -1;
  lua_pushliteral(L, "running");
  return 1;
}
static int l_host_step(lua_State *L) {
  host *h = lua_touserdata(L, lua_upvalueindex(1));
  lua_Integer n = luaL_optinteger(L, 1, 1);
  luaL_argcheck(L, n >= 1, 1, "step: a number of steps >= 1");
  h->paused = true;
  h->steps_allowed += n;
  lua_pushfstring(L, "stepping %I", (LUA_INTEGER)n);
  return 1;
}

static void register_controls(host *h, lua_State *L) {
  static const struct { const char *name; lua_CFunction f; } fns[] = {{"pause", l_host_pause}, {"resume", l_host_resume}, {"step", l_host_step}};
  for (size_t i = 0; i < sizeof fns / sizeof fns[0]; i++) {
    lua_pushlightuserdata(L, h);
    lua_pushcclosure(L, fns[i].f, 1);
    lua_setglobal(L, fns[i].name);
  }
}

/* Keeps simulation time from running ahead of the wall clock. */
static void keep_real_time(host *h, adapt_lua_world *w) {
  double now = adapt_world_time(w->world);
  if (h->sim_start < 0) h->sim_start = now;
  double ahead = (now - h->sim_start) - (now_seconds() - h->wall_start);
  if (ahead > 0 && ahead < 1.0) usleep((useconds_t)(ahead * 1e6));
}

/* While paused (headless: by the console): listen, and let step(n) through. */
static void wait_while_paused(host *h, lua_State *L) {
  while (h->paused && h->steps_allowed == 0 && (h->console || h->inspector)) {
    poll_console(h, L);
    if (!h->inspector && !console_alive(h->console)) { /* nobody left to say resume() */
      fprintf(stderr, "adapt: the console closed while paused; the scene goes on\n");
      h->paused = false;
      break;
    }
    usleep(16000);
  }
  if (h->steps_allowed > 0) h->steps_allowed--;
}

static bool after_step(void *ud, lua_State *L, adapt_lua_world *w) {
  host *h = ud;
  h->frames++;
  if (h->reload_requested) { h->reload_requested = false; reload_all(L); }
  poll_console(h, L);
  if (!w->world) { /* world:close() typed at the console: nothing left to trace or draw */
    fprintf(stderr, "adapt: the world was closed from the console; the run stops\n");
    return false;
  }
  if (h->trace) {
    adapt_error err;
    if (!adapt_trace_frame(h->trace, w->world, &err)) { fprintf(stderr, "adapt: %s\n", err.message); h->failed = true; return false; }
  }
  if (h->window) {
    bool quit = false;
    handle_input(h, w, &quit);
    int fw, fh;
    adapt_window_framebuffer_size(h->window, &fw, &fh);
    if (fw > 0 && fh > 0 && (fw != h->width || fh != h->height)) {
      uint8_t *np = realloc(h->pixels, (size_t)fw * fh * 4);
      if (np) { h->pixels = np; h->width = fw; h->height = fh; }
    }
    draw(h, w);
    if (h->opt->every > 0 && h->frames % h->opt->every == 0) write_frame(h, w);
    adapt_window_swap(h->window);
    /* paused: keep drawing and listening until resumed, stepped or closed */
    while (h->paused && !h->single_step && h->steps_allowed == 0 && !quit) {
      handle_input(h, w, &quit);
      poll_console(h, L);
      draw(h, w);
      adapt_window_swap(h->window);
      usleep(16000);
    }
    if (h->steps_allowed > 0) h->steps_allowed--;
    h->single_step = false;
    if (quit) return false;
    if (h->realtime) keep_real_time(h, w);
  } else {
    wait_while_paused(h, L);
    if (h->realtime) keep_real_time(h, w);
    if (h->opt->every > 0 && h->frames % h->opt->every == 0 && !write_frame(h, w)) return false;
    if (h->progress && (h->frames % 10 == 0)) {
      if (h->budget > 0) fprintf(stderr, "\r\033[Kframe %lld/%lld (%d%%)", h->frames, h->budget, (int)(100 * h->frames / h->budget));
      else fprintf(stderr, "\r\033[Kframe %lld  t=%.2fs", h->frames, adapt_world_time(w->world));
    }
  }
  if (h->budget >= 0 && h->frames >= h->budget) return false;
  return true;
}

/* Steps the current world until the host stops it (protected: on_step
** callbacks may raise). Upvalue-free C function run under adapt_lua_pcall. */
static int keep_running(lua_State *L) {
  host *h = lua_touserdata(L, 1);
  adapt_lua_world *w = adapt_lua_push_current_world(L);
  if (!w) return 0;
  while (!h->lua.stopped && adapt_lua_world_step(L, -1)) {}
  return 0;
}

void host_lua_paths(lua_State *L, const char *script) {
  /* package.path: the script's folder, the source tree's lua/, events/ and
     scripts/ (by module name: require "events.conversation"), then defaults */
  char dir[1024];
  snprintf(dir, sizeof dir, "%s", script);
  char *slash = strrchr(dir, '/');
  if (slash) *slash = '\0'; else snprintf(dir, sizeof dir, ".");
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "path");
  lua_pushfstring(L, "%s/?.lua;%s/?.lua;%s/?/init.lua;%s/?.lua;./?.lua;%s", dir, ADAPT_LUA_DIR, ADAPT_LUA_DIR,
                  ADAPT_SOURCE_DIR, lua_tostring(L, -1));
  lua_setfield(L, -3, "path");
  lua_pop(L, 2);
  /* adapt.core is built in */
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, luaopen_adapt_core);
  lua_setfield(L, -2, "adapt.core");
  lua_pop(L, 1);
}

static int report_lua_error(host *h, lua_State *L) {
  const char *msg = lua_tostring(L, -1);
  fprintf(stderr, "adapt: %s\n", msg ? msg : "(error without a message)");
  if (!h->error[0]) snprintf(h->error, sizeof h->error, "%s", msg ? msg : "(error without a message)");
  lua_getfield(L, LUA_REGISTRYINDEX, ADAPT_LUA_ASSET_ERROR_KEY);
  int asset = lua_toboolean(L, -1);
  lua_pop(L, 2);
  return asset ? 2 : 1;
}

/* --summary FILE.json: one object for the run, whatever its outcome: scene,
** seed, status ("ok" or "error"), exit, error, frames, seconds (simulation),
** wall_seconds, characters, and `result`: the script's global `summary` (a
** table, or a function returning one), so a batch can tabulate what a scene
** measures; a summary that cannot be JSON (a function in it, a cycle) is
** named in summary_error. False (with a message) when the file cannot be
** written. */
static bool write_summary(host *h, lua_State *L, const char *script, int status) {
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "scene", script);
  if (h->opt->seed >= 0) cJSON_AddNumberToObject(o, "seed", (double)h->opt->seed);
  else cJSON_AddNullToObject(o, "seed");
  cJSON_AddStringToObject(o, "status", status == 0 ? "ok" : "error");
  cJSON_AddNumberToObject(o, "exit", status);
  if (status != 0) cJSON_AddStringToObject(o, "error", h->error[0] ? h->error : "the run failed (see its messages)");
  adapt_lua_world *w = L ? adapt_lua_push_current_world(L) : NULL;
  if (w) {
    cJSON_AddNumberToObject(o, "frames", (double)adapt_world_frame(w->world));
    cJSON_AddNumberToObject(o, "seconds", adapt_world_time(w->world));
    cJSON_AddNumberToObject(o, "characters", adapt_world_characters(w->world, NULL, 0));
    lua_pop(L, 1);
  }
  cJSON_AddNumberToObject(o, "wall_seconds", now_seconds() - h->run_start);
  if (L) {
    lua_getglobal(L, "summary");
    if (lua_isfunction(L, -1) && lua_pcall(L, 0, 1, 0) != LUA_OK) {
      cJSON_AddStringToObject(o, "summary_error", lua_tostring(L, -1) ? lua_tostring(L, -1) : "?");
      lua_pop(L, 1);
      lua_pushnil(L);
    }
    if (!lua_isnil(L, -1)) { /* the bindings' converter: the same JSON as core.json */
      char why[256];
      cJSON *r = adapt_lua_to_json(L, -1, why, sizeof why);
      if (r) cJSON_AddItemToObject(o, "result", r);
      else cJSON_AddStringToObject(o, "summary_error", why);
    }
    lua_pop(L, 1);
  }
  char *text = cJSON_Print(o);
  cJSON_Delete(o);
  FILE *f = text ? fopen(h->opt->summary_path, "w") : NULL;
  bool ok = f && fputs(text, f) >= 0 && fputc('\n', f) != EOF;
  if (f && fclose(f) != 0) ok = false;
  if (!ok) fprintf(stderr, "adapt: cannot write the summary %s: %s\n", h->opt->summary_path, strerror(errno));
  free(text);
  return ok;
}

int host_run(const run_options *opt) {
  const char *script = opt->bml ? ADAPT_SOURCE_DIR "/scripts/bml.lua" : opt->script ? opt->script : ADAPT_SOURCE_DIR "/scripts/demo.lua";
  if (access(script, R_OK) != 0) {
    fprintf(stderr, "adapt: cannot read script %s: %s\n", script, strerror(errno));
    return 2;
  }
  host h;
  memset(&h, 0, sizeof h);
  h.opt = opt;
  h.run_start = now_seconds();
  h.last_written = -1;
  h.width = opt->width > 0 ? opt->width : 1280;
  h.height = opt->height > 0 ? opt->height : 720;
  const char *base = strrchr(script, '/');
  snprintf(h.stem, sizeof h.stem, "%s", base ? base + 1 : script);
  char *dot = strrchr(h.stem, '.');
  if (dot && strcmp(dot, ".lua") == 0) *dot = '\0';
  h.budget = -1;
  if (opt->frames >= 0) h.budget = opt->frames;
  else if (opt->seconds >= 0) h.budget = (long long)llround(opt->seconds * 60.0); /* refined below from the world's dt */

  adapt_error err;
  bool headless = opt->headless;
  if (!headless) {
    h.window = adapt_window_make(h.width, h.height, "ADAPT", true, &err);
    if (!h.window) {
      fprintf(stderr, "adapt: %s; running headless\n", err.message);
      headless = true;
    }
  }
  if (opt->no_render) {
    /* nothing to draw with: no window, no OSMesa context, no frames */
  } else if (headless) {
    h.offscreen = adapt_offscreen_make(h.width, h.height, &err);
    if (!h.offscreen) { fprintf(stderr, "adapt: %s\n", err.message); return 3; }
  } else {
    adapt_window_framebuffer_size(h.window, &h.width, &h.height);
  }
  if (!opt->no_render) h.renderer = adapt_renderer_make(h.window ? adapt_window_getproc() : adapt_offscreen_getproc(), &err);
  if (!opt->no_render && !h.renderer) {
    fprintf(stderr, "adapt: %s\n", err.message);
    adapt_window_destroy(h.window);
    adapt_offscreen_destroy(h.offscreen);
    return 3;
  }
  h.pixels = malloc((size_t)h.width * h.height * 4);
  /* every output path's folder, as --out makes its own: the trace, the summary, the trees */
  const char *outputs[3] = {opt->trace_path, opt->summary_path, opt->trees_prefix};
  for (int k = 0; k < 3; k++) {
    if (!outputs[k] || strcmp(outputs[k], "-") == 0 || !strrchr(outputs[k], '/')) continue;
    char dir[1024];
    snprintf(dir, sizeof dir, "%s", outputs[k]);
    *strrchr(dir, '/') = '\0';
    if (dir[0] && !ensure_dir(dir)) fprintf(stderr, "adapt: cannot create %s: %s\n", dir, strerror(errno));
  }
  if (opt->trace_path && !(h.trace = adapt_trace_open(opt->trace_path, opt->trace_pose, &err))) {
    fprintf(stderr, "adapt: %s\n", err.message);
    adapt_renderer_destroy(h.renderer);
    adapt_window_destroy(h.window);
    adapt_offscreen_destroy(h.offscreen);
    free(h.pixels);
    return 2;
  }  if (h.trace) adapt_trace_set_graph(h.trace, opt->trace_graph);

  h.progress = headless && !opt->quiet && isatty(2) && !opt->console;
  h.wall_start = now_seconds();
  h.sim_start = -1;
  /* real time: always in a window; headless with a console (someone types
     into it) unless --no-realtime; or when asked */
  h.realtime = opt->realtime > 0 || (opt->realtime == 0 && (h.window != NULL || opt->console || opt->inspect_port));
  if (!opt->quiet)
    fprintf(stderr, "adapt: %s %s (%s, %dx%d)\n", opt->no_render ? "no-render" : headless ? "headless" : "window", script,
            h.renderer ? adapt_renderer_name(h.renderer) : "no renderer", h.width, h.height);

  if (opt->console && !(h.console = console_open(opt->console_port, opt->quiet))) return 2;
  if (opt->inspect_port && !(h.inspector = inspector_open(opt->inspect_port, ADAPT_SOURCE_DIR "/tools/adapt/inspector/index.html", opt->quiet)))
    return 2;
  h.memory_limit = opt->lua_memory_mb > 0 ? (size_t)opt->lua_memory_mb << 20 : 0;
  lua_State *L = h.memory_limit ? lua_newstate(limited_alloc, &h) : luaL_newstate();
  if (!L) { fprintf(stderr, "adapt: cannot make a Lua state\n"); return 2; }
  if (h.memory_limit) lua_setwarnf(L, NULL, NULL);
  h.L = L;
  h.overlay = opt->overlay;
  h.selected = 1;
  luaL_openlibs(L);
  host_lua_paths(L, script);
  h.lua.after_step = after_step;
  h.lua.ud = &h;
  h.lua.seed_override = opt->seed;
  h.lua.threads_override = (int)opt->threads;
  adapt_lua_set_host(L, &h.lua);
  register_controls(&h, L);
  if (opt->sandbox && !sandbox(L, opt->out_dir ? opt->out_dir : "out")) { lua_close(L); return 2; }
  if (opt->lua_budget) adapt_lua_set_budget(L, opt->lua_budget < 0 ? 0 : opt->lua_budget);
  /* arg table, as lua.c makes it */
  lua_createtable(L, opt->script_argc, 1);
  lua_pushstring(L, script);
  lua_rawseti(L, -2, 0);
  for (int i = 0; i < opt->script_argc; i++) { lua_pushstring(L, opt->script_args[i]); lua_rawseti(L, -2, i + 1); }
  lua_setglobal(L, "arg");

  int status = 0;
  if (luaL_loadfile(L, script) != LUA_OK) {
    status = report_lua_error(&h, L);
  } else if (adapt_lua_pcall(L, 0, 0) != LUA_OK) {
    status = report_lua_error(&h, L);
  } else if (!h.lua.stopped && !h.failed) {
    adapt_lua_world *w = adapt_lua_push_current_world(L);
    if (w) {
      lua_pop(L, 1);
      if (opt->seconds >= 0 && opt->frames < 0) h.budget = (long long)llround(opt->seconds / adapt_world_dt(w->world));
      bool more = h.window || h.frames == 0;
      if (more && !h.window && h.budget < 0) h.budget = DEFAULT_HEADLESS_FRAMES;
      if (more) {
        lua_pushcfunction(L, keep_running);
        lua_pushlightuserdata(L, &h);
        if (adapt_lua_pcall(L, 1, 0) != LUA_OK) status = report_lua_error(&h, L);
      }
    }
  }
  if (h.progress) fprintf(stderr, "\r\033[K");
  /* the last frame, headless (or in a window when --out was given) */
  if (status == 0 && !h.failed) {
    adapt_lua_world *w = adapt_lua_push_current_world(L);
    if (w) {
      if (h.renderer && (headless || opt->out_given) && h.last_written != adapt_world_frame(w->world)) {
        if (h.window) draw(&h, w);
        write_frame(&h, w);
      }
      lua_pop(L, 1);
    } else if (!opt->quiet) {
      fprintf(stderr, "adapt: the script created no world; nothing to show\n");
    }
  }
  if (opt->trees_prefix && status == 0) { /* the behavior trees as they stand */
    lua_getglobal(L, "require");
    lua_pushstring(L, "adapt.behavior");
    if (lua_pcall(L, 1, 1, 0) == LUA_OK && lua_istable(L, -1)) {
      lua_getfield(L, -1, "export_trees");
      lua_pushstring(L, opt->trees_prefix);
      if (lua_pcall(L, 1, 1, 0) == LUA_OK) {
        if (!opt->quiet) fprintf(stderr, "adapt: wrote %s.json and %s.dot (%d trees)\n", opt->trees_prefix, opt->trees_prefix, (int)lua_tointeger(L, -1));
      } else {
        fprintf(stderr, "adapt: --trees: %s\n", lua_tostring(L, -1));
        status = 2;
      }
      lua_pop(L, 1);
    } else {
      fprintf(stderr, "adapt: --trees: %s\n", lua_tostring(L, -1));
    }
    lua_pop(L, 1);
  }
  if (status == 0 && h.failed) status = 1;
  if (opt->summary_path && !write_summary(&h, L, script, status) && status == 0) status = 2;
  lua_close(L);
  console_close(h.console);
  if (h.trace && !adapt_trace_close(h.trace, &err)) { fprintf(stderr, "adapt: %s\n", err.message); h.failed = true; }
  adapt_renderer_destroy(h.renderer); /* while its context is still current */
  adapt_window_destroy(h.window);
  adapt_offscreen_destroy(h.offscreen);
  free(h.pixels);
  if (status == 0 && h.failed) status = 1;
  return status;
}

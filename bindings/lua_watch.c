/*
** lua_watch.c -- what hot reload needs from the system: file stamps, a
** folder watcher (inotify, with polling as the caller's fallback) and a
** monotonic wall clock (for reporting, never for simulation).
*/
#include <errno.h>
#include <string.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "lua_api.h"

/* core.file_stamp(path) -> a string that changes when the file does
   (modification time in ns and size), or nil and why not: "missing" (it was
   deleted or moved away) or "not a regular file" (a FIFO or a folder, which
   reading would block on or fail) */
int l_watch_file_stamp(lua_State *L) {
  struct stat st;
  if (stat(luaL_checkstring(L, 1), &st) != 0) { lua_pushnil(L); lua_pushstring(L, "missing"); return 2; }
  if (!S_ISREG(st.st_mode)) { lua_pushnil(L); lua_pushstring(L, "not a regular file"); return 2; }
  lua_pushfstring(L, "%I.%I:%I", (lua_Integer)st.st_mtim.tv_sec, (lua_Integer)st.st_mtim.tv_nsec, (lua_Integer)st.st_size);
  return 1;
}

/* ---- file watching (inotify) -------------------------------------------------
** core.watcher() -> a Watcher, or nil when inotify is unavailable (the caller
** polls instead). w:add(dir) watches a folder for files written, created,
** moved in (editors often save by renaming), deleted or moved away; w:changed() -> the paths of the
** files that changed since the last call, or nil for none (never blocks). */
#define ADAPT_WATCHER_MT "adapt.Watcher"
#define WATCH_MAX 64
typedef struct watcher { int fd; int count; int wd[WATCH_MAX]; char dir[WATCH_MAX][512]; } watcher;

int l_watch_watcher(lua_State *L) {
  int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) { lua_pushnil(L); return 1; }
  watcher *w = lua_newuserdatauv(L, sizeof *w, 0);
  memset(w, 0, sizeof *w);
  w->fd = fd;
  luaL_setmetatable(L, ADAPT_WATCHER_MT);
  return 1;
}

static int l_watcher_add(lua_State *L) {
  watcher *w = luaL_checkudata(L, 1, ADAPT_WATCHER_MT);
  const char *dir = luaL_checkstring(L, 2);
  for (int i = 0; i < w->count; i++) if (strcmp(w->dir[i], dir) == 0) { lua_pushboolean(L, 1); return 1; }
  if (w->fd < 0 || w->count >= WATCH_MAX) { lua_pushboolean(L, 0); return 1; }
  int wd = inotify_add_watch(w->fd, dir, IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM);
  if (wd < 0) { lua_pushboolean(L, 0); return 1; }
  w->wd[w->count] = wd;
  snprintf(w->dir[w->count], sizeof w->dir[0], "%s", dir);
  w->count++;
  lua_pushboolean(L, 1);
  return 1;
}

static int l_watcher_changed(lua_State *L) {
  watcher *w = luaL_checkudata(L, 1, ADAPT_WATCHER_MT);
  int n = 0;
  lua_pushnil(L); /* the table is made only when something changed: this runs every step */
  char buf[8192] __attribute__((aligned(__alignof__(struct inotify_event))));
  for (;;) {
    ssize_t len = w->fd >= 0 ? read(w->fd, buf, sizeof buf) : -1;
    if (len <= 0) break; /* EAGAIN: nothing more */
    for (char *p = buf; p < buf + len;) {
      struct inotify_event *e = (struct inotify_event *)p;
      for (int i = 0; i < w->count; i++)
        if (w->wd[i] == e->wd && e->len > 0) {
          if (n == 0) { lua_pop(L, 1); lua_newtable(L); }
          lua_pushfstring(L, "%s/%s", w->dir[i], e->name);
          lua_rawseti(L, -2, ++n);
        }
      p += sizeof *e + e->len;
    }
  }
  return 1;
}

static int l_watcher_gc(lua_State *L) {
  watcher *w = luaL_checkudata(L, 1, ADAPT_WATCHER_MT);
  if (w->fd >= 0) close(w->fd);
  w->fd = -1;
  return 0;
}

/* core.wall_clock() -> seconds (monotonic) */
int l_watch_wall_clock(lua_State *L) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  lua_pushnumber(L, (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9);
  return 1;
}


void adapt_lua_open_watcher(lua_State *L) {
  if (luaL_newmetatable(L, ADAPT_WATCHER_MT)) {
    static const luaL_Reg watcher_methods[] = {{"add", l_watcher_add}, {"changed", l_watcher_changed}, {NULL, NULL}};
    lua_pushcfunction(L, l_watcher_gc);
    lua_setfield(L, -2, "__gc");
    luaL_newlib(L, watcher_methods);
    lua_setfield(L, -2, "__index");
  }
  lua_pop(L, 1);
}

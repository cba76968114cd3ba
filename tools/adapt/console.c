/*
** console.c -- the live console (see console.h): stdin and a loopback TCP
** socket, polled without blocking between steps.
*/
#include "console.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <lauxlib.h>

#include "adapt_lua.h"
#include "console_lines.h"

#define MAX_CLIENTS 4

#define IDLE_SECONDS 300     /* a TCP client silent this long is let go */

typedef struct source {
  int fd;                     /* -1: closed */
  console_lines lines;
  bool trusted;               /* stdin is the terminal's user; a TCP client must send the token first */
  time_t last;                /* when it last sent something */
} source;

struct console {
  source in;                  /* stdin */
  int listen_fd;              /* -1: none */
  source clients[MAX_CLIENTS];
  char token[33];             /* hex; a TCP client's first line */
  char token_path[512];
  bool polling;               /* inside console_poll: a line being evaluated */
};

/* A random token (hex) from the kernel, written where only this user can read it. */
static bool make_token(console *c, int port) {
  unsigned char raw[16];
  int fd = open("/dev/urandom", O_RDONLY);
  if (fd < 0 || read(fd, raw, sizeof raw) != (ssize_t)sizeof raw) { if (fd >= 0) close(fd); return false; }
  close(fd);
  for (int i = 0; i < 16; i++) snprintf(c->token + 2 * i, 3, "%02x", raw[i]);
  const char *dir = getenv("XDG_RUNTIME_DIR");
  snprintf(c->token_path, sizeof c->token_path, "%s/adapt-console-%d.token", dir && *dir ? dir : "/tmp", port);
  unlink(c->token_path);
  fd = open(c->token_path, O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return false;
  bool ok = write(fd, c->token, 32) == 32 && write(fd, "\n", 1) == 1;
  close(fd);
  return ok;
}

static void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

console *console_open(int port, bool quiet) {
  console *c = calloc(1, sizeof *c);
  if (!c) return NULL;
  c->in.fd = STDIN_FILENO;
  c->listen_fd = -1;
  for (int i = 0; i < MAX_CLIENTS; i++) c->clients[i].fd = -1;
  if (port > 0) {
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    struct sockaddr_in a;
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_port = htons((uint16_t)port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK); /* loopback only */
    if (fd < 0 || setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0 || bind(fd, (struct sockaddr *)&a, sizeof a) != 0 ||
        listen(fd, MAX_CLIENTS) != 0) {
      fprintf(stderr, "adapt: console: cannot listen on 127.0.0.1:%d: %s\n", port, strerror(errno));
      if (fd >= 0) close(fd);
      free(c);
      return NULL;
    }
    set_nonblocking(fd);
    c->listen_fd = fd;
    if (!make_token(c, port)) {
      fprintf(stderr, "adapt: console: cannot write its token file %s: %s\n", c->token_path, strerror(errno));
      close(fd);
      free(c);
      return NULL;
    }
    /* said even with --quiet: without it nobody can connect */
    fprintf(stderr, "adapt: console token %s (also in %s, readable by you only); send it as the first line\n", c->token, c->token_path);
  }
  c->in.trusted = true;
  if (!quiet) {
    if (port > 0) fprintf(stderr, "adapt: console on stdin and 127.0.0.1:%d (one Lua chunk per line; `world` is the scene, `adapt` the module)\n", port);
    else fprintf(stderr, "adapt: console on stdin (one Lua chunk per line; `world` is the scene, `adapt` the module)\n");
  }
  return c;
}

static void reply(int fd, const char *s) {
  size_t n = strlen(s);
  while (n > 0) {
    ssize_t k = write(fd, s, n);
    if (k <= 0) { if (k < 0 && errno == EINTR) continue; return; }
    s += k;
    n -= (size_t)k;
  }
}

/* Evaluates one line; the answer (values or the error) goes to out_fd. */
static void evaluate(lua_State *L, int world_index, const char *line, int out_fd) {
  char *answer = console_evaluate(L, world_index, line);
  if (answer) reply(out_fd, answer);
  free(answer);
}

char *console_evaluate(lua_State *L, int world_index, const char *line) {
  world_index = lua_absindex(L, world_index);
  int top = lua_gettop(L);
  lua_pushvalue(L, world_index);
  lua_setglobal(L, "world");
  if (lua_getglobal(L, "adapt") == LUA_TNIL) { /* the module, for adapt.reload() and friends, as the scene sees it */
    lua_pop(L, 1);
    lua_getglobal(L, "require");
    lua_pushliteral(L, "adapt");
    if (lua_pcall(L, 1, 1, 0) == LUA_OK) lua_setglobal(L, "adapt");
    else lua_pop(L, 1);
  } else {
    lua_pop(L, 1);
  }
  char *expr = malloc(strlen(line) + 8);
  if (!expr) return NULL;
  sprintf(expr, "return %s", line);
  int status = luaL_loadbuffer(L, expr, strlen(expr), "=console");
  free(expr);
  if (status != LUA_OK) {
    lua_pop(L, 1);
    status = luaL_loadbuffer(L, line, strlen(line), "=console");
  }
  if (status == LUA_OK) status = adapt_lua_guarded(L, 0, LUA_MULTRET, "a console line"); /* a runaway line ends, the scene goes on */
  int n = lua_gettop(L) - top; /* results, or the error message */
  luaL_Buffer b;
  luaL_buffinit(L, &b); /* may push a slot: the values are addressed from top */
  if (status != LUA_OK) {
    luaL_addstring(&b, "error: ");
    const char *msg = lua_tostring(L, top + 1);
    luaL_addstring(&b, msg ? msg : "(an error object that is not a string)");
    luaL_addchar(&b, '\n');
  } else {
    for (int i = 1; i <= n; i++) {
      luaL_tolstring(L, top + i, NULL);
      luaL_addvalue(&b);
      luaL_addchar(&b, i < n ? '\t' : '\n');
    }
  }
  luaL_pushresult(&b);
  char *answer = strdup(lua_tostring(L, -1));
  lua_settop(L, top);
  return answer;
}

/* One complete line: the token first from a TCP client, a NUL refused,
** else evaluated. False when the source must be closed (a wrong token). */
static bool take_line(console *c, source *s, lua_State *L, int world_index, const char *line, size_t len, int out_fd) {
  if (memchr(line, '\0', len)) { reply(out_fd, "error: the line has a NUL byte in it; nothing was run\n"); return true; }
  if (!s->trusted) {
    if (strcmp(line, c->token) != 0) {
      reply(out_fd, "error: send the console token first (printed when the scene started, and in its token file)\n");
      return false;
    }
    s->trusted = true;
    reply(out_fd, "ok\n");
    return true;
  }
  if (*line) evaluate(L, world_index, line, out_fd);
  return true;
}

static void console_poll_sources(console *c, lua_State *L, int world_index);

typedef struct reading {
  console *c;
  source *s;
  lua_State *L;
  int world_index, out_fd;
} reading;

static bool on_line(void *ud, const char *line, size_t len) {
  reading *r = ud;
  return take_line(r->c, r->s, r->L, r->world_index, line, len, r->out_fd);
}

static void on_too_long(void *ud) {
  reading *r = ud;
  reply(r->out_fd, "error: line too long (8 KiB at most); nothing of it was run\n");
}

/* Reads what is there; false at end of input, or when the client is let go. */
static bool drain(console *c, source *s, lua_State *L, int world_index, int out_fd) {
  reading r = {c, s, L, world_index, out_fd};
  for (;;) {
    struct pollfd p = {s->fd, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0 || !(p.revents & (POLLIN | POLLHUP))) {
      if (s != &c->in && time(NULL) - s->last > IDLE_SECONDS) { reply(out_fd, "error: idle too long; bye\n"); return false; }
      return true;
    }
    char chunk[4096];
    ssize_t k = read(s->fd, chunk, sizeof chunk);
    if (k < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    if (k <= 0) { /* end of input: evaluate a last unterminated line */
      console_lines_finish(&s->lines, on_line, &r);
      return false;
    }
    s->last = time(NULL);
    if (!console_lines_feed(&s->lines, chunk, (size_t)k, on_line, on_too_long, &r)) return false;
  }
}

void console_poll(console *c, lua_State *L, int world_index) {
  /* A line that steps the world (world:step(), world:run{}) comes back here
  ** from the step's end; the lines after it wait for that line to finish
  ** (re-entering would read the buffer the outer call is walking). */
  if (c->polling) return;
  c->polling = true;
  console_poll_sources(c, L, world_index);
  c->polling = false;
}

static void console_poll_sources(console *c, lua_State *L, int world_index) {
  world_index = lua_absindex(L, world_index);
  if (c->in.fd >= 0 && !drain(c, &c->in, L, world_index, STDOUT_FILENO)) c->in.fd = -1;
  fflush(stdout);
  if (c->listen_fd >= 0) {
    int fd;
    while ((fd = accept(c->listen_fd, NULL, NULL)) >= 0) {
      int slot = -1;
      for (int i = 0; i < MAX_CLIENTS && slot < 0; i++) if (c->clients[i].fd < 0) slot = i;
      if (slot < 0) { reply(fd, "error: too many console clients\n"); close(fd); continue; }
      set_nonblocking(fd);
      c->clients[slot] = (source){.fd = fd, .trusted = false, .last = time(NULL)};
    }
    for (int i = 0; i < MAX_CLIENTS; i++)
      if (c->clients[i].fd >= 0 && !drain(c, &c->clients[i], L, world_index, c->clients[i].fd)) {
        close(c->clients[i].fd);
        c->clients[i].fd = -1;
      }
  }
}

bool console_alive(const console *c) {
  if (c->in.fd >= 0 || c->listen_fd >= 0) return true;
  for (int i = 0; i < MAX_CLIENTS; i++) if (c->clients[i].fd >= 0) return true;
  return false;
}

void console_close(console *c) {
  if (!c) return;
  if (c->token_path[0]) unlink(c->token_path);
  if (c->listen_fd >= 0) close(c->listen_fd);
  for (int i = 0; i < MAX_CLIENTS; i++) if (c->clients[i].fd >= 0) close(c->clients[i].fd);
  free(c);
}

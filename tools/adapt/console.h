/*
** console.h -- `adapt run --console`: Lua typed on the terminal, or sent by an
** editor over a loopback TCP socket, evaluated inside the running scene
** between steps. Each line is a chunk (tried first as an expression, so
** `world:time()` prints its value); the global `world` is the scene's world.
** Results and errors go back where the line came from; nothing is fatal.
** Private to tools/adapt.
*/
#ifndef ADAPT_CONSOLE_H
#define ADAPT_CONSOLE_H

#include <lua.h>
#include <stdbool.h>

typedef struct console console;

/* port 0: stdin only. NULL (and a message on stderr) when the socket fails. */
console *console_open(int port, bool quiet);
/* Reads whatever is waiting (never blocks) and evaluates complete lines;
** world_index is the world's stack index. */
void console_poll(console *c, lua_State *L, int world_index);
/* Evaluates one line in the scene (the world at world_index as `world`, the
** module as `adapt`): the values, tab-separated, or "error: ...", with a
** newline; malloc'd (NULL when out of memory). */
char *console_evaluate(lua_State *L, int world_index, const char *line);
/* Whether anyone can still type into it (stdin open, or a TCP port). */
bool console_alive(const console *c);
void console_close(console *c);

#endif

/*
** inspector.h -- the live inspector in the browser: adapt run --inspect-port P
** serves, on 127.0.0.1:P only, a page (tools/adapt/inspector/index.html,
** shipped in the repository; nothing fetched from the network) and what it
** asks for:
**
**   GET  /          the page
**   GET  /state     the scene now, as JSON (adapt.inspect.state: characters,
**                   trees with node statuses, graph weights, events and their
**                   state changes, the last reload error)
**   POST /eval      a console line (the body); the answer as text
**
** The web server (civetweb) answers on its own threads and never touches
** Lua: between steps the host hands it the latest state (inspector_publish)
** and evaluates the lines it queued (inspector_take_line / inspector_answer).
*/
#ifndef ADAPT_INSPECTOR_H
#define ADAPT_INSPECTOR_H

#include <stdbool.h>
#include <stddef.h>

typedef struct inspector inspector;

/* NULL (with a message on stderr) when the port cannot be opened or the
** page cannot be read. page_path: the page's file. */
inspector *inspector_open(int port, const char *page_path, bool quiet);
void inspector_close(inspector *in);
/* The state the next GET /state answers with (copied). */
void inspector_publish(inspector *in, const char *json, size_t len);
/* A line a POST /eval is waiting on, or NULL; the caller answers it. */
char *inspector_take_line(inspector *in);
void inspector_answer(inspector *in, const char *text);

#endif

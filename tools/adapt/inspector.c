/*
** inspector.c -- the live inspector's web server (see inspector.h).
*/
#include "inspector.h"

#include <civetweb.h>
#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_LINE 8192

struct inspector {
  struct mg_context *ctx;
  char *page;
  size_t page_len;
  pthread_mutex_t lock;
  pthread_cond_t answered;
  char *state;              /* the latest JSON */
  size_t state_len;
  char *line;               /* a console line waiting to be evaluated */
  char *answer;             /* its answer, for the request waiting on it */
  unsigned long asked, done;/* lines asked and answered, so each request gets its own */
};

static int serve_page(struct mg_connection *conn, void *ud) {
  inspector *in = ud;
  mg_printf(conn, "HTTP/1.1 200 OK\r\nContent-Type: text/html; charset=utf-8\r\nContent-Length: %zu\r\nCache-Control: no-store\r\n\r\n", in->page_len);
  mg_write(conn, in->page, in->page_len);
  return 200;
}

static int serve_state(struct mg_connection *conn, void *ud) {
  inspector *in = ud;
  pthread_mutex_lock(&in->lock);
  const char *s = in->state ? in->state : "{}";
  size_t n = in->state ? in->state_len : 2;
  mg_printf(conn, "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: %zu\r\nCache-Control: no-store\r\n\r\n", n);
  mg_write(conn, s, n);
  pthread_mutex_unlock(&in->lock);
  return 200;
}

static int reply_text(struct mg_connection *conn, int code, const char *text) {
  mg_printf(conn, "HTTP/1.1 %d %s\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: %zu\r\n\r\n%s", code,
            code == 200 ? "OK" : code == 503 ? "Busy" : "Bad Request", strlen(text), text);
  return code;
}

static int serve_eval(struct mg_connection *conn, void *ud) {
  inspector *in = ud;
  const struct mg_request_info *ri = mg_get_request_info(conn);
  if (strcmp(ri->request_method, "POST") != 0) return reply_text(conn, 400, "POST a line of Lua\n");
  char *body = malloc(MAX_LINE + 1);
  if (!body) return reply_text(conn, 503, "error: out of memory\n");
  int n = 0, k;
  while (n < MAX_LINE && (k = mg_read(conn, body + n, (size_t)(MAX_LINE - n))) > 0) n += k;
  body[n] = '\0';
  if (n == MAX_LINE) { free(body); return reply_text(conn, 400, "error: line too long (8 KiB at most)\n"); }
  if (memchr(body, '\0', (size_t)n)) { free(body); return reply_text(conn, 400, "error: a NUL in the line\n"); }
  pthread_mutex_lock(&in->lock);
  if (in->line) { pthread_mutex_unlock(&in->lock); free(body); return reply_text(conn, 503, "error: another line is being evaluated\n"); }
  in->line = body;
  unsigned long mine = ++in->asked;
  struct timespec until;
  clock_gettime(CLOCK_REALTIME, &until);
  until.tv_sec += 5; /* the scene evaluates it between two steps */
  while (in->done < mine) {
    if (pthread_cond_timedwait(&in->answered, &in->lock, &until) == ETIMEDOUT) break;
  }
  char *answer = in->done >= mine ? in->answer : NULL;
  if (answer) in->answer = NULL;
  else if (in->line == body) { in->line = NULL; free(body); } /* never taken: take it back */
  pthread_mutex_unlock(&in->lock);
  int code = reply_text(conn, answer ? 200 : 503, answer ? answer : "error: the scene did not answer (paused or finished?)\n");
  free(answer);
  return code;
}

static char *read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (s && fread(s, 1, (size_t)n, f) != (size_t)n) { free(s); s = NULL; }
  fclose(f);
  if (s) { s[n] = '\0'; *len = (size_t)n; }
  return s;
}

inspector *inspector_open(int port, const char *page_path, bool quiet) {
  inspector *in = calloc(1, sizeof *in);
  if (!in) return NULL;
  if (!(in->page = read_file(page_path, &in->page_len))) {
    fprintf(stderr, "adapt: inspector: cannot read its page %s: %s\n", page_path, strerror(errno));
    free(in);
    return NULL;
  }
  pthread_mutex_init(&in->lock, NULL);
  pthread_cond_init(&in->answered, NULL);
  char ports[32];
  snprintf(ports, sizeof ports, "127.0.0.1:%d", port); /* loopback only */
  const char *options[] = {"listening_ports", ports, "num_threads", "4", NULL};
  struct mg_callbacks cb;
  memset(&cb, 0, sizeof cb);
  mg_init_library(0);
  in->ctx = mg_start(&cb, in, options);
  if (!in->ctx) {
    fprintf(stderr, "adapt: inspector: cannot listen on 127.0.0.1:%d\n", port);
    inspector_close(in);
    return NULL;
  }
  mg_set_request_handler(in->ctx, "/$", serve_page, in);
  mg_set_request_handler(in->ctx, "/state$", serve_state, in);
  mg_set_request_handler(in->ctx, "/eval$", serve_eval, in);
  if (!quiet) fprintf(stderr, "adapt: inspector on http://127.0.0.1:%d/\n", port);
  return in;
}

void inspector_close(inspector *in) {
  if (!in) return;
  if (in->ctx) mg_stop(in->ctx);
  pthread_mutex_destroy(&in->lock);
  pthread_cond_destroy(&in->answered);
  free(in->page);
  free(in->state);
  free(in->line);
  free(in->answer);
  free(in);
}

void inspector_publish(inspector *in, const char *json, size_t len) {
  char *copy = malloc(len + 1);
  if (!copy) return;
  memcpy(copy, json, len);
  copy[len] = '\0';
  pthread_mutex_lock(&in->lock);
  free(in->state);
  in->state = copy;
  in->state_len = len;
  pthread_mutex_unlock(&in->lock);
}

char *inspector_take_line(inspector *in) {
  pthread_mutex_lock(&in->lock);
  char *line = in->line;
  in->line = NULL;
  pthread_mutex_unlock(&in->lock);
  return line;
}

void inspector_answer(inspector *in, const char *text) {
  char *copy = strdup(text ? text : "");
  pthread_mutex_lock(&in->lock);
  free(in->answer);
  in->answer = copy;
  in->done++;
  pthread_cond_broadcast(&in->answered);
  pthread_mutex_unlock(&in->lock);
}

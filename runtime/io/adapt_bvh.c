/*
** adapt_bvh.c -- a small, strict BVH reader.
*/
#include "io/adapt_bvh.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct reader {
  const char *path;
  char *text, *p;
  int line;
  adapt_error *err;
} reader;

/* The next whitespace-separated token (into buf), counting lines. */
static bool token(reader *r, char *buf, size_t cap) {
  while (*r->p && isspace((unsigned char)*r->p)) { if (*r->p == '\n') r->line++; r->p++; }
  if (!*r->p) return false;
  size_t n = 0;
  while (*r->p && !isspace((unsigned char)*r->p)) { if (n + 1 < cap) buf[n++] = *r->p; r->p++; }
  buf[n] = '\0';
  return true;
}

static bool bad(reader *r, const char *what, const char *got) {
  adapt_error_set(r->err, ADAPT_ERR_FORMAT, "%s:%d: %s%s%s%s", r->path, r->line, what, got ? " (got '" : "", got ? got : "", got ? "')" : "");
  return false;
}

static bool expect(reader *r, const char *word) {
  char t[64];
  if (!token(r, t, sizeof t)) return bad(r, "unexpected end of file, expected", word);
  if (strcmp(t, word)) { char msg[96]; snprintf(msg, sizeof msg, "expected '%s'", word); return bad(r, msg, t); }
  return true;
}

static bool number(reader *r, float *out) {
  char t[64], *end;
  if (!token(r, t, sizeof t)) return bad(r, "unexpected end of file, expected a number", NULL);
  *out = strtof(t, &end);
  if (*end || !isfinite(*out)) return bad(r, "expected a number", t);
  return true;
}

static bool joint(reader *r, adapt_bvh *b, int parent);

static bool joint_body(reader *r, adapt_bvh *b, int self) {
  char t[64];
  if (!expect(r, "{") || !expect(r, "OFFSET")) return false;
  float o[3];
  for (int k = 0; k < 3; k++) if (!number(r, &o[k])) return false;
  b->offset[self] = adapt_v3(o[0], o[1], o[2]);
  if (!expect(r, "CHANNELS")) return false;
  float nf;
  if (!number(r, &nf) || (nf != 0 && nf != 3 && nf != 6)) return bad(r, "CHANNELS must be 0, 3 or 6", NULL);
  b->channels[self] = (int)nf;
  b->first[self] = b->channel_count;
  b->channel_count += (int)nf;
  for (int c = 0; c < (int)nf; c++) {
    if (!token(r, t, sizeof t)) return bad(r, "unexpected end of file in CHANNELS", NULL);
    static const char *const names[6] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    int code = -1;
    for (int k = 0; k < 6; k++) if (!strcmp(t, names[k])) code = k;
    if (code < 0) return bad(r, "unknown channel", t);
    b->order[self][c] = (unsigned char)code;
  }
  for (;;) {
    if (!token(r, t, sizeof t)) return bad(r, "unexpected end of file inside a joint", NULL);
    if (!strcmp(t, "}")) return true;
    if (!strcmp(t, "JOINT")) { if (!joint(r, b, self)) return false; continue; }
    if (!strcmp(t, "End")) {
      float e[3];
      if (!expect(r, "Site") || !expect(r, "{") || !expect(r, "OFFSET")) return false;
      for (int k = 0; k < 3; k++) if (!number(r, &e[k])) return false;
      b->end_site[self] = adapt_v3(e[0], e[1], e[2]);
      if (!expect(r, "}")) return false;
      continue;
    }
    return bad(r, "expected JOINT, End Site or '}'", t);
  }
}

static bool joint(reader *r, adapt_bvh *b, int parent) {
  char name[64];
  if (!token(r, name, sizeof name)) return bad(r, "unexpected end of file, expected a joint name", NULL);
  if (b->joint_count == ADAPT_BVH_MAX_JOINTS) return bad(r, "too many joints", NULL);
  int self = b->joint_count++;
  snprintf(b->names[self], sizeof b->names[0], "%s", name);
  b->parent[self] = parent;
  return joint_body(r, b, self);
}

adapt_bvh *adapt_bvh_load(const char *path, adapt_error *err) {
  FILE *f = fopen(path, "rb");
  if (!f) { adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot open: %s", path, strerror(errno)); return NULL; }
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *text = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (!text || fread(text, 1, (size_t)n, f) != (size_t)n) { free(text); fclose(f); adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot read", path); return NULL; }
  fclose(f);
  text[n] = '\0';
  adapt_bvh *b = calloc(1, sizeof *b);
  if (!b) { free(text); adapt_error_set(err, ADAPT_ERR_NOMEM, "%s: out of memory", path); return NULL; }
  reader r = {path, text, text, 1, err};
  char t[64];
  bool ok = expect(&r, "HIERARCHY") && expect(&r, "ROOT") && joint(&r, b, -1) && expect(&r, "MOTION") && expect(&r, "Frames:");
  float frames = 0, ft = 0;
  ok = ok && number(&r, &frames) && expect(&r, "Frame") && expect(&r, "Time:") && number(&r, &ft);
  if (ok && (frames < 1 || !(ft > 0) || !(ft <= 1))) ok = bad(&r, "Frames must be >= 1 and Frame Time between 0 and 1 s", NULL);
  /* each value takes at least two bytes of text: a count the rest of the
  ** file cannot hold is refused before anything is allocated for it */
  double room = (double)(strlen(r.p) / 2 + 1);
  if (ok && (frames != floorf(frames) || (double)frames * (b->channel_count ? b->channel_count : 1) > room))
    ok = bad(&r, "Frames is not a whole number the rest of the file can hold", NULL);
  if (ok) {
    b->frame_count = (int)frames;
    b->frame_time = ft;
    b->frames = malloc(sizeof(float) * (size_t)b->frame_count * (size_t)(b->channel_count ? b->channel_count : 1));
    if (!b->frames) ok = bad(&r, "out of memory for the frames", NULL);
    for (int i = 0; ok && i < b->frame_count; i++) {
      int line = r.line;
      for (int c = 0; ok && c < b->channel_count; c++) {
        if (!token(&r, t, sizeof t)) {
          if (c > 0) { r.line = line; ok = bad(&r, "a motion line has fewer values than the hierarchy's channels", NULL); }
          else ok = bad(&r, "the file ends before the last frame (Frames says more)", NULL);
          break;
        }
        char *end;
        float v = strtof(t, &end);
        if (*end || !isfinite(v)) { ok = bad(&r, "expected a number", t); break; }
        /* every motion line holds exactly channel_count values */
        if (c == 0) line = r.line; /* the line this frame starts on */
        else if (r.line != line) { r.line = line; ok = bad(&r, "a motion line has fewer values than the hierarchy's channels", NULL); break; }
        b->frames[(size_t)i * b->channel_count + c] = v;
      }
    }
    if (ok && token(&r, t, sizeof t)) ok = bad(&r, "more values than Frames says", t);
  }
  free(text);
  if (!ok) { adapt_bvh_destroy(b); return NULL; }
  return b;
}

void adapt_bvh_destroy(adapt_bvh *b) {
  if (!b) return;
  free(b->frames);
  free(b);
}

int adapt_bvh_find(const adapt_bvh *b, const char *name) {
  for (int i = 0; name && i < b->joint_count; i++)
    if (!strcmp(b->names[i], name)) return i;
  return -1;
}

float adapt_bvh_duration(const adapt_bvh *b) { return b->frame_time * (float)(b->frame_count - 1); }

static void frame_local(const adapt_bvh *b, int frame, int j, adapt_vec3 *pos, adapt_quat *rot) {
  const float *v = b->frames + (size_t)frame * b->channel_count + b->first[j];
  *pos = b->offset[j];
  *rot = adapt_q_identity();
  for (int c = 0; c < b->channels[j]; c++) {
    int code = b->order[j][c];
    if (code < 3) (&pos->x)[code] = v[c]; /* position channels replace the offset */
    else {
      adapt_vec3 axis = adapt_v3(code == 3, code == 4, code == 5);
      *rot = adapt_q_mul(*rot, adapt_q_axis_angle(axis, v[c] * ADAPT_PI / 180.0f));
    }
  }
}

void adapt_bvh_sample(const adapt_bvh *b, float t, bool loop, adapt_xform *local) {
  float d = adapt_bvh_duration(b);
  if (d <= 0) t = 0;
  else if (loop) { t = fmodf(t, d); if (t < 0) t += d; }
  else t = t < 0 ? 0 : t > d ? d : t;
  float f = t / b->frame_time;
  int f0 = (int)f;
  if (f0 >= b->frame_count - 1) f0 = b->frame_count > 1 ? b->frame_count - 2 : 0;
  int f1 = b->frame_count > 1 ? f0 + 1 : f0;
  float u = f - (float)f0;
  if (u > 1) u = 1;
  for (int j = 0; j < b->joint_count; j++) {
    adapt_vec3 p0, p1;
    adapt_quat q0, q1;
    frame_local(b, f0, j, &p0, &q0);
    frame_local(b, f1, j, &p1, &q1);
    local[j].t = adapt_v3_lerp(p0, p1, u);
    local[j].r = adapt_q_nlerp(q0, q1, u);
  }
}

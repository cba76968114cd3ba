/*
** adapt_bml.c -- the BML reader (expat); its contract is in adapt_bml.h.
**
** Expat calls back element by element. References may point forward, so
** the sync attributes are kept as text while reading and resolved when the
** block is complete.
*/
#include <ctype.h>
#include <errno.h>
#include <expat.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/adapt_bml.h"

static const char *const SYNC_NAMES[ADAPT_BML_SYNC_COUNT] = {"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"};
static const char *const KIND_NAMES[ADAPT_BML_KIND_COUNT] = {"gaze", "gazeShift", "gesture", "pointing", "head", "locomotion",
                                                             "posture", "postureShift", "speech", "wait"};
/* Core BML 1.0 behaviors this runtime reads but does not realize. */
static const char *const UNSUPPORTED[] = {"face", "faceLexeme", "faceFacs", "faceShift", "headDirectionShift", NULL};

const char *adapt_bml_sync_name(int sync) { return sync >= 0 && sync < ADAPT_BML_SYNC_COUNT ? SYNC_NAMES[sync] : "mark"; }
const char *adapt_bml_kind_name(adapt_bml_kind kind) { return kind < ADAPT_BML_KIND_COUNT ? KIND_NAMES[kind] : "?"; }

#define RAW_MAX 80
#define MAX_SYNCHRONIZE 32

typedef struct raw_refs { char text[ADAPT_BML_SYNC_COUNT][RAW_MAX]; } raw_refs;

/* One <synchronize>: every child <sync ref=> happens at ref=. */
typedef struct synchronize {
  char anchor[RAW_MAX];
  int line;
  int count;
  char refs[8][RAW_MAX];
} synchronize;

typedef struct reader {
  XML_Parser parser;
  adapt_bml_block *b;
  raw_refs raw[ADAPT_BML_MAX_BEHAVIORS];
  int depth;
  int current;              /* behavior being read (depth 2), -1 none */
  bool in_text, skipping;   /* inside a speech's <text>; inside an unsupported element */
  int skip_depth;
  size_t text_len, text_cap;
  synchronize sync[MAX_SYNCHRONIZE];
  int sync_count;
  bool failed;
  adapt_error *err;
} reader;

static int line_of(reader *r) { return (int)XML_GetCurrentLineNumber(r->parser); }

static void fail(reader *r, const char *fmt, const char *a, const char *b, const char *c) {
  if (r->failed) return;
  r->failed = true;
  char what[300];
  snprintf(what, sizeof what, fmt, a ? a : "", b ? b : "", c ? c : "");
  adapt_error_set(r->err, ADAPT_ERR_FORMAT, "bml: line %d: %s", line_of(r), what);
  XML_StopParser(r->parser, XML_FALSE);
}

static void warn(adapt_bml_block *b, int line, const char *fmt, const char *a, const char *c) {
  if (b->warning_count >= ADAPT_BML_MAX_WARNINGS) return;
  char what[140];
  snprintf(what, sizeof what, fmt, a ? a : "", c ? c : "");
  snprintf(b->warnings[b->warning_count++], sizeof b->warnings[0], "line %d: %s", line, what);
}

static const char *local_name(const char *name) {
  const char *s = strrchr(name, ' ');
  return s ? s + 1 : name;
}

/* A finite number taking the whole string; false otherwise. */
static bool number(const char *s, float *out) {
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  while (*end && isspace((unsigned char)*end)) end++;
  if (end == s || *end || errno || !isfinite(v)) return false;
  *out = (float)v;
  return true;
}

static void copy(char *dst, size_t cap, const char *src) { snprintf(dst, cap, "%s", src); }

/* Words and marks of a speech's text. */
static void add_text(reader *r, const char *s, int len) {
  adapt_bml_behavior *bh = &r->b->behaviors[r->current];
  if (r->text_len + (size_t)len + 2 > r->text_cap) {
    size_t cap = (r->text_cap + (size_t)len + 2) * 2;
    char *t = realloc(bh->text, cap);
    if (!t) { adapt_error_set(r->err, ADAPT_ERR_NOMEM, "bml: out of memory"); r->failed = true; XML_StopParser(r->parser, XML_FALSE); return; }
    bh->text = t;
    r->text_cap = cap;
  }
  memcpy(bh->text + r->text_len, s, (size_t)len);
  r->text_len += (size_t)len;
  bh->text[r->text_len] = '\0';
}

static int count_words(const char *s, size_t n) {
  int words = 0;
  bool in_word = false;
  for (size_t i = 0; i < n; i++) {
    bool space = isspace((unsigned char)s[i]);
    if (!space && !in_word) words++;
    in_word = !space;
  }
  return words;
}

static bool known_attribute(const char *a, const char *const *extra) {
  static const char *const common[] = {"id", "start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end", NULL};
  for (int i = 0; common[i]; i++) if (!strcmp(a, common[i])) return true;
  for (int i = 0; extra && extra[i]; i++) if (!strcmp(a, extra[i])) return true;
  return strchr(a, ' ') != NULL; /* another namespace's attribute: not ours to judge */
}

static const char *const *kind_attributes(adapt_bml_kind k) {
  static const char *const gaze[] = {"target", "influence", NULL};
  static const char *const gesture[] = {"lexeme", "target", "mode", NULL};
  static const char *const pointing[] = {"target", "mode", NULL};
  static const char *const head[] = {"lexeme", "repetition", "amount", NULL};
  static const char *const locomotion[] = {"target", "manner", NULL};
  static const char *const posture[] = {"target", NULL};
  static const char *const wait[] = {"duration", NULL};
  switch (k) {
    case ADAPT_BML_GAZE: case ADAPT_BML_GAZE_SHIFT: return gaze;
    case ADAPT_BML_GESTURE: return gesture;
    case ADAPT_BML_POINTING: return pointing;
    case ADAPT_BML_HEAD: return head;
    case ADAPT_BML_LOCOMOTION: return locomotion;
    case ADAPT_BML_POSTURE: case ADAPT_BML_POSTURE_SHIFT: return posture;
    case ADAPT_BML_WAIT: return wait;
    default: return NULL;
  }
}

static void start_behavior(reader *r, adapt_bml_kind kind, const char *name, const XML_Char **attrs) {
  adapt_bml_block *b = r->b;
  if (b->count >= ADAPT_BML_MAX_BEHAVIORS) { fail(r, "<%s>: more than 64 behaviors in one block", name, NULL, NULL); return; }
  int k = b->count++;
  adapt_bml_behavior *bh = &b->behaviors[k];
  memset(bh, 0, sizeof *bh);
  memset(&r->raw[k], 0, sizeof r->raw[k]);
  bh->kind = kind;
  bh->line = line_of(r);
  bh->amount = bh->repetition = bh->duration = -1;
  r->current = k;
  for (int i = 0; attrs[i]; i += 2) {
    const char *a = local_name(attrs[i]), *v = attrs[i + 1];
    int sync = -1;
    for (int s = 0; s < ADAPT_BML_SYNC_COUNT; s++) if (!strcmp(a, SYNC_NAMES[s])) sync = s;
    if (sync >= 0) {
      if (strlen(v) >= RAW_MAX) { fail(r, "<%s>: %s='%.40s...' is too long", name, a, v); return; }
      copy(r->raw[k].text[sync], RAW_MAX, v);
    } else if (!strcmp(a, "id")) {
      if (!*v || strlen(v) >= ADAPT_BML_ID_MAX || strchr(v, ':')) { fail(r, "<%s>: id '%s' must be 1..31 characters without ':'", name, v, NULL); return; }
      for (int j = 0; j < k; j++)
        if (!strcmp(b->behaviors[j].id, v)) { fail(r, "<%s id=\"%s\">: the id is already used in this block", name, v, NULL); return; }
      copy(bh->id, sizeof bh->id, v);
    } else if (!known_attribute(attrs[i], kind_attributes(kind))) {
      warn(b, bh->line, "<%s>: attribute '%s' is not supported; ignored", name, a);
    } else if (!strcmp(a, "target")) copy(bh->target, sizeof bh->target, v);
    else if (!strcmp(a, "lexeme")) copy(bh->lexeme, sizeof bh->lexeme, v);
    else if (!strcmp(a, "manner")) copy(bh->manner, sizeof bh->manner, v);
    else if (!strcmp(a, "influence")) copy(bh->influence, sizeof bh->influence, v);
    else if (!strcmp(a, "mode")) copy(bh->mode, sizeof bh->mode, v);
    else {
      float *f = !strcmp(a, "amount") ? &bh->amount : !strcmp(a, "repetition") ? &bh->repetition : &bh->duration;
      if (!number(v, f) || *f < 0) { fail(r, "<%s>: %s='%s' is not a number >= 0", name, a, v); return; }
    }
  }
  if (kind == ADAPT_BML_GESTURE && !bh->lexeme[0]) fail(r, "<%s>: a gesture needs a lexeme", name, NULL, NULL);
  else if (kind == ADAPT_BML_HEAD && !bh->lexeme[0]) fail(r, "<%s>: a head behavior needs a lexeme (NOD, SHAKE or TILT)", name, NULL, NULL);
  else if ((kind == ADAPT_BML_GAZE || kind == ADAPT_BML_GAZE_SHIFT || kind == ADAPT_BML_POINTING || kind == ADAPT_BML_LOCOMOTION) && !bh->target[0])
    fail(r, "<%s>: a target is required", name, NULL, NULL);
}

static void XMLCALL on_start(void *ud, const XML_Char *full, const XML_Char **attrs) {
  reader *r = ud;
  const char *name = local_name(full);
  r->depth++;
  if (r->skipping) return;
  adapt_bml_block *b = r->b;
  if (r->depth == 1) {
    if (strcmp(name, "bml")) { fail(r, "<%s>: the root element must be <bml>", name, NULL, NULL); return; }
    for (int i = 0; attrs[i]; i += 2) {
      const char *a = local_name(attrs[i]), *v = attrs[i + 1];
      if (!strcmp(a, "id")) {
        if (!*v || strlen(v) >= ADAPT_BML_ID_MAX || strchr(v, ':')) { fail(r, "<bml>: id '%s' must be 1..31 characters without ':'", v, NULL, NULL); return; }
        copy(b->id, sizeof b->id, v);
      } else if (!strcmp(a, "characterId")) copy(b->character, sizeof b->character, v);
      else if (!strcmp(a, "composition")) {
        if (!strcasecmp(v, "merge")) b->composition = ADAPT_BML_MERGE;
        else if (!strcasecmp(v, "append")) b->composition = ADAPT_BML_APPEND;
        else if (!strcasecmp(v, "replace")) b->composition = ADAPT_BML_REPLACE;
        else { fail(r, "<bml>: composition '%s' is not MERGE, APPEND or REPLACE", v, NULL, NULL); return; }
      } else if (!strcmp(a, "priority")) {
        float p;
        if (!number(v, &p) || p != floorf(p) || fabsf(p) > 1e6f) { fail(r, "<bml>: priority '%s' is not a whole number", v, NULL, NULL); return; }
        b->priority = (int)p;
      } else if (!strchr(attrs[i], ' ')) warn(b, line_of(r), "<bml>: attribute '%s' is not supported; ignored", a, NULL);
    }
    return;
  }
  if (r->depth == 2) {
    r->current = -1;
    for (int k = 0; k < ADAPT_BML_KIND_COUNT; k++)
      if (!strcmp(name, KIND_NAMES[k])) { start_behavior(r, (adapt_bml_kind)k, name, attrs); return; }
    if (!strcmp(name, "constraint")) return;
    bool core = false;
    for (int i = 0; UNSUPPORTED[i]; i++) core = core || !strcmp(name, UNSUPPORTED[i]);
    warn(b, line_of(r), core ? "<%s>: this behavior is not supported; the block runs without it" : "<%s>: unknown behavior; the block runs without it", name, NULL);
    r->skipping = true;
    r->skip_depth = r->depth;
    return;
  }
  /* deeper: parts of a behavior or of a constraint */
  adapt_bml_behavior *bh = r->current >= 0 ? &b->behaviors[r->current] : NULL;
  if (bh && bh->kind == ADAPT_BML_SPEECH && r->depth == 3 && !strcmp(name, "text")) { r->in_text = true; return; }
  if (bh && bh->kind == ADAPT_BML_SPEECH && r->in_text && !strcmp(name, "sync")) {
    const char *id = NULL;
    for (int i = 0; attrs[i]; i += 2) if (!strcmp(local_name(attrs[i]), "id")) id = attrs[i + 1];
    if (!id || !*id || strlen(id) >= ADAPT_BML_ID_MAX) { fail(r, "<sync> in <speech>: a mark needs an id of 1..31 characters", NULL, NULL, NULL); return; }
    for (int m = 0; m < bh->mark_count; m++)
      if (!strcmp(bh->marks[m].id, id)) { fail(r, "<sync id=\"%s\">: the mark is already in this speech", id, NULL, NULL); return; }
    for (int s = 0; s < ADAPT_BML_SYNC_COUNT; s++)
      if (!strcmp(id, SYNC_NAMES[s])) { fail(r, "<sync id=\"%s\">: a mark cannot be named like a sync point", id, NULL, NULL); return; }
    adapt_bml_mark *marks = realloc(bh->marks, (size_t)(bh->mark_count + 1) * sizeof *marks);
    if (!marks) { fail(r, "out of memory", NULL, NULL, NULL); return; }
    bh->marks = marks;
    copy(marks[bh->mark_count].id, ADAPT_BML_ID_MAX, id);
    marks[bh->mark_count++].word = count_words(bh->text ? bh->text : "", r->text_len);
    return;
  }
  if (bh && (bh->kind == ADAPT_BML_POSTURE || bh->kind == ADAPT_BML_POSTURE_SHIFT) && !strcmp(name, "stance")) {
    for (int i = 0; attrs[i]; i += 2) if (!strcmp(local_name(attrs[i]), "type")) copy(bh->stance, sizeof bh->stance, attrs[i + 1]);
    return;
  }
  if (r->current < 0 && r->depth == 3 && !strcmp(name, "synchronize")) {
    if (r->sync_count >= MAX_SYNCHRONIZE) { fail(r, "<synchronize>: more than 32 in one block", NULL, NULL, NULL); return; }
    synchronize *s = &r->sync[r->sync_count++];
    memset(s, 0, sizeof *s);
    s->line = line_of(r);
    for (int i = 0; attrs[i]; i += 2) if (!strcmp(local_name(attrs[i]), "ref")) copy(s->anchor, RAW_MAX, attrs[i + 1]);
    if (!s->anchor[0]) fail(r, "<synchronize>: needs ref=", NULL, NULL, NULL);
    return;
  }
  if (r->current < 0 && r->depth == 4 && !strcmp(name, "sync") && r->sync_count > 0) {
    synchronize *s = &r->sync[r->sync_count - 1];
    const char *ref = NULL;
    for (int i = 0; attrs[i]; i += 2) if (!strcmp(local_name(attrs[i]), "ref")) ref = attrs[i + 1];
    if (!ref) { fail(r, "<sync> in <synchronize>: needs ref=", NULL, NULL, NULL); return; }
    if (s->count >= 8) { fail(r, "<synchronize>: more than 8 syncs", NULL, NULL, NULL); return; }
    copy(s->refs[s->count++], RAW_MAX, ref);
    return;
  }
  if (r->current < 0 && r->depth == 3) warn(b, line_of(r), "<%s> in <constraint>: not supported; ignored", name, NULL);
  else if (bh && !(bh->kind == ADAPT_BML_SPEECH && r->in_text)) warn(b, line_of(r), "<%s> inside a behavior: not supported; ignored", name, NULL);
}

static void XMLCALL on_end(void *ud, const XML_Char *full) {
  reader *r = ud;
  const char *name = local_name(full);
  if (r->skipping && r->depth == r->skip_depth) r->skipping = false;
  if (r->in_text && !strcmp(name, "text")) r->in_text = false;
  if (r->depth == 2 && r->current >= 0) {
    adapt_bml_behavior *bh = &r->b->behaviors[r->current];
    if (bh->kind == ADAPT_BML_SPEECH) bh->words = count_words(bh->text ? bh->text : "", r->text_len);
    if ((bh->kind == ADAPT_BML_POSTURE || bh->kind == ADAPT_BML_POSTURE_SHIFT) && !bh->stance[0])
      fail(r, "<%s>: needs a <stance type=\"SITTING\"/> or STANDING child", name, NULL, NULL);
    r->current = -1;
    r->text_len = r->text_cap = 0;
  }
  r->depth--;
}

static void XMLCALL on_text(void *ud, const XML_Char *s, int len) {
  reader *r = ud;
  if (r->in_text && r->current >= 0 && !r->skipping) add_text(r, s, len);
}

static int find_behavior(const adapt_bml_block *b, const char *id, size_t n) {
  for (int k = 0; k < b->count; k++)
    if (strlen(b->behaviors[k].id) == n && !strncmp(b->behaviors[k].id, id, n)) return k;
  return -1;
}

/* "2.5", "g1:stroke", "s1:tm1+0.2", "g1:end-1". For errors, where names the
** element and attribute. */
static bool resolve(reader *r, const char *text, const char *where, int line, adapt_bml_ref *out) {
  adapt_bml_block *b = r->b;
  adapt_error *err = r->err;
  memset(out, 0, sizeof *out);
  out->set = true;
  out->behavior = -1;
  out->mark = -1;
  if (number(text, &out->offset)) {
    if (out->offset < 0) { adapt_error_set(err, ADAPT_ERR_FORMAT, "bml: line %d: %s='%s': a time before the block's start", line, where, text); return false; }
    return true;
  }
  const char *colon = strchr(text, ':');
  if (!colon) { adapt_error_set(err, ADAPT_ERR_FORMAT, "bml: line %d: %s='%s' is neither a number nor 'id:sync'", line, where, text); return false; }
  const char *sync = colon + 1, *sign = sync;
  while (*sign && *sign != '+' && *sign != '-') sign++;
  if (*sign && !number(sign, &out->offset)) {
    adapt_error_set(err, ADAPT_ERR_FORMAT, "bml: line %d: %s='%s': the offset '%s' is not a number", line, where, text, sign);
    return false;
  }
  int k = find_behavior(b, text, (size_t)(colon - text));
  if (k < 0) {
    adapt_error_set(err, ADAPT_ERR_FORMAT, "bml: line %d: %s='%s' refers to '%.*s', which is not a behavior of this block", line, where, text,
                    (int)(colon - text), text);
    return false;
  }
  out->behavior = k;
  size_t n = (size_t)(sign - sync);
  out->sync = -1;
  for (int s = 0; s < ADAPT_BML_SYNC_COUNT; s++)
    if (strlen(SYNC_NAMES[s]) == n && !strncmp(SYNC_NAMES[s], sync, n)) out->sync = s;
  if (out->sync >= 0) return true;
  const adapt_bml_behavior *target = &b->behaviors[k];
  for (int m = 0; m < target->mark_count; m++)
    if (strlen(target->marks[m].id) == n && !strncmp(target->marks[m].id, sync, n)) { out->mark = m; return true; }
  adapt_error_set(err, ADAPT_ERR_FORMAT, "bml: line %d: %s='%s': '%.*s' is not a sync point (start, ready, strokeStart, stroke, strokeEnd, relax, end)%s",
                  line, where, text, (int)n, sync, target->kind == ADAPT_BML_SPEECH ? " nor a mark of that speech" : "");
  return false;
}

static bool resolve_all(reader *r) {
  adapt_bml_block *b = r->b;
  char where[96];
  for (int k = 0; k < b->count; k++) {
    adapt_bml_behavior *bh = &b->behaviors[k];
    for (int s = 0; s < ADAPT_BML_SYNC_COUNT; s++) {
      if (!r->raw[k].text[s][0]) continue;
      snprintf(where, sizeof where, "<%s%s%s%s> %s", KIND_NAMES[bh->kind], bh->id[0] ? " id=\"" : "", bh->id, bh->id[0] ? "\"" : "", SYNC_NAMES[s]);
      if (!resolve(r, r->raw[k].text[s], where, bh->line, &bh->sync[s])) return false;
      if (bh->sync[s].behavior == k) {
        adapt_error_set(r->err, ADAPT_ERR_FORMAT, "bml: line %d: %s refers to the behavior itself", bh->line, where);
        return false;
      }
    }
  }
  for (int i = 0; i < r->sync_count; i++) {
    synchronize *s = &r->sync[i];
    for (int j = 0; j < s->count; j++) {
      /* <sync ref="b:start"/> under <synchronize ref="a:stroke">: b's start is at a's stroke */
      adapt_bml_ref self;
      if (!resolve(r, s->refs[j], "<sync> ref", s->line, &self)) return false;
      if (self.behavior < 0 || self.sync < 0) {
        adapt_error_set(r->err, ADAPT_ERR_FORMAT, "bml: line %d: <sync ref=\"%s\">: must name a behavior's sync point", s->line, s->refs[j]);
        return false;
      }
      adapt_bml_behavior *bh = &b->behaviors[self.behavior];
      if (bh->sync[self.sync].set) {
        adapt_error_set(r->err, ADAPT_ERR_FORMAT, "bml: line %d: <sync ref=\"%s\">: that sync point is already constrained", s->line, s->refs[j]);
        return false;
      }
      if (!resolve(r, s->anchor, "<synchronize> ref", s->line, &bh->sync[self.sync])) return false;
      bh->sync[self.sync].offset -= self.offset;
      if (bh->sync[self.sync].behavior == self.behavior) {
        adapt_error_set(r->err, ADAPT_ERR_FORMAT, "bml: line %d: <synchronize>: a behavior synchronized with itself", s->line);
        return false;
      }
    }
  }
  return true;
}

void adapt_bml_free(adapt_bml_block *block) {
  if (!block) return;
  for (int k = 0; k < block->count; k++) { free(block->behaviors[k].text); free(block->behaviors[k].marks); }
  free(block);
}

adapt_bml_block *adapt_bml_parse(const char *text, size_t n, adapt_error *err) {
  if (n > (1u << 24)) { adapt_error_set(err, ADAPT_ERR_INVALID, "bml: a block of %zu bytes is too large", n); return NULL; }
  reader *r = calloc(1, sizeof *r);
  adapt_bml_block *b = calloc(1, sizeof *b);
  if (!r || !b) { free(r); free(b); adapt_error_set(err, ADAPT_ERR_NOMEM, "bml: out of memory"); return NULL; }
  r->b = b;
  r->err = err;
  r->current = -1;
  r->parser = XML_ParserCreateNS(NULL, ' ');
  if (!r->parser) { free(r); free(b); adapt_error_set(err, ADAPT_ERR_NOMEM, "bml: out of memory"); return NULL; }
  XML_SetUserData(r->parser, r);
  XML_SetElementHandler(r->parser, on_start, on_end);
  XML_SetCharacterDataHandler(r->parser, on_text);
  bool ok = XML_Parse(r->parser, text, (int)n, 1) == XML_STATUS_OK && !r->failed;
  if (!ok && !r->failed)
    adapt_error_set(err, ADAPT_ERR_FORMAT, "bml: line %lu: %s", (unsigned long)XML_GetCurrentLineNumber(r->parser),
                    XML_ErrorString(XML_GetErrorCode(r->parser)));
  if (ok && !b->id[0]) { ok = false; adapt_error_set(err, ADAPT_ERR_FORMAT, "bml: line 1: <bml>: the block needs an id"); }
  if (ok) ok = resolve_all(r);
  XML_ParserFree(r->parser);
  free(r);
  if (!ok) { adapt_bml_free(b); return NULL; }
  return b;
}

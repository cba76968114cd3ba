/*
** adapt_rig.c -- rig profiles (cJSON), what a file leaves unsaid, and the
** normalized model.
*/
#include "io/adapt_rig.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cJSON.h>

#include "core/adapt_analysis.h"
#include "core/adapt_pose.h"

static const char *const role_names[ADAPT_ROLE_COUNT] = {"walk", "run", "idle"};

const char *adapt_clip_role_name(adapt_clip_role r) { return r >= 0 && r < ADAPT_ROLE_COUNT ? role_names[r] : "?"; }

/* ---- reading -------------------------------------------------------------- */

static bool parse_axis(const char *s, adapt_vec3 *out) {
  if (!s || (s[0] != '+' && s[0] != '-') || !s[1] || s[2]) return false;
  float sign = s[0] == '-' ? -1.0f : 1.0f;
  switch (tolower((unsigned char)s[1])) {
  case 'x': *out = adapt_v3(sign, 0, 0); return true;
  case 'y': *out = adapt_v3(0, sign, 0); return true;
  case 'z': *out = adapt_v3(0, 0, sign); return true;
  default: return false;
  }
}

static bool name_pair(const cJSON *v, const char *key, char out[2][ADAPT_NAME_MAX], const char *source, adapt_error *err) {
  if (!cJSON_IsObject(v)) { adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"%s\" must be an object {\"left\": joint, \"right\": joint}", source, key); return false; }
  const cJSON *e;
  cJSON_ArrayForEach(e, v) {
    int side = !strcmp(e->string, "left") ? 0 : !strcmp(e->string, "right") ? 1 : -1;
    if (side < 0 || !cJSON_IsString(e) || !e->valuestring[0] || strlen(e->valuestring) >= ADAPT_NAME_MAX) {
      adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"%s\".\"%s\": keys are \"left\" and \"right\", each a joint name", source, key, e->string);
      return false;
    }
    snprintf(out[side], ADAPT_NAME_MAX, "%s", e->valuestring);
  }
  return true;
}

bool adapt_rig_profile_parse(const char *text, const char *source, adapt_rig_profile *p, adapt_error *err) {
  memset(p, 0, sizeof *p);
  cJSON *doc = cJSON_Parse(text ? text : "");
  if (!cJSON_IsObject(doc)) {
    const char *at = cJSON_GetErrorPtr();
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: not a JSON object%s%.30s", source, at ? " near: " : "", at ? at : "");
    cJSON_Delete(doc);
    return false;
  }
  bool ok = true;
  const cJSON *v;
  cJSON_ArrayForEach(v, doc) {
    const char *k = v->string;
    if (!strcmp(k, "tags")) {
      if (!cJSON_IsObject(v)) { adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"tags\" must be an object of joint: tag", source); ok = false; break; }
      const cJSON *e;
      cJSON_ArrayForEach(e, v) {
        adapt_part part = cJSON_IsString(e) ? adapt_part_parse(e->valuestring) : ADAPT_PART_NONE;
        if (part == ADAPT_PART_NONE && !(cJSON_IsString(e) && !strcmp(e->valuestring, "none"))) {
          adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"tags\".\"%s\": '%s' is not a tag (root, spine, head, arm.l, arm.r, hand.l, hand.r, leg.l, leg.r, foot.l, foot.r, none)",
                          source, e->string, cJSON_IsString(e) ? e->valuestring : "(not a string)");
          ok = false;
          break;
        }
        if (p->tag_count == ADAPT_RIG_MAX_TAGS || strlen(e->string) >= ADAPT_NAME_MAX || !e->string[0]) {
          adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"tags\": at most %d, each a joint name or index", source, ADAPT_RIG_MAX_TAGS);
          ok = false;
          break;
        }
        char *end;
        long index = strtol(e->string, &end, 10);
        p->tags[p->tag_count].index = *end == '\0' && index >= 0 && index < ADAPT_MAX_JOINTS ? (int)index : -1;
        snprintf(p->tags[p->tag_count].joint, ADAPT_NAME_MAX, "%s", e->string);
        p->tags[p->tag_count++].part = part;
      }
      if (!ok) break;
    } else if (!strcmp(k, "up") || !strcmp(k, "forward")) {
      adapt_vec3 axis;
      if (!cJSON_IsString(v) || !parse_axis(v->valuestring, &axis)) {
        adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"%s\" is an axis: \"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\"", source, k);
        ok = false;
        break;
      }
      if (k[0] == 'u') { p->up = axis; p->has_up = true; }
      else { p->forward = axis; p->has_forward = true; }
    } else if (!strcmp(k, "scale") || !strcmp(k, "height")) {
      double x = cJSON_IsNumber(v) ? v->valuedouble : -1;
      double lo = k[0] == 's' ? 1e-4 : 0.01, hi = k[0] == 's' ? 1e4 : 100;
      if (!(x >= lo && x <= hi)) {
        adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"%s\" is a number from %g to %g%s", source, k, lo, hi, k[0] == 'h' ? " (metres)" : "");
        ok = false;
        break;
      }
      if (k[0] == 's') p->scale = (float)x;
      else p->height = (float)x;
    } else if (!strcmp(k, "feet") || !strcmp(k, "hands")) {
      if (!name_pair(v, k, k[0] == 'f' ? p->feet : p->hands, source, err)) { ok = false; break; }
    } else if (!strcmp(k, "clips")) {
      if (!cJSON_IsObject(v)) { adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"clips\" must be an object of role: clip", source); ok = false; break; }
      const cJSON *e;
      cJSON_ArrayForEach(e, v) {
        int r = 0;
        while (r < ADAPT_ROLE_COUNT && strcmp(e->string, role_names[r])) r++;
        if (r == ADAPT_ROLE_COUNT || !cJSON_IsString(e) || !e->valuestring[0] || strlen(e->valuestring) >= ADAPT_NAME_MAX) {
          adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"clips\".\"%s\": roles are walk, run and idle, each a clip name", source, e->string);
          ok = false;
          break;
        }
        snprintf(p->clips[r], ADAPT_NAME_MAX, "%s", e->valuestring);
      }
      if (!ok) break;
    } else if (k[0] == '_' || !strcmp(k, "comment")) {
      /* notes for the reader */
    } else {
      adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: unknown key \"%s\" (tags, up, forward, scale, height, feet, hands, clips)", source, k);
      ok = false;
      break;
    }
  }
  if (ok && p->scale > 0 && p->height > 0) {
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: give \"scale\" or \"height\", not both", source);
    ok = false;
  }
  if (ok && p->has_up && p->has_forward && fabsf(adapt_v3_dot(p->up, p->forward)) > 0.5f) {
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: \"forward\" must be across \"up\", not along it", source);
    ok = false;
  }
  cJSON_Delete(doc);
  return ok;
}

bool adapt_rig_profile_load(const char *path, adapt_rig_profile *p, adapt_error *err) {
  FILE *f = fopen(path, "rb");
  if (!f) { adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot open: %s", path, strerror(errno)); return false; }
  char *text = malloc(65537);
  size_t n = text ? fread(text, 1, 65536, f) : 0;
  bool more = text && fgetc(f) != EOF;
  fclose(f);
  if (!text || more) { free(text); adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: a rig profile is at most 64 KB", path); return false; }
  text[n] = '\0';
  bool ok = adapt_rig_profile_parse(text, path, p, err);
  free(text);
  return ok;
}

/* ---- inference ------------------------------------------------------------- */

static int joint_of(const adapt_skeleton *s, const char *name, int index) {
  if (index >= 0) return index < s->joint_count ? index : -1;
  return adapt_skeleton_find(s, name);
}

/* The tag each joint gets: the skeleton's, with the profile's overrides and
** feet and hands, and what they pass down to joints whose names say nothing. */
static bool profile_parts(const adapt_skeleton *s, const adapt_rig_profile *p, uint8_t *parts, adapt_error *err) {
  int n = s->joint_count;
  adapt_part set[ADAPT_MAX_JOINTS];
  for (int j = 0; j < n; j++) set[j] = ADAPT_PART_COUNT; /* none given */
  if (p) {
    for (int k = 0; k < p->tag_count; k++) {
      int j = joint_of(s, p->tags[k].joint, p->tags[k].index);
      if (j < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "rig profile: \"tags\": no joint '%s' (%d joints)", p->tags[k].joint, n); return false; }
      set[j] = p->tags[k].part;
    }
    const char (*pairs[2])[ADAPT_NAME_MAX] = {p->feet, p->hands};
    static const adapt_part tag[2][2] = {{ADAPT_PART_FOOT_L, ADAPT_PART_FOOT_R}, {ADAPT_PART_HAND_L, ADAPT_PART_HAND_R}};
    for (int w = 0; w < 2; w++)
      for (int side = 0; side < 2; side++) {
        if (!pairs[w][side][0]) continue;
        int j = adapt_skeleton_find(s, pairs[w][side]);
        if (j < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "rig profile: \"%s\": no joint '%s'", w ? "hands" : "feet", pairs[w][side]); return false; }
        set[j] = tag[w][side];
      }
  }
  for (int j = 0; j < n; j++) {
    if (set[j] != ADAPT_PART_COUNT) { parts[j] = (uint8_t)set[j]; continue; }
    adapt_part own = adapt_part_from_name(s->names[j]);
    bool given_above = false; /* below a joint the profile tagged, a name that says nothing inherits */
    for (int a = s->parents[j]; a >= 0 && !given_above; a = s->parents[a]) given_above = set[a] != ADAPT_PART_COUNT;
    if (given_above && own == ADAPT_PART_NONE) parts[j] = parts[s->parents[j]];
    else parts[j] = s->parts[j];
  }
  return true;
}

/* Rest pose in model space (root_matrix applied). */
static void rest_model(const adapt_skeleton *s, adapt_xform *model) {
  adapt_xform local[ADAPT_MAX_JOINTS];
  adapt_pose_rest(s, local);
  adapt_l2m_job job = {s, local, model, NULL};
  adapt_l2m_run(&job);
}

/* Where each joint stands in the bind pose (the pose the meshes were bound
** in: inverse bind matrices inverted, a T- or A-pose in most files, and
** symmetric where a rest pose or a first frame may not be), else its rest. */
static void bind_pose(const adapt_model *m, const adapt_xform *rest, adapt_vec3 *out) {
  const adapt_skeleton *s = m->skeleton;
  bool got[ADAPT_MAX_JOINTS] = {false};
  for (int j = 0; j < s->joint_count; j++) out[j] = rest[j].t;
  adapt_xform local[ADAPT_MAX_JOINTS];
  static float mats[ADAPT_MAX_JOINTS][16];
  adapt_pose_rest(s, local);
  adapt_l2m_job job = {s, local, NULL, mats};
  adapt_l2m_run(&job);
  for (int k = 0; k < m->skin_count; k++) {
    const adapt_skin *skin = &m->skins[k];
    /* the skin's space in the model's, as its top joint places it at rest
       (root turns and unit scales live there) */
    int top = -1;
    for (int i = 0; i < skin->joint_count; i++)
      if (skin->joints[i] >= 0 && skin->joints[i] < s->joint_count &&
          (top < 0 || adapt_skeleton_depth(s, skin->joints[i]) < adapt_skeleton_depth(s, skin->joints[top])))
        top = i;
    if (top < 0) continue;
    float place[16];
    adapt_m4_mul(place, mats[skin->joints[top]], skin->inverse_bind[top]);
    for (int i = 0; i < skin->joint_count; i++) {
      int j = skin->joints[i];
      float inv[16];
      if (j < 0 || j >= s->joint_count || got[j] || !adapt_m4_invert(inv, skin->inverse_bind[i])) continue;
      out[j] = adapt_m4_point(place, adapt_v3(inv[12], inv[13], inv[14]));
      got[j] = true;
    }
  }
}

/* The box round the meshes as the rest pose shows them (skinned vertices
** through their joints' rest matrices and inverse binds: a skin may bind
** vertices in other units than the skeleton's), or round the joints when
** there are no meshes. */
static void rest_bounds(const adapt_model *m, adapt_vec3 *lo, adapt_vec3 *hi) {
  const adapt_skeleton *s = m->skeleton;
  adapt_xform local[ADAPT_MAX_JOINTS];
  static float mats[ADAPT_MAX_JOINTS][16];
  adapt_pose_rest(s, local);
  adapt_l2m_job job = {s, local, NULL, mats};
  adapt_l2m_run(&job);
  *lo = adapt_v3(1e30f, 1e30f, 1e30f);
  *hi = adapt_v3(-1e30f, -1e30f, -1e30f);
  for (int k = 0; k < m->mesh_count; k++) {
    const adapt_mesh *mesh = &m->meshes[k];
    const adapt_skin *skin = mesh->skin >= 0 && mesh->skin < m->skin_count ? &m->skins[mesh->skin] : NULL;
    for (int v = 0; v < mesh->vertex_count; v++) {
      const adapt_vertex *x = &mesh->vertices[v];
      adapt_vec3 p = adapt_v3(x->pos[0], x->pos[1], x->pos[2]), q = p;
      if (skin) {
        q = adapt_v3(0, 0, 0);
        for (int i = 0; i < 4; i++) {
          int jk = x->joints[i];
          if (x->weights[i] <= 0 || jk >= skin->joint_count || skin->joints[jk] < 0 || skin->joints[jk] >= s->joint_count) continue;
          float sm[16];
          adapt_m4_mul(sm, mats[skin->joints[jk]], skin->inverse_bind[jk]);
          q = adapt_v3_add(q, adapt_v3_scale(adapt_m4_point(sm, p), x->weights[i]));
        }
      }
      if (!isfinite(q.x) || !isfinite(q.y) || !isfinite(q.z)) continue; /* a singular or broken bind says nothing of the size */
      *lo = adapt_v3(fminf(lo->x, q.x), fminf(lo->y, q.y), fminf(lo->z, q.z));
      *hi = adapt_v3(fmaxf(hi->x, q.x), fmaxf(hi->y, q.y), fmaxf(hi->z, q.z));
    }
  }
  if (lo->x > hi->x)
    for (int j = 0; j < s->joint_count; j++) {
      adapt_vec3 q = adapt_v3(mats[j][12], mats[j][13], mats[j][14]);
      *lo = adapt_v3(fminf(lo->x, q.x), fminf(lo->y, q.y), fminf(lo->z, q.z));
      *hi = adapt_v3(fmaxf(hi->x, q.x), fmaxf(hi->y, q.y), fmaxf(hi->z, q.z));
    }
}

/* The left side's joints' mean less the right's, over the tags in l and r. */
static bool left_of(const adapt_skeleton *s, const uint8_t *parts, const adapt_vec3 *at, const adapt_part *l, const adapt_part *r, int count, adapt_vec3 *out) {
  adapt_vec3 sum[2] = {adapt_v3(0, 0, 0), adapt_v3(0, 0, 0)};
  int n[2] = {0, 0};
  for (int j = 0; j < s->joint_count; j++)
    for (int k = 0; k < count; k++) {
      int side = parts[j] == l[k] ? 0 : parts[j] == r[k] ? 1 : -1;
      if (side >= 0) { sum[side] = adapt_v3_add(sum[side], at[j]); n[side]++; }
    }
  if (!n[0] || !n[1]) return false;
  *out = adapt_v3_sub(adapt_v3_scale(sum[0], 1.0f / (float)n[0]), adapt_v3_scale(sum[1], 1.0f / (float)n[1]));
  return true;
}

static adapt_vec3 snap_axis(adapt_vec3 v) {
  float ax = fabsf(v.x), ay = fabsf(v.y), az = fabsf(v.z);
  if (ax >= ay && ax >= az) return adapt_v3(v.x < 0 ? -1.0f : 1.0f, 0, 0);
  if (ay >= az) return adapt_v3(0, v.y < 0 ? -1.0f : 1.0f, 0);
  return adapt_v3(0, 0, v.z < 0 ? -1.0f : 1.0f);
}

bool adapt_rig_infer(const adapt_model *m, const adapt_rig_profile *p, adapt_rig_report *r, adapt_error *err) {
  memset(r, 0, sizeof *r);
  for (int k = 0; k < ADAPT_ROLE_COUNT; k++) r->role_clip[k] = -1;
  const adapt_skeleton *s = m->skeleton;
  if (!s) { adapt_error_set(err, ADAPT_ERR_INVALID, "%s: no skeleton", m->path); return false; }
  uint8_t parts[ADAPT_MAX_JOINTS];
  if (!profile_parts(s, p, parts, err)) return false;
  adapt_xform model[ADAPT_MAX_JOINTS];
  rest_model(s, model);
  /* which tags there are */
  bool have[ADAPT_PART_COUNT] = {false};
  for (int j = 0; j < s->joint_count; j++) have[parts[j]] = true;
  static const adapt_part wanted[] = {ADAPT_PART_HEAD, ADAPT_PART_HAND_L, ADAPT_PART_HAND_R, ADAPT_PART_FOOT_L, ADAPT_PART_FOOT_R};
  for (size_t k = 0; k < sizeof wanted / sizeof wanted[0]; k++)
    if (!have[wanted[k]]) {
      size_t len = strlen(r->missing);
      snprintf(r->missing + len, sizeof r->missing - len, "%s%s", len ? " " : "", adapt_part_name(wanted[k]));
    }
  bool tagged = have[ADAPT_PART_HEAD] && have[ADAPT_PART_FOOT_L] && have[ADAPT_PART_FOOT_R];
  /* up */
  r->up = p && p->has_up ? p->up : adapt_v3(0, 1, 0);
  /* height along up, as the rest pose shows the meshes */
  adapt_vec3 b0, b1;
  rest_bounds(m, &b0, &b1);
  float lo = 1e30f, hi = -1e30f;
  for (int k = 0; k < 8; k++) {
    float h = adapt_v3_dot(adapt_v3(k & 1 ? b1.x : b0.x, k & 2 ? b1.y : b0.y, k & 4 ? b1.z : b0.z), r->up);
    lo = fminf(lo, h); hi = fmaxf(hi, h);
  }
  r->height = hi > lo ? hi - lo : 0;
  /* forward: across the line from the character's right to its left, in the bind pose */
  adapt_vec3 bound[ADAPT_MAX_JOINTS];
  bind_pose(m, model, bound);
  static const adapt_part ls[4] = {ADAPT_PART_LEG_L, ADAPT_PART_FOOT_L, ADAPT_PART_ARM_L, ADAPT_PART_HAND_L};
  static const adapt_part rs[4] = {ADAPT_PART_LEG_R, ADAPT_PART_FOOT_R, ADAPT_PART_ARM_R, ADAPT_PART_HAND_R};
  r->forward_from = NULL;
  adapt_vec3 left;
  if (p && p->has_forward) { r->forward = p->forward; r->forward_from = "profile"; }
  else if (left_of(s, parts, bound, ls, rs, 4, &left)) {
    left = adapt_v3_sub(left, adapt_v3_scale(r->up, adapt_v3_dot(left, r->up)));
    if (adapt_v3_length(left) > 0.01f * fmaxf(r->height, 1e-6f)) {
      r->forward = snap_axis(adapt_v3_cross(left, r->up)); /* facing +z with +y up, the left is +x */
      r->forward_from = "its left and right in the bind pose";
    }
  }
  /* roles, and the walk's travel when the sides gave nothing */
  for (int k = 0; k < ADAPT_ROLE_COUNT; k++) {
    if (!p || !p->clips[k][0]) continue;
    r->role_clip[k] = adapt_model_find_clip_index(m, p->clips[k]);
    if (r->role_clip[k] < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "rig profile: \"clips\".\"%s\": no clip '%s'", role_names[k], p->clips[k]); return false; }
  }
  static char from_clip[96];
  for (int pass = 0; pass < 2 && !r->forward_from && m->analysis; pass++)
    for (int c = 0; c < m->clip_count && !r->forward_from; c++) {
      bool walkish = r->role_clip[ADAPT_ROLE_WALK] == c || (pass == 1 && (strstr(m->clips[c]->name, "alk") || strstr(m->clips[c]->name, "un")));
      if (!walkish || !m->clips[c]->has_root_motion) continue;
      adapt_vec3 v = m->analysis[c].velocity;
      v = adapt_v3_sub(v, adapt_v3_scale(r->up, adapt_v3_dot(v, r->up)));
      if (adapt_v3_length(v) < 0.05f * fmaxf(r->height, 1e-3f)) continue;
      r->forward = snap_axis(v);
      snprintf(from_clip, sizeof from_clip, "the clip %.60s", m->clips[c]->name);
      r->forward_from = from_clip;
    }
  if (!r->forward_from) {
    r->forward = fabsf(r->up.z) > 0.5f ? adapt_v3(0, -1, 0) : adapt_v3(0, 0, 1);
    r->forward_from = "default";
  }
  /* a humanoid: head and feet, and taller than it is long (a fox has both) */
  float f0 = 1e30f, f1 = -1e30f, u0 = 1e30f, u1 = -1e30f;
  for (int j = 0; j < s->joint_count; j++) {
    float f = adapt_v3_dot(model[j].t, r->forward), u = adapt_v3_dot(model[j].t, r->up);
    f0 = fminf(f0, f); f1 = fmaxf(f1, f); u0 = fminf(u0, u); u1 = fmaxf(u1, u);
  }
  r->humanoid = tagged && u1 - u0 > f1 - f0;
  /* scale */
  if (p && p->scale > 0) { r->scale = p->scale; r->scale_from = "profile scale"; }
  else if (p && p->height > 0 && r->height > 0) { r->scale = p->height / r->height; r->scale_from = "profile height"; }
  else if (r->humanoid && r->height > 0 && (r->height < 1.0f || r->height > 2.3f)) { r->scale = 1.75f / r->height; r->scale_from = "a humanoid outside 1-2.3 m, made 1.75 m"; }
  else if (!r->humanoid && r->height > 10.0f) { r->scale = 0.01f; r->scale_from = "over 10 units tall: centimetres"; }
  else { r->scale = 1.0f; r->scale_from = "as it is"; }
  return true;
}

/* ---- the normalized model -------------------------------------------------- */

/* The rotation taking the file's up to +y and its forward to +z. */
static adapt_quat file_to_standard(const adapt_rig_report *r) {
  adapt_vec3 up = adapt_v3_normalize(r->up), fw = adapt_v3_normalize(adapt_v3_sub(r->forward, adapt_v3_scale(up, adapt_v3_dot(r->forward, up))));
  adapt_vec3 left = adapt_v3_cross(up, fw);
  /* the matrix whose rows are left, up and forward takes them to x, y and z
     (column-major: row i, column j at [j * 4 + i]) */
  const adapt_vec3 rows[3] = {left, up, fw};
  float mtx[16] = {0};
  for (int i = 0; i < 3; i++) {
    mtx[0 * 4 + i] = rows[i].x;
    mtx[1 * 4 + i] = rows[i].y;
    mtx[2 * 4 + i] = rows[i].z;
  }
  mtx[15] = 1;
  return adapt_m4_rotation(mtx);
}

bool adapt_rig_changes(const adapt_model *m, const adapt_rig_profile *p, const adapt_rig_report *r) {
  adapt_quat q = file_to_standard(r);
  const float *rm = m->skeleton->root_matrix;
  bool turned = fabsf(q.w) < 0.99999f;
  for (int c = 0; c < 3; c++) /* a scale in the roots' parent space is put into the joints */
    turned = turned || fabsf(sqrtf(rm[c * 4] * rm[c * 4] + rm[c * 4 + 1] * rm[c * 4 + 1] + rm[c * 4 + 2] * rm[c * 4 + 2]) - 1.0f) > 1e-4f;
  bool scaled = fabsf(r->scale - 1.0f) > 1e-6f;
  bool tags = p && (p->tag_count || p->feet[0][0] || p->feet[1][0] || p->hands[0][0] || p->hands[1][0]);
  bool roles = false;
  for (int k = 0; k < ADAPT_ROLE_COUNT; k++) roles = roles || r->role_clip[k] >= 0;
  return turned || scaled || tags || roles;
}

typedef struct folding { const adapt_skeleton *s; adapt_xform fold; } folding;

/* A root joint's keys moved by the fold: rotations turned, translations
** turned and moved (cubic tangents turned only). */
static void fold_root(const adapt_track *t, float *values, size_t count, void *ud) {
  const folding *f = ud;
  if (f->s->parents[t->joint] >= 0) return;
  bool rot = t->channel != ADAPT_CHANNEL_TRANSLATION, cubic = t->interp == ADAPT_INTERP_CUBIC;
  size_t comps = rot ? 4 : 3;
  for (size_t v = 0; v < count; v += comps) {
    float *x = values + v;
    if (rot) {
      adapt_quat q = adapt_q_mul(f->fold.r, adapt_q(x[0], x[1], x[2], x[3]));
      x[0] = q.x; x[1] = q.y; x[2] = q.z; x[3] = q.w;
    } else {
      adapt_vec3 p = adapt_q_rotate(f->fold.r, adapt_v3(x[0], x[1], x[2]));
      if (!cubic || (v / comps) % 3 == 1) p = adapt_v3_add(p, f->fold.t); /* in, value, out: only the value moves */
      x[0] = p.x; x[1] = p.y; x[2] = p.z;
    }
  }
}

/* c with its root joints' keys moved by fold, on skeleton s; in place when
** it had no travel and has none turned either (a Z-up armature's travel was
** in its y, where the clip could not see it). */
static adapt_clip *folded_clip(const adapt_clip *c, const adapt_skeleton *s, adapt_xform fold, adapt_error *err) {
  folding f = {s, fold};
  adapt_vec3 travel = adapt_q_rotate(fold.r, adapt_v3_sub(c->root_end, c->root_start));
  bool in_place = !c->has_root_motion && !(c->root_joint >= 0 && sqrtf(travel.x * travel.x + travel.z * travel.z) > 0.01f);
  return adapt_clip_edited(c, s, fold_root, &f, in_place, err);
}

adapt_model *adapt_rig_normalized(const adapt_model *m, const adapt_rig_profile *p, const adapt_rig_report *r, adapt_error *err) {
  const adapt_skeleton *s = m->skeleton;
  uint8_t parts[ADAPT_MAX_JOINTS];
  if (!profile_parts(s, p, parts, err)) return NULL;
  /* turned: the roots' parent space rotated, static meshes with it. A
     scale in the roots' parent space (a file whose skeleton is in other
     units than its scene: RobotExpressive's) is taken out of it and put into
     the joints (sigma), so bone lengths are the metres they are drawn at */
  adapt_quat q = file_to_standard(r);
  const float *rm = s->root_matrix;
  float sigma = 0;
  for (int c = 0; c < 3; c++) sigma += sqrtf(rm[c * 4] * rm[c * 4] + rm[c * 4 + 1] * rm[c * 4 + 1] + rm[c * 4 + 2] * rm[c * 4 + 2]) / 3.0f;
  if (!(sigma > 1e-6f)) sigma = 1;
  float rot[16], unit[16], root[16];
  memcpy(unit, rm, sizeof unit);
  for (int c = 0; c < 3; c++) for (int k = 0; k < 3; k++) unit[c * 4 + k] /= sigma;
  for (int k = 12; k < 15; k++) unit[k] /= sigma; /* scaled back up by sigma below */
  adapt_m4_from_trs(rot, adapt_v3(0, 0, 0), q, adapt_v3(1, 1, 1));
  adapt_m4_mul(root, rot, unit);
  /* ...and then folded into the root joints, their rest and their clips'
     keys, so the roots' parent space is the model's: root motion is the x
     and z of the root's translation (a Z-up armature put travel in y) */
  adapt_xform fold = {adapt_v3(root[12], root[13], root[14]), adapt_m4_rotation(root)};
  float identity[16];
  adapt_m4_identity(identity);
  int n = s->joint_count;
  int parents[ADAPT_MAX_JOINTS];
  const char *names[ADAPT_MAX_JOINTS];
  adapt_part_override ov[ADAPT_MAX_JOINTS];
  adapt_xform rest[ADAPT_MAX_JOINTS];
  for (int j = 0; j < n; j++) {
    parents[j] = s->parents[j];
    names[j] = s->names[j];
    ov[j] = (adapt_part_override){s->names[j], (adapt_part)parts[j]};
    rest[j] = parents[j] < 0 ? adapt_xform_mul(fold, s->rest[j]) : s->rest[j];
  }
  adapt_skeleton_desc d = {n, parents, names, rest, s->rest_scale, identity, ov, n};
  adapt_skeleton *turned = adapt_skeleton_make(&d, err);
  if (!turned) return NULL;
  /* a shallow view of m with the turned skeleton and clips, scaled into a real copy */
  adapt_model view = *m;
  view.skeleton = turned;
  adapt_mesh *meshes = calloc((size_t)m->mesh_count + 1, sizeof *meshes);
  adapt_clip **clips = calloc((size_t)m->clip_count + 1, sizeof *clips);
  adapt_model *out = NULL;
  if (!meshes || !clips) { adapt_error_set(err, ADAPT_ERR_NOMEM, "rig: out of memory"); goto done; }
  for (int c = 0; c < m->clip_count; c++)
    if (!(clips[c] = folded_clip(m->clips[c], turned, fold, err))) goto done;
  view.clips = clips;
  adapt_vec3 lo = adapt_v3(1e30f, 1e30f, 1e30f), hi = adapt_v3(-1e30f, -1e30f, -1e30f);
  for (int k = 0; k < m->mesh_count; k++) {
    meshes[k] = m->meshes[k];
    meshes[k].vertices = malloc(sizeof(adapt_vertex) * (size_t)(m->meshes[k].vertex_count + 1));
    if (!meshes[k].vertices) { adapt_error_set(err, ADAPT_ERR_NOMEM, "rig: out of memory"); goto done; }
    memcpy(meshes[k].vertices, m->meshes[k].vertices, sizeof(adapt_vertex) * (size_t)m->meshes[k].vertex_count);
    for (int v = 0; v < meshes[k].vertex_count; v++) {
      adapt_vertex *x = &meshes[k].vertices[v];
      adapt_vec3 pos = adapt_v3(x->pos[0], x->pos[1], x->pos[2]);
      /* static meshes are in model space: turned; skinned ones follow the joints,
         but their bind pose sits in the roots' parent space for the bounds */
      pos = adapt_v3_scale(adapt_q_rotate(q, pos), 1.0f / sigma);
      if (meshes[k].skin < 0) {
        adapt_vec3 nr = adapt_q_rotate(q, adapt_v3(x->normal[0], x->normal[1], x->normal[2]));
        x->pos[0] = pos.x; x->pos[1] = pos.y; x->pos[2] = pos.z;
        x->normal[0] = nr.x; x->normal[1] = nr.y; x->normal[2] = nr.z;
      }
      lo = adapt_v3(fminf(lo.x, pos.x), fminf(lo.y, pos.y), fminf(lo.z, pos.z));
      hi = adapt_v3(fmaxf(hi.x, pos.x), fmaxf(hi.y, pos.y), fmaxf(hi.z, pos.z));
    }
  }
  view.meshes = meshes;
  rest_bounds(&view, &lo, &hi); /* as drawn at rest, turned */
  if (lo.x <= hi.x) { view.bounds_min = lo; view.bounds_max = hi; }
  for (int k = 0; k < ADAPT_ROLE_COUNT; k++) view.role[k] = r->role_clip[k] >= 0 ? r->role_clip[k] + 1 : m->role[k];
  out = adapt_model_scaled(&view, r->scale * sigma, err); /* copies everything, analyses every clip on the turned skeleton */
done:
  for (int k = 0; meshes && k < m->mesh_count; k++) free(meshes[k].vertices);
  free(meshes);
  for (int c = 0; clips && c < m->clip_count; c++) adapt_clip_destroy(clips[c]);
  free(clips);
  adapt_skeleton_destroy(turned);
  return out;
}

/* ---- a starting profile ------------------------------------------------------- */

char *adapt_rig_profile_write(const adapt_model *m, const adapt_rig_report *r) {
  cJSON *doc = cJSON_CreateObject();
  if (!doc) return NULL;
  char axis[3];
  const adapt_vec3 *axes[2] = {&r->up, &r->forward};
  const char *keys[2] = {"up", "forward"};
  cJSON_AddStringToObject(doc, "_about", "A rig profile for adapt: edit what is wrong and keep it beside the model as NAME.rig.json. "
                                         "tags: joint name or index -> root, spine, head, arm.l/r, hand.l/r, leg.l/r, foot.l/r, none.");
  for (int k = 0; k < 2; k++) {
    adapt_vec3 v = *axes[k];
    axis[0] = (v.x + v.y + v.z) < 0 ? '-' : '+';
    axis[1] = fabsf(v.x) > 0.5f ? 'x' : fabsf(v.y) > 0.5f ? 'y' : 'z';
    axis[2] = '\0';
    cJSON_AddStringToObject(doc, keys[k], axis);
  }
  if (fabsf(r->scale - 1.0f) > 1e-6f) cJSON_AddNumberToObject(doc, "scale", (double)r->scale);
  else cJSON_AddNumberToObject(doc, "height", (double)r->height);
  cJSON *tags = cJSON_AddObjectToObject(doc, "tags");
  const adapt_skeleton *s = m->skeleton;
  for (int j = 0; tags && s && j < s->joint_count; j++) cJSON_AddStringToObject(tags, s->names[j], adapt_part_name((adapt_part)s->parts[j]));
  cJSON *clips = cJSON_AddObjectToObject(doc, "clips");
  for (int k = 0; clips && k < ADAPT_ROLE_COUNT; k++) {
    int c = r->role_clip[k];
    for (int i = 0; c < 0 && i < m->clip_count; i++) { /* a first guess by name */
      const char *n = m->clips[i]->name;
      if ((k == ADAPT_ROLE_WALK && (strstr(n, "alk"))) || (k == ADAPT_ROLE_RUN && strstr(n, "un")) || (k == ADAPT_ROLE_IDLE && (strstr(n, "dle") || strstr(n, "urvey"))))
        c = i;
    }
    if (c >= 0) cJSON_AddStringToObject(clips, role_names[k], m->clips[c]->name);
  }
  char *text = cJSON_Print(doc);
  cJSON_Delete(doc);
  return text;
}

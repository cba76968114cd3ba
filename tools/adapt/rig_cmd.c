/*
** rig_cmd.c -- `adapt rig MODEL [--profile P.json] [--write OUT.rig.json]`
**
** Prints what the loader reads and infers about a model (io/adapt_rig.h):
** joints and the tag each gets, the tags it could not find and how to give
** them, up, forward and where forward came from, the height and the scale
** that makes it metres, and each clip with its analysis (travel speed and
** direction, foot contacts) and role. --write saves a starting profile (the
** inferred values, every joint's tag) to edit. Exit 1 when the model or the
** profile cannot be read.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/adapt_gltf.h"
#include "io/adapt_rig.h"

static const char usage[] = "usage: adapt rig MODEL.glb|.gltf [--profile PROFILE.json] [--write OUT.rig.json]\n";

static const char *axis_name(adapt_vec3 v) {
  if (v.x > 0.5f) return "+x";
  if (v.x < -0.5f) return "-x";
  if (v.y > 0.5f) return "+y";
  if (v.y < -0.5f) return "-y";
  return v.z < 0 ? "-z" : "+z";
}

int rig_main(int argc, char **argv) {
  const char *file = NULL, *profile_path = NULL, *write_path = NULL;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) { fputs(usage, stdout); return 0; }
    if (!strcmp(argv[i], "--profile") && i + 1 < argc) profile_path = argv[++i];
    else if (!strcmp(argv[i], "--write") && i + 1 < argc) write_path = argv[++i];
    else if (argv[i][0] == '-') { fprintf(stderr, "adapt rig: unknown option %s\n%s", argv[i], usage); return 2; }
    else if (!file) file = argv[i];
    else { fprintf(stderr, "adapt rig: one model at a time\n%s", usage); return 2; }
  }
  if (!file) { fputs(usage, stderr); return 2; }
  adapt_error err;
  adapt_model *m = adapt_model_load(file, &err);
  if (!m) { fprintf(stderr, "adapt rig: %s\n", err.message); return 1; }
  if (!m->skeleton) { fprintf(stderr, "adapt rig: %s has no skin: a prop or a scene, not a character\n", file); adapt_model_destroy(m); return 1; }
  adapt_rig_profile profile;
  if (!profile_path) { /* the model's own, as the world would take it */
    static char own[600];
    size_t n = strlen(file), stem = n > 4 && !strcmp(file + n - 4, ".glb") ? n - 4 : n > 5 && !strcmp(file + n - 5, ".gltf") ? n - 5 : n;
    snprintf(own, sizeof own, "%.*s.rig.json", (int)stem, file);
    FILE *f = fopen(own, "rb");
    if (f) { fclose(f); profile_path = own; }
  }
  if (profile_path && !adapt_rig_profile_load(profile_path, &profile, &err)) { fprintf(stderr, "adapt rig: %s\n", err.message); adapt_model_destroy(m); return 1; }
  adapt_rig_report r;
  if (!adapt_rig_infer(m, profile_path ? &profile : NULL, &r, &err)) {
    fprintf(stderr, "adapt rig: %s: %s\n", profile_path ? profile_path : file, err.message);
    adapt_model_destroy(m);
    return 1;
  }
  /* the tags as the character will have them */
  adapt_model *n = adapt_rig_normalized(m, profile_path ? &profile : NULL, &r, &err);
  if (!n) { fprintf(stderr, "adapt rig: %s\n", err.message); adapt_model_destroy(m); return 1; }
  const adapt_skeleton *s = n->skeleton;
  printf("model: %s\n", file);
  printf("profile: %s\n", profile_path ? profile_path : "none (everything below is inferred)");
  printf("joints: %d, clips: %d, meshes: %d, textures: %d\n", s->joint_count, n->clip_count, n->mesh_count, n->texture_count);
  if (m->warning[0]) printf("warning: %s\n", m->warning);
  printf("up: %s   forward: %s (from %s)\n", axis_name(r.up), axis_name(r.forward), r.forward_from);
  printf("height: %.3f file units; scale %.4g (%s): stands %.2f m tall\n", (double)r.height, (double)r.scale, r.scale_from, (double)(r.height * r.scale));
  printf("humanoid: %s\n", r.humanoid ? "yes (head and both feet tagged)" : "no");
  printf("tags:\n");
  for (int p = ADAPT_PART_ROOT; p < ADAPT_PART_COUNT; p++) {
    int count = 0;
    char list[200] = "";
    size_t len = 0;
    for (int j = 0; j < s->joint_count; j++)
      if (s->parts[j] == p) {
        if (count < 6 && len < sizeof list - 2) len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", count ? ", " : "", s->names[j]);
        count++;
      }
    printf("  %-7s %3d  %s%s\n", adapt_part_name((adapt_part)p), count, list, count > 6 ? ", ..." : "");
  }
  if (r.missing[0]) {
    printf("not found: %s\n", r.missing);
    printf("  gaze needs head, reach needs hand.l/hand.r, locomotion and foot IK need foot.l/foot.r:\n"
           "  give them in a profile, by joint name or index: {\"tags\": {\"joint7\": \"head\", \"12\": \"hand.l\"}}\n"
           "  (adapt rig %s --write %s.rig.json writes one listing every joint)\n", file, "NAME");
  }
  printf("clips:\n");
  for (int c = 0; c < n->clip_count; c++) {
    const adapt_clip_analysis *a = &n->analysis[c];
    const char *role = "";
    for (int k = 0; k < ADAPT_ROLE_COUNT; k++)
      if (n->role[k] == c + 1) role = adapt_clip_role_name((adapt_clip_role)k);
    float dir = a->speed > 0.05f ? atan2f(a->velocity.x, a->velocity.z) * 180.0f / ADAPT_PI : 0;
    printf("  %-24s %6.3f s  %5.2f m/s", n->clips[c]->name, (double)n->clips[c]->duration, (double)a->speed);
    if (a->speed > 0.05f) printf(" heading %+4.0f deg", (double)dir);
    printf("  feet %s%s", a->has_contact[0] ? "L" : "-", a->has_contact[1] ? "R" : "-");
    if (a->has_contact[0] || a->has_contact[1]) printf(" slide %.3f/%.3f m", (double)a->foot_slide[0], (double)a->foot_slide[1]);
    if (role[0]) printf("  role %s", role);
    printf("\n");
  }
  int status = 0;
  if (write_path) {
    char *text = adapt_rig_profile_write(m, &r);
    FILE *f = text ? fopen(write_path, "wb") : NULL;
    if (!f || fputs(text, f) < 0 || fputc('\n', f) < 0) { fprintf(stderr, "adapt rig: cannot write %s\n", write_path); status = 1; }
    else printf("wrote: %s\n", write_path);
    if (f) fclose(f);
    free(text);
  }
  adapt_model_destroy(n);
  adapt_model_destroy(m);
  return status;
}

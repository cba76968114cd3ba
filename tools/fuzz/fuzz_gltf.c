/* fuzz_gltf.c -- the glTF loader (tinygltf and the shim), .gltf and .glb,
** and what the world does with a rig it loads: the inference, the
** normalised copy and the clip library retargeted onto it. */
#include "fuzz_common.h"
#include "core/adapt_retarget.h"
#include "io/adapt_gltf.h"
#include "io/adapt_rig.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static adapt_model *humanoid;
  if (!humanoid) humanoid = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", NULL);
  /* binary files start with their magic; anything else is read as JSON */
  const char *ext = size >= 4 && memcmp(data, "glTF", 4) == 0 ? "glb" : "gltf";
  const char *path = fuzz_file(data, size, ext);
  if (!path) return 0;
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  adapt_rig_report r;
  if (m && m->skeleton && adapt_rig_infer(m, NULL, &r, &err)) {
    adapt_model *n = adapt_rig_normalized(m, NULL, &r, &err);
    adapt_model *lib = n && humanoid ? adapt_retarget_model(n, humanoid, &err) : NULL;
    adapt_model_destroy(lib);
    adapt_model_destroy(n);
  }
  adapt_model_destroy(m);
  return 0;
}

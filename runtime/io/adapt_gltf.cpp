/*
** adapt_gltf.cpp -- the thin C++ shim over tinygltf behind adapt_model_load.
**
** Everything C++ stays in this file. Every exception is caught at the extern
** "C" edge and turned into an adapt_error; no C++ exception or Lua error
** crosses it. All accessor reads are bounds-checked against their buffers, so
** a malformed file fails with a message instead of reading out of bounds.
**
** What becomes what:
**   - the joints of every skin, plus the nodes between them, form the skeleton
**     (depth-first from the top joint, children in file order);
**   - the transform of the skeleton roots' parent node becomes root_matrix;
**   - animations become clips (translation and rotation channels on skeleton
**     joints; scale and morph-weight channels are ignored);
**   - triangle primitives become meshes: skinned ones keep bind-pose vertices,
**     static ones are baked into scene space with their node transforms;
**   - vertex colour is COLOR_0 times the material's baseColorFactor, and a
**     material's baseColorTexture (embedded, data URI or a file beside the
**     model; decoded by stb_image, at most ADAPT_TEXTURE_MAX_SIDE a side)
**     becomes a model texture with the primitive's TEXCOORD_n; an image that
**     cannot be decoded is left out and named in the model's warning.
** Unnamed animations are called "animation<N>" (N its index in the file).
** An animation whose extras say {"root_motion": false} is in place.
*/
#include <tiny_gltf.h>
#include <stb_image.h>

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

extern "C" {
#include "core/adapt_checked.h"
#include "core/adapt_model.h"
#include "io/adapt_gltf.h"
}
#include "core/adapt_edge.hpp"

namespace {

struct load_error {
  std::string msg;
};

[[noreturn]] void fail(const std::string &m) { throw load_error{m}; }

/* What the image decoder keeps across a file's images. */
struct decoding {
  std::string note;   /* the first image left out, and why */
  size_t bytes = 0;   /* decoded so far */
};

/* All of a file's decoded images together: past it, the rest are left out. */
constexpr size_t MAX_TEXTURE_BYTES = (size_t)256 << 20;

/* Decodes an image to 8-bit RGBA with stb_image, its size read before
** anything is allocated; one it cannot use (or one past the file's texture
** budget) is left empty, the meshes keep their colour, and the first such
** is noted. */
bool decode_image(tinygltf::Image *image, const int index, std::string *, std::string *, int, int, const unsigned char *bytes, int size, void *user) {
  decoding *d = (decoding *)user;
  int w = 0, h = 0, comps = 0;
  std::string why;
  if (!bytes || size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comps)) why = stbi_failure_reason() ? stbi_failure_reason() : "not an image";
  else if (w <= 0 || h <= 0 || w > ADAPT_TEXTURE_MAX_SIDE || h > ADAPT_TEXTURE_MAX_SIDE)
    why = std::to_string(w) + "x" + std::to_string(h) + ", more than " + std::to_string(ADAPT_TEXTURE_MAX_SIDE) + " a side";
  else if (d->bytes + (size_t)w * (size_t)h * 4 > MAX_TEXTURE_BYTES)
    why = "the file's images would take more than " + std::to_string(MAX_TEXTURE_BYTES >> 20) + " MB";
  else {
    unsigned char *px = stbi_load_from_memory(bytes, size, &w, &h, &comps, 4);
    if (!px) why = stbi_failure_reason() ? stbi_failure_reason() : "cannot decode";
    else {
      image->width = w;
      image->height = h;
      image->component = 4;
      image->bits = 8;
      image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
      image->image.assign(px, px + (size_t)w * (size_t)h * 4);
      stbi_image_free(px);
      d->bytes += (size_t)w * (size_t)h * 4;
      return true;
    }
  }
  if (d->note.empty()) d->note = "image " + std::to_string(index) + " left out (" + why + "): drawn without its texture";
  image->image.clear();
  return true;
}

/* The most elements one accessor may have: vertex, index and key counts are
** int in the runtime, and no character needs more. */
constexpr size_t MAX_ELEMENTS = (size_t)1 << 24;

/* Where an accessor's elements are, every number checked before anything is
** allocated or read: indices in range, offset + size and count x stride
** without overflow, the view inside its buffer, the elements inside the view.
** An accessor without a bufferView is all zeros; it may not have more
** elements than `zero_cap` (the most any accessor with data in this file
** could have), so a tiny file cannot ask for gigabytes of zeros. */
struct span {
  const unsigned char *base; /* NULL: all zeros */
  size_t count, stride;
  int csize, comps, type;
  bool normalized;
};

span accessor_span(const tinygltf::Model &m, int index, size_t zero_cap, const char *what) {
  if (index < 0 || index >= (int)m.accessors.size())
    fail(std::string(what) + ": accessor " + std::to_string(index) + " is out of range (the file has " + std::to_string(m.accessors.size()) + ")");
  const tinygltf::Accessor &a = m.accessors[index];
  const std::string acc = std::string(what) + ": accessor " + std::to_string(index);
  span sp = {nullptr, a.count, 0, tinygltf::GetComponentSizeInBytes((uint32_t)a.componentType),
             tinygltf::GetNumComponentsInType((uint32_t)a.type), a.componentType, a.normalized};
  if (sp.csize <= 0 || sp.comps <= 0) fail(acc + " has an unknown type or component type");
  if (a.sparse.isSparse) fail(acc + ": sparse accessors are not supported");
  if (a.count > MAX_ELEMENTS) fail(acc + " has " + std::to_string(a.count) + " elements, more than " + std::to_string(MAX_ELEMENTS));
  if (a.bufferView < 0) {
    if (a.count > zero_cap)
      fail(acc + " has " + std::to_string(a.count) + " elements and no data, more than any accessor with data in the file (" + std::to_string(zero_cap) + ")");
    return sp;
  }
  if (a.bufferView >= (int)m.bufferViews.size()) fail(acc + ": bufferView " + std::to_string(a.bufferView) + " is out of range");
  const tinygltf::BufferView &v = m.bufferViews[a.bufferView];
  if (v.buffer < 0 || v.buffer >= (int)m.buffers.size()) fail(acc + ": buffer " + std::to_string(v.buffer) + " is out of range");
  const tinygltf::Buffer &b = m.buffers[v.buffer];
  int stride = a.ByteStride(v);
  if (stride <= 0) fail(acc + ": bad byteStride");
  sp.stride = (size_t)stride;
  size_t view_end, start, last, end;
  if (!adapt_size_add(v.byteOffset, v.byteLength, &view_end) || view_end > b.data.size())
    fail(acc + ": bufferView " + std::to_string(a.bufferView) + " ends past the end of its buffer");
  if (!adapt_size_add(v.byteOffset, a.byteOffset, &start) || a.byteOffset > v.byteLength)
    fail(acc + ": byteOffset " + std::to_string(a.byteOffset) + " is past the end of its bufferView");
  if (a.count > 0) {
    if (!adapt_size_mul_add(sp.stride, a.count - 1, start, &last) ||
        !adapt_size_mul_add((size_t)sp.csize, (size_t)sp.comps, last, &end) || end > view_end)
      fail(acc + " (" + std::to_string(a.count) + " elements) reads past the end of its buffer");
  }
  sp.base = b.data.data() + start;
  return sp;
}

/* The largest element count an accessor with data could have in `m`: each
** element takes at least a byte of its view. */
size_t zero_cap_of(const tinygltf::Model &m) {
  size_t cap = 0;
  for (const tinygltf::Accessor &a : m.accessors)
    if (a.bufferView >= 0 && a.bufferView < (int)m.bufferViews.size())
      cap = std::max(cap, std::min(a.count, m.bufferViews[a.bufferView].byteLength));
  return cap;
}

/* Reads accessor `index` as floats, `want` components each (the accessor's
** own component count must equal it), applying normalization for integer
** types. Bounds-checked before it allocates. */
std::vector<float> read_floats(const tinygltf::Model &m, int index, int want, size_t zero_cap, const char *what) {
  span sp = accessor_span(m, index, zero_cap, what);
  if (sp.comps != want)
    fail(std::string(what) + ": accessor " + std::to_string(index) + " has " + std::to_string(sp.comps) +
         " components, expected " + std::to_string(want));
  std::vector<float> out(sp.count * (size_t)sp.comps, 0.0f);
  if (!sp.base) return out; /* all zeros, as the spec says */
  for (size_t i = 0; i < sp.count; i++) {
    const unsigned char *e = sp.base + i * sp.stride;
    for (int c = 0; c < sp.comps; c++) {
      const unsigned char *p = e + c * sp.csize;
      float f = 0;
      switch (sp.type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&f, p, 4); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: f = *p; if (sp.normalized) f /= 255.0f; break;
        case TINYGLTF_COMPONENT_TYPE_BYTE: f = (float)(int8_t)*p; if (sp.normalized) f = std::max(f / 127.0f, -1.0f); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t u; std::memcpy(&u, p, 2); f = u; if (sp.normalized) f /= 65535.0f; } break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t s; std::memcpy(&s, p, 2); f = s; if (sp.normalized) f = std::max(f / 32767.0f, -1.0f); } break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); f = (float)u; } break;
        default: fail(std::string(what) + ": unsupported component type " + std::to_string(sp.type));
      }
      if (!std::isfinite(f)) fail(std::string(what) + ": accessor " + std::to_string(index) + " holds a non-finite value");
      out[i * sp.comps + c] = f;
    }
  }
  return out;
}

/* Reads a scalar unsigned-integer accessor exactly (a u32 index above 2^24
** would not survive a float), each value checked against vertex_count. */
std::vector<uint32_t> read_indices(const tinygltf::Model &m, int index, size_t vertex_count, size_t zero_cap, const char *what) {
  span sp = accessor_span(m, index, zero_cap, what);
  if (sp.comps != 1) fail(std::string(what) + ": accessor " + std::to_string(index) + " is not SCALAR");
  std::vector<uint32_t> out(sp.count, 0);
  if (!sp.base) { if (sp.count && !vertex_count) fail(std::string(what) + ": index 0 is past the vertex count"); return out; }
  for (size_t i = 0; i < sp.count; i++) {
    const unsigned char *p = sp.base + i * sp.stride;
    uint32_t u;
    switch (sp.type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: u = *p; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t h; std::memcpy(&h, p, 2); u = h; } break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&u, p, 4); break;
      default: fail(std::string(what) + ": accessor " + std::to_string(index) + " is not unsigned byte, short or int");
    }
    if (u >= vertex_count) fail(std::string(what) + ": index " + std::to_string(u) + " is past the vertex count (" + std::to_string(vertex_count) + ")");
    out[i] = u;
  }
  return out;
}

void node_local_matrix(const tinygltf::Node &n, float out[16]) {
  if (n.matrix.size() == 16) {
    for (int i = 0; i < 16; i++) out[i] = (float)n.matrix[i];
    return;
  }
  adapt_vec3 t = {0, 0, 0}, s = {1, 1, 1};
  adapt_quat r = {0, 0, 0, 1};
  if (n.translation.size() == 3) t = adapt_v3((float)n.translation[0], (float)n.translation[1], (float)n.translation[2]);
  if (n.rotation.size() == 4) r = adapt_q_normalize(adapt_q((float)n.rotation[0], (float)n.rotation[1], (float)n.rotation[2], (float)n.rotation[3]));
  if (n.scale.size() == 3) s = adapt_v3((float)n.scale[0], (float)n.scale[1], (float)n.scale[2]);
  adapt_m4_from_trs(out, t, r, s);
}

struct loader {
  const tinygltf::Model &m;
  std::string file;
  std::vector<int> parent;            /* per node, -1 for none */
  std::vector<std::vector<float>> global; /* per node global matrix */
  std::vector<int> node_to_joint;     /* per node, skeleton index or -1 */
  std::vector<int> joint_node;        /* per joint, node index */
  adapt_model *out;
  size_t zero_cap;                    /* see accessor_span */
  std::vector<int> image_texture;     /* per image, its model texture (-1: none, -2: not yet asked) */
  std::vector<adapt_texture> textures;

  explicit loader(const tinygltf::Model &model, const char *path, adapt_model *o)
      : m(model), file(path), out(o), zero_cap(zero_cap_of(model)) {}

  std::string where(const std::string &s) const { return file + ": " + s; }

  /* Parents, a cycle check and global matrices, each linear in the nodes
  ** and without recursion (a 100k-node chain is a valid file). */
  void build_hierarchy() {
    size_t n = m.nodes.size();
    parent.assign(n, -1);
    for (size_t i = 0; i < n; i++)
      for (int c : m.nodes[i].children) {
        if (c < 0 || c >= (int)n) fail(where("node " + std::to_string(i) + " has child " + std::to_string(c) + ", out of range"));
        if (parent[c] != -1 || c == (int)i) fail(where("node " + std::to_string(c) + " has more than one parent"));
        parent[c] = (int)i;
      }
    /* a cycle would make every walk to the root endless: each node has one
    ** parent, so walking up from every node once, marking the walk, finds
    ** one (0 unseen, 1 on this walk, 2 known to reach a root) */
    std::vector<char> state(n, 0);
    std::vector<int> walk;
    for (size_t i = 0; i < n; i++) {
      walk.clear();
      int p = (int)i;
      while (p >= 0 && state[p] == 0) { state[p] = 1; walk.push_back(p); p = parent[p]; }
      if (p >= 0 && state[p] == 1) fail(where("the node hierarchy has a cycle through node " + std::to_string(p)));
      for (int k : walk) state[k] = 2;
    }
    global.assign(n, std::vector<float>(16));
    std::vector<char> done(n, 0);
    for (size_t i = 0; i < n; i++) {
      walk.clear(); /* up to the first node whose matrix is known, then down */
      for (int q = (int)i; q >= 0 && !done[q]; q = parent[q]) walk.push_back(q);
      for (size_t k = walk.size(); k-- > 0;) {
        int q = walk[k];
        float local[16];
        node_local_matrix(m.nodes[q], local);
        if (parent[q] >= 0) adapt_m4_mul(global[q].data(), global[parent[q]].data(), local);
        else std::memcpy(global[q].data(), local, sizeof local);
        done[q] = 1;
      }
    }
  }

  void build_skeleton() {
    size_t n = m.nodes.size();
    std::vector<char> in(n, 0);
    for (const tinygltf::Skin &s : m.skins)
      for (int j : s.joints) {
        if (j < 0 || j >= (int)n) fail(where("skin '" + s.name + "' names joint node " + std::to_string(j) + ", out of range"));
        in[j] = 1;
      }
    /* include the nodes between two joints so the hierarchy is connected;
    ** a node found to have no joint above it is remembered, so the walks
    ** stay linear (nothing above it can become included later) */
    std::vector<char> none_above(n, 0);
    std::vector<int> chain;
    for (size_t i = 0; i < n; i++) {
      if (!in[i]) continue;
      chain.clear();
      int p = parent[i];
      for (; p >= 0; p = parent[p]) {
        if (in[p]) { for (int c : chain) in[c] = 1; break; }
        if (none_above[p]) break;
        chain.push_back(p);
      }
      if (p < 0 || none_above[p]) for (int c : chain) none_above[c] = 1;
    }
    /* depth-first from the included nodes whose parent is not included */
    node_to_joint.assign(n, -1);
    std::vector<int> roots;
    for (size_t i = 0; i < n; i++)
      if (in[i] && (parent[i] < 0 || !in[parent[i]])) roots.push_back((int)i);
    std::vector<int> parents;
    for (int r : roots) visit(r, -1, in, parents);
    int count = (int)joint_node.size();
    if (count == 0) fail(where("the file's skins name no joints"));
    if (count > ADAPT_MAX_JOINTS) fail(where("the skeleton has " + std::to_string(count) + " joints, more than " + std::to_string(ADAPT_MAX_JOINTS)));

    std::vector<std::string> names(count);
    std::vector<const char *> cnames(count);
    std::vector<adapt_xform> rest(count);
    std::vector<adapt_vec3> scale(count);
    for (int j = 0; j < count; j++) {
      const tinygltf::Node &node = m.nodes[joint_node[j]];
      std::string nm = node.name.empty() ? "joint" + std::to_string(joint_node[j]) : node.name;
      if (nm.size() > ADAPT_NAME_MAX - 1) nm.resize(ADAPT_NAME_MAX - 1);
      for (int k = 0; k < j; k++) /* unique names */
        if (names[k] == nm) { nm = nm.substr(0, ADAPT_NAME_MAX - 8) + "_" + std::to_string(joint_node[j]); k = -1; }
      names[j] = nm;
      float lm[16];
      node_local_matrix(node, lm);
      adapt_m4_decompose(lm, &rest[j].t, &rest[j].r, &scale[j]);
    }
    for (int j = 0; j < count; j++) cnames[j] = names[j].c_str();
    float root_matrix[16];
    int top_parent = parent[joint_node[0]];
    if (top_parent >= 0) std::memcpy(root_matrix, global[top_parent].data(), sizeof root_matrix);
    else adapt_m4_identity(root_matrix);
    adapt_skeleton_desc d = {};
    d.joint_count = count;
    d.parents = parents.data();
    d.names = cnames.data();
    d.rest = rest.data();
    d.rest_scale = scale.data();
    d.root_matrix = root_matrix;
    adapt_error e;
    out->skeleton = adapt_skeleton_make(&d, &e);
    if (!out->skeleton) fail(where(e.message));
  }

  /* Depth-first, children in file order, with a stack of its own. */
  void visit(int root, int root_parent, const std::vector<char> &in, std::vector<int> &parents) {
    std::vector<std::pair<int, int>> stack{{root, root_parent}};
    while (!stack.empty()) {
      auto [node, parent_joint] = stack.back();
      stack.pop_back();
      int j = (int)joint_node.size();
      joint_node.push_back(node);
      parents.push_back(parent_joint);
      node_to_joint[node] = j;
      const std::vector<int> &ch = m.nodes[node].children;
      for (size_t k = ch.size(); k-- > 0;)
        if (in[ch[k]]) stack.push_back({ch[k], j});
    }
  }

  void build_skins() {
    out->skin_count = (int)m.skins.size();
    out->skins = (adapt_skin *)calloc(m.skins.size() ? m.skins.size() : 1, sizeof(adapt_skin));
    if (!out->skins) fail("out of memory");
    for (size_t s = 0; s < m.skins.size(); s++) {
      const tinygltf::Skin &skin = m.skins[s];
      adapt_skin &o = out->skins[s];
      o.joint_count = (int)skin.joints.size();
      o.joints = (int16_t *)calloc(skin.joints.size() + 1, sizeof(int16_t));
      o.inverse_bind = (float(*)[16])calloc(skin.joints.size() + 1, sizeof(float[16]));
      if (!o.joints || !o.inverse_bind) fail("out of memory");
      std::vector<float> ibm;
      if (skin.inverseBindMatrices >= 0) {
        ibm = read_floats(m, skin.inverseBindMatrices, 16, zero_cap, "skin inverseBindMatrices");
        if (ibm.size() < skin.joints.size() * 16) fail(where("skin '" + skin.name + "' has fewer inverse bind matrices than joints"));
      }
      for (size_t k = 0; k < skin.joints.size(); k++) {
        o.joints[k] = (int16_t)node_to_joint[skin.joints[k]];
        if (ibm.empty()) adapt_m4_identity(o.inverse_bind[k]);
        else std::memcpy(o.inverse_bind[k], &ibm[k * 16], sizeof(float[16]));
      }
    }
  }

  void build_clips() {
    if (!out->skeleton) return;
    out->clips = (adapt_clip **)calloc(m.animations.size() + 1, sizeof(adapt_clip *));
    if (!out->clips) fail("out of memory");
    for (size_t a = 0; a < m.animations.size(); a++) {
      const tinygltf::Animation &anim = m.animations[a];
      std::string name = anim.name.empty() ? "animation" + std::to_string(a) : anim.name;
      std::vector<std::vector<float>> times, values;
      std::vector<adapt_track_desc> tracks;
      for (const tinygltf::AnimationChannel &ch : anim.channels) {
        if (ch.target_node < 0 || ch.target_node >= (int)m.nodes.size())
          fail(where("animation '" + name + "': channel targets node " + std::to_string(ch.target_node) + ", out of range"));
        int joint = node_to_joint[ch.target_node];
        bool tr = ch.target_path == "translation", rot = ch.target_path == "rotation";
        if (joint < 0 || (!tr && !rot)) continue;
        if (ch.sampler < 0 || ch.sampler >= (int)anim.samplers.size())
          fail(where("animation '" + name + "': channel uses sampler " + std::to_string(ch.sampler) + ", out of range"));
        const tinygltf::AnimationSampler &smp = anim.samplers[ch.sampler];
        adapt_interp interp;
        if (smp.interpolation.empty() || smp.interpolation == "LINEAR") interp = ADAPT_INTERP_LINEAR;
        else if (smp.interpolation == "STEP") interp = ADAPT_INTERP_STEP;
        else if (smp.interpolation == "CUBICSPLINE") interp = ADAPT_INTERP_CUBIC;
        else fail(where("animation '" + name + "': unknown interpolation '" + smp.interpolation + "'"));
        times.push_back(read_floats(m, smp.input, 1, zero_cap, "animation input"));
        values.push_back(read_floats(m, smp.output, tr ? 3 : 4, zero_cap, "animation output"));
        size_t keys = times.back().size(), per = (size_t)(interp == ADAPT_INTERP_CUBIC ? 3 : 1);
        if (keys == 0) fail(where("animation '" + name + "': a sampler has no keys"));
        if (values.back().size() != keys * per * (tr ? 3 : 4))
          fail(where("animation '" + name + "': sampler output has " + std::to_string(values.back().size() / (tr ? 3 : 4)) +
                     " values for " + std::to_string(keys) + " keys" + (interp == ADAPT_INTERP_CUBIC ? " (CUBICSPLINE needs 3 per key)" : "")));
        adapt_track_desc t = {};
        t.joint = joint;
        t.channel = tr ? ADAPT_CHANNEL_TRANSLATION : ADAPT_CHANNEL_ROTATION;
        t.interp = interp;
        t.key_count = (int)keys;
        tracks.push_back(t);
      }
      for (size_t i = 0; i < tracks.size(); i++) { tracks[i].times = times[i].data(); tracks[i].values = values[i].data(); }
      adapt_clip_desc d = {};
      d.name = name.c_str();
      /* extras {"root_motion": false} marks a clip whose hips travel is pose (ADAPT's own assets) */
      if (anim.extras.IsObject() && anim.extras.Has("root_motion") && anim.extras.Get("root_motion").IsBool())
        d.in_place = !anim.extras.Get("root_motion").Get<bool>();
      d.skeleton = out->skeleton;
      d.track_count = (int)tracks.size();
      d.tracks = tracks.data();
      adapt_error e;
      adapt_clip *clip = adapt_clip_make(&d, &e);
      if (!clip) fail(where(e.message));
      out->clips[out->clip_count++] = clip;
    }
    out->analysis = (adapt_clip_analysis *)calloc((size_t)out->clip_count + 1, sizeof(adapt_clip_analysis));
    if (!out->analysis) fail("out of memory");
    for (int i = 0; i < out->clip_count; i++) adapt_clip_analyze(out->clips[i], out->skeleton, 0, &out->analysis[i]);
  }

  void build_meshes() {
    /* one mesh per triangle primitive per node that uses a mesh */
    std::vector<adapt_mesh> meshes;
    try {
      for (size_t ni = 0; ni < m.nodes.size(); ni++) {
        const tinygltf::Node &node = m.nodes[ni];
        if (node.mesh < 0) continue;
        if (node.mesh >= (int)m.meshes.size()) fail(where("node " + std::to_string(ni) + " uses mesh " + std::to_string(node.mesh) + ", out of range"));
        if (node.skin >= (int)m.skins.size()) fail(where("node " + std::to_string(ni) + " uses skin " + std::to_string(node.skin) + ", out of range"));
        const tinygltf::Mesh &mesh = m.meshes[node.mesh];
        for (const tinygltf::Primitive &prim : mesh.primitives) {
          if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
          meshes.push_back(adapt_mesh{});
          adapt_mesh &o = meshes.back();
          std::snprintf(o.name, sizeof o.name, "%s", mesh.name.c_str());
          o.skin = node.skin;
          fill_primitive(prim, node, (int)ni, o);
        }
      }
    } catch (...) {
      for (adapt_mesh &x : meshes) { free(x.vertices); free(x.indices); }
      throw;
    }
    out->mesh_count = (int)meshes.size();
    out->meshes = (adapt_mesh *)calloc(meshes.size() + 1, sizeof(adapt_mesh));
    if (!out->meshes) { for (adapt_mesh &x : meshes) { free(x.vertices); free(x.indices); } fail("out of memory"); }
    std::copy(meshes.begin(), meshes.end(), out->meshes);
    out->textures = (adapt_texture *)calloc(textures.size() + 1, sizeof(adapt_texture));
    if (!out->textures) { for (adapt_texture &t : textures) free(t.rgba); fail("out of memory"); }
    std::copy(textures.begin(), textures.end(), out->textures);
    out->texture_count = (int)textures.size();
    textures.clear();
  }

  /* The model texture of a material's base colour, and the TEXCOORD set it
  ** reads (-1: none; decoded images only, each made once). */
  int base_texture(int material, int *texcoord) {
    *texcoord = 0;
    if (material < 0 || material >= (int)m.materials.size()) return -1;
    const tinygltf::TextureInfo &info = m.materials[material].pbrMetallicRoughness.baseColorTexture;
    if (info.index < 0 || info.index >= (int)m.textures.size()) return -1;
    int src = m.textures[info.index].source;
    if (src < 0 || src >= (int)m.images.size()) return -1;
    *texcoord = info.texCoord >= 0 && info.texCoord < 8 ? info.texCoord : 0;
    if (image_texture.empty()) image_texture.assign(m.images.size(), -2);
    if (image_texture[src] != -2) return image_texture[src];
    const tinygltf::Image &img = m.images[src];
    image_texture[src] = -1;
    size_t bytes = (size_t)img.width * (size_t)img.height * 4;
    if (img.width <= 0 || img.height <= 0 || img.component != 4 || img.bits != 8 || img.image.size() != bytes) return -1;
    adapt_texture t = {img.width, img.height, (uint8_t *)malloc(bytes)};
    if (!t.rgba) fail("out of memory");
    std::memcpy(t.rgba, img.image.data(), bytes);
    textures.push_back(t);
    return image_texture[src] = (int)textures.size() - 1;
  }

  ~loader() { for (adapt_texture &t : textures) free(t.rgba); }

  void fill_primitive(const tinygltf::Primitive &prim, const tinygltf::Node &node, int node_index, adapt_mesh &o) {
    auto attr = [&](const char *name) {
      auto it = prim.attributes.find(name);
      if (it == prim.attributes.end()) return -1;
      if (it->second < 0) fail(where("mesh '" + std::string(o.name) + "': attribute " + name + " names accessor " + std::to_string(it->second)));
      return it->second;
    };
    int ipos = attr("POSITION");
    if (ipos < 0) fail(where("mesh '" + std::string(o.name) + "' has a primitive without POSITION"));
    std::vector<float> pos = read_floats(m, ipos, 3, zero_cap, "POSITION");
    size_t nv = pos.size() / 3;
    std::vector<float> nrm, col, jnt, wgt;
    if (attr("NORMAL") >= 0) nrm = read_floats(m, attr("NORMAL"), 3, zero_cap, "NORMAL");
    if (attr("COLOR_0") >= 0) {
      int a = attr("COLOR_0");
      int comps = accessor_span(m, a, zero_cap, "COLOR_0").comps;
      col = read_floats(m, a, comps == 3 ? 3 : 4, zero_cap, "COLOR_0");
      if (comps == 3) { /* widen to RGBA */
        std::vector<float> c4(nv * 4, 1.0f);
        for (size_t i = 0; i < nv && i * 3 + 2 < col.size(); i++) for (int k = 0; k < 3; k++) c4[i * 4 + k] = col[i * 3 + k];
        col.swap(c4);
      }
    }
    bool skinned = o.skin >= 0;
    if (skinned) {
      if (attr("JOINTS_0") < 0 || attr("WEIGHTS_0") < 0) { skinned = false; o.skin = -1; }
      else {
        jnt = read_floats(m, attr("JOINTS_0"), 4, zero_cap, "JOINTS_0");
        wgt = read_floats(m, attr("WEIGHTS_0"), 4, zero_cap, "WEIGHTS_0");
      }
    }
    if ((!nrm.empty() && nrm.size() != nv * 3) || (!col.empty() && col.size() != nv * 4) ||
        (skinned && (jnt.size() != nv * 4 || wgt.size() != nv * 4)))
      fail(where("mesh '" + std::string(o.name) + "': attribute counts differ from POSITION's"));
    float base[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    if (prim.material >= 0 && prim.material < (int)m.materials.size()) {
      const std::vector<double> &f = m.materials[prim.material].pbrMetallicRoughness.baseColorFactor;
      if (f.size() == 4) for (int k = 0; k < 4; k++) base[k] = (float)f[k];
    }
    int texcoord = 0;
    o.texture = base_texture(prim.material, &texcoord);
    std::vector<float> uv;
    std::string uv_name = "TEXCOORD_" + std::to_string(texcoord);
    if (o.texture >= 0 && attr(uv_name.c_str()) >= 0) uv = read_floats(m, attr(uv_name.c_str()), 2, zero_cap, uv_name.c_str());
    if (uv.size() != nv * 2) { uv.clear(); o.texture = -1; } /* no coordinates: its colour only */

    std::vector<uint32_t> idx;
    if (prim.indices >= 0) idx = read_indices(m, prim.indices, nv, zero_cap, "indices");
    else { idx.resize(nv); for (size_t i = 0; i < nv; i++) idx[i] = (uint32_t)i; }
    idx.resize(idx.size() / 3 * 3);

    const float *g = global[node_index].data();
    float normal_m[16];
    if (!adapt_m4_invert(normal_m, g)) adapt_m4_identity(normal_m);
    o.vertex_count = (int)nv;
    o.index_count = (int)idx.size();
    o.vertices = (adapt_vertex *)calloc(nv + 1, sizeof(adapt_vertex));
    o.indices = (uint32_t *)calloc(idx.size() + 1, sizeof(uint32_t));
    if (!o.vertices || !o.indices) fail("out of memory");
    std::copy(idx.begin(), idx.end(), o.indices);
    int skin_joints = skinned ? (int)m.skins[o.skin].joints.size() : 0;
    for (size_t i = 0; i < nv; i++) {
      adapt_vertex &v = o.vertices[i];
      adapt_vec3 p = adapt_v3(pos[i * 3], pos[i * 3 + 1], pos[i * 3 + 2]);
      adapt_vec3 n = nrm.empty() ? adapt_v3(0, 1, 0) : adapt_v3(nrm[i * 3], nrm[i * 3 + 1], nrm[i * 3 + 2]);
      if (!skinned) { /* bake the node transform; normals by the inverse transpose */
        p = adapt_m4_point(g, p);
        n = adapt_v3(normal_m[0] * n.x + normal_m[1] * n.y + normal_m[2] * n.z,
                     normal_m[4] * n.x + normal_m[5] * n.y + normal_m[6] * n.z,
                     normal_m[8] * n.x + normal_m[9] * n.y + normal_m[10] * n.z);
      }
      n = adapt_v3_normalize(n);
      v.pos[0] = p.x; v.pos[1] = p.y; v.pos[2] = p.z;
      v.normal[0] = n.x; v.normal[1] = n.y; v.normal[2] = n.z;
      for (int k = 0; k < 4; k++) v.color[k] = base[k] * (col.empty() ? 1.0f : col[i * 4 + k]);
      if (!uv.empty()) { v.uv[0] = uv[i * 2]; v.uv[1] = uv[i * 2 + 1]; }
      if (skinned) {
        float sum = 0;
        for (int k = 0; k < 4; k++) {
          int jk = (int)jnt[i * 4 + k];
          float wk = wgt[i * 4 + k];
          if (jk < 0 || jk >= skin_joints) {
            if (wk != 0) fail(where("mesh '" + std::string(o.name) + "': vertex " + std::to_string(i) + " uses joint " + std::to_string(jk) + ", past the skin's joints"));
            jk = 0;
          }
          v.joints[k] = (uint16_t)jk;
          v.weights[k] = wk;
          sum += wk;
        }
        if (sum > 0) for (int k = 0; k < 4; k++) v.weights[k] /= sum;
        else v.weights[0] = 1.0f;
      }
      out->bounds_min.x = std::min(out->bounds_min.x, p.x); out->bounds_max.x = std::max(out->bounds_max.x, p.x);
      out->bounds_min.y = std::min(out->bounds_min.y, p.y); out->bounds_max.y = std::max(out->bounds_max.y, p.y);
      out->bounds_min.z = std::min(out->bounds_min.z, p.z); out->bounds_max.z = std::max(out->bounds_max.z, p.z);
    }
    (void)node;
  }
};

/* Where a model's files may come from: its buffers and images resolve inside
** the model's own folder or one of the extra roots (the world's asset
** folders, which the user named), never elsewhere: a URI such as
** ../../etc/hostname is refused. Only regular files are read (a FIFO would
** block the loader for ever), and nothing is written. */
struct confinement {
  std::vector<std::string> roots; /* real paths, each ending in '/' */
};

std::string real_path(const char *p) {
  char *r = realpath(p, nullptr);
  if (!r) return "";
  std::string s(r);
  std::free(r);
  return s;
}

bool fs_exists(const std::string &path, void *) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

std::string fs_expand(const std::string &path, void *) { return path; } /* no ~ or $VAR expansion */

bool fs_read(std::vector<unsigned char> *out, std::string *err, const std::string &path, void *user) {
  const confinement *c = (const confinement *)user;
  std::string real = real_path(path.c_str());
  if (real.empty()) { *err = "cannot open file"; return false; }
  bool inside = false;
  for (const std::string &root : c->roots) inside = inside || real.compare(0, root.size(), root) == 0;
  if (!inside) { *err = "refused: " + real + " is outside the model's folder (add its folder to the world's assets to allow it)"; return false; }
  struct stat st;
  if (stat(real.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) { *err = "not a regular file"; return false; }
  std::FILE *f = std::fopen(real.c_str(), "rb");
  if (!f) { *err = "cannot open file"; return false; }
  out->clear();
  unsigned char chunk[65536];
  size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, f)) > 0) out->insert(out->end(), chunk, chunk + got);
  bool ok = !std::ferror(f);
  std::fclose(f);
  if (!ok) *err = "read error";
  return ok;
}

bool fs_write(std::string *err, const std::string &, const std::vector<unsigned char> &, void *) {
  *err = "the loader writes nothing";
  return false;
}

bool ends_with(const std::string &s, const char *suffix) {
  size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  return std::equal(s.end() - (long)n, s.end(), suffix, [](char a, char b) { return std::tolower((unsigned char)a) == b; });
}

} // namespace

extern "C" adapt_model *adapt_model_load(const char *path, adapt_error *err) {
  return adapt_model_load_within(path, nullptr, 0, err);
}

extern "C" adapt_model *adapt_model_load_within(const char *path, const char *const *roots, int root_count, adapt_error *err) {
  adapt_model *out = nullptr;
  ADAPT_EDGE_TRY
  try {
    if (!path || !*path) { adapt_error_set(err, ADAPT_ERR_INVALID, "model: no path given"); return nullptr; }
    struct stat st;
    if (stat(path, &st) != 0) { adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot open file", path); return nullptr; }
    if (!S_ISREG(st.st_mode)) { adapt_error_set(err, ADAPT_ERR_IO, "%s: not a regular file", path); return nullptr; }
    confinement conf;
    std::string real = real_path(path);
    conf.roots.push_back(real.substr(0, real.rfind('/') + 1));
    for (int i = 0; i < root_count; i++) {
      std::string r = roots && roots[i] ? real_path(roots[i]) : "";
      if (!r.empty()) conf.roots.push_back(r.back() == '/' ? r : r + "/");
    }
    tinygltf::Model model;
    tinygltf::TinyGLTF gltf;
    decoding images;
    gltf.SetImageLoader(decode_image, &images);
    gltf.SetFsCallbacks(tinygltf::FsCallbacks{fs_exists, fs_expand, fs_read, fs_write, &conf});
    std::string e, w;
    std::string p(path);
    bool ok;
    if (ends_with(p, ".glb")) ok = gltf.LoadBinaryFromFile(&model, &e, &w, p);
    else if (ends_with(p, ".gltf")) ok = gltf.LoadASCIIFromFile(&model, &e, &w, p);
    else { adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "%s: not a .gltf or .glb file", path); return nullptr; }
    if (!ok) {
      while (!e.empty() && (e.back() == '\n' || e.back() == '\r')) e.pop_back();
      for (char &c : e) if (c == '\n') c = ';';
      adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: %s", path, e.empty() ? "tinygltf could not parse the file" : e.c_str());
      return nullptr;
    }
    out = adapt_model_alloc();
    if (!out) { adapt_error_set(err, ADAPT_ERR_NOMEM, "%s: out of memory", path); return nullptr; }
    std::snprintf(out->path, sizeof out->path, "%s", path);
    out->bounds_min = adapt_v3(1e30f, 1e30f, 1e30f);
    out->bounds_max = adapt_v3(-1e30f, -1e30f, -1e30f);
    loader l(model, path, out);
    l.build_hierarchy();
    if (!model.skins.empty()) {
      l.build_skeleton();
      l.build_skins();
      l.build_clips();
    }
    l.build_meshes();
    if (out->mesh_count == 0 && !out->skeleton) fail(l.where("the file has no triangle meshes and no skins"));
    if (out->bounds_min.x > out->bounds_max.x) { out->bounds_min = adapt_v3(0, 0, 0); out->bounds_max = adapt_v3(0, 0, 0); }
    std::snprintf(out->warning, sizeof out->warning, "%s", images.note.c_str());
    return out;
  } catch (const load_error &le) {
    /* messages from the accessor readers do not know the file yet */
    if (le.msg.compare(0, std::strlen(path), path) == 0) adapt_error_set(err, ADAPT_ERR_FORMAT, "%s", le.msg.c_str());
    else adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: %s", path, le.msg.c_str());
    adapt_model_destroy(out);
    return nullptr;
  } catch (...) {
    adapt_model_destroy(out);
    throw;
  }
  ADAPT_EDGE_CATCH(err, path, nullptr)
}

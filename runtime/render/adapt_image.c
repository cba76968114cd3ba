/*
** adapt_image.c -- PNG output. stb's functions stay static to this file.
*/
#include "render/adapt_image.h"

#include <errno.h>
#include <string.h>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

bool adapt_image_write_png(const char *path, const uint8_t *rgba, int w, int h, adapt_error *err) {
  if (!path || !rgba || w <= 0 || h <= 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "png: bad arguments");
    return false;
  }
  errno = 0;
  /* zlib level 2, not stb's 8: frames are written every step of a recording,
  ** and level 8 spends several times as long for files only a little smaller */
  stbi_write_png_compression_level = 2;
  stbi_write_force_png_filter = 2; /* "up" for every row: stb otherwise tries all five per row */
  if (!stbi_write_png(path, w, h, 4, rgba, w * 4)) {
    adapt_error_set(err, ADAPT_ERR_IO, "png: cannot write %s%s%s", path, errno ? ": " : "", errno ? strerror(errno) : "");
    return false;
  }
  return true;
}

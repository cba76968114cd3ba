/*
** adapt_image.h -- PNG output (stb_image_write).
*/
#ifndef ADAPT_IMAGE_H
#define ADAPT_IMAGE_H

#include <stdbool.h>
#include <stdint.h>

#include "core/adapt_status.h"

/* rgba: width*height*4 bytes, first row at the top. */
bool adapt_image_write_png(const char *path, const uint8_t *rgba, int width, int height, adapt_error *err);

#endif

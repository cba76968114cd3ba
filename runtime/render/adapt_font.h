/*
** adapt_font.h -- stb_easy_font (a tiny bitmap font given as quads) with its
** warnings silenced, for the overlay text and the plotter. Its functions are
** static: each file that includes this gets its own copy.
*/
#ifndef ADAPT_FONT_H
#define ADAPT_FONT_H

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#endif

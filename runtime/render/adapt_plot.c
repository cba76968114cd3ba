/*
** adapt_plot.c -- log-log line charts in software: a white canvas, decade grid
** lines, series as lines with square markers, dashed reference lines, text
** from stb_easy_font's quads scaled to whole pixels, then one PNG.
*/
#include "render/adapt_plot.h"

#include "render/adapt_font.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/adapt_image.h"

typedef struct canvas {
  uint8_t *rgba;
  int w, h;
} canvas;

typedef struct rgb { uint8_t r, g, b; } rgb;

static const rgb INK = {30, 30, 30}, GRID = {215, 215, 215}, MINOR = {238, 238, 238}, REF = {200, 40, 40};
static const rgb PALETTE[ADAPT_PLOT_MAX_SERIES] = {
    {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}, {23, 190, 207}};

static void put(canvas *c, int x, int y, rgb k) {
  if (x < 0 || y < 0 || x >= c->w || y >= c->h) return;
  uint8_t *p = c->rgba + ((size_t)y * (size_t)c->w + (size_t)x) * 4;
  p[0] = k.r; p[1] = k.g; p[2] = k.b; p[3] = 255;
}

static void fill(canvas *c, int x0, int y0, int x1, int y1, rgb k) { /* inclusive of x0,y0, exclusive of x1,y1 */
  for (int y = y0; y < y1; y++)
    for (int x = x0; x < x1; x++) put(c, x, y, k);
}

/* A line `thick` pixels wide (square brush); dash > 0 draws dash on, dash off. */
static void line(canvas *c, double x0, double y0, double x1, double y1, int thick, int dash, rgb k) {
  double dx = x1 - x0, dy = y1 - y0, len = sqrt(dx * dx + dy * dy);
  int steps = (int)ceil(len) + 1, r = thick / 2;
  for (int i = 0; i <= steps; i++) {
    if (dash > 0 && (i / dash) % 2 == 1) continue;
    double t = steps ? (double)i / steps : 0;
    int x = (int)lround(x0 + dx * t), y = (int)lround(y0 + dy * t);
    fill(c, x - r, y - r, x - r + thick, y - r + thick, k);
  }
}

/* Text with its top left at (x, y), each font pixel `scale` pixels. */
static void text(canvas *c, int x, int y, int scale, const char *s, rgb k) {
  static char quads[16 * 4 * 1024];
  unsigned char col[4] = {0, 0, 0, 255};
  int q = stb_easy_font_print(0, 0, (char *)s, col, quads, sizeof quads);
  for (int i = 0; i < q; i++) {
    const float *v0 = (const float *)(quads + (size_t)i * 64), *v2 = (const float *)(quads + (size_t)i * 64 + 32);
    fill(c, x + (int)(v0[0] * (float)scale), y + (int)(v0[1] * (float)scale), x + (int)(v2[0] * (float)scale), y + (int)(v2[1] * (float)scale), k);
  }
}

static int text_width(const char *s, int scale) { return stb_easy_font_width((char *)s) * scale; }

/* The decade range [lo, hi] (powers of ten) that holds [a, b]. */
static void decades(double a, double b, double *lo, double *hi) {
  *lo = pow(10.0, floor(log10(a) + 1e-9));
  *hi = pow(10.0, ceil(log10(b) - 1e-9));
  if (*hi <= *lo) *hi = *lo * 10.0;
}

static void label_of(double v, char *buf, size_t n) {
  if (v == 0) snprintf(buf, n, "0");
  else if (v >= 1e6 || v < 1e-2) snprintf(buf, n, "%.0e", v);
  else snprintf(buf, n, "%g", v);
}

bool adapt_plot_write_png(const adapt_plot *p, const char *path, adapt_error *err) {
  int W = p->width ? p->width : 900, H = p->height ? p->height : 600;
  if (W < 200 || H < 200 || W > 8000 || H > 8000) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "plot: size %dx%d is outside 200..8000", W, H);
    return false;
  }
  if (p->series_count < 0 || p->series_count > ADAPT_PLOT_MAX_SERIES || p->line_count < 0 || p->line_count > ADAPT_PLOT_MAX_LINES) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "plot: at most %d series and %d reference lines", ADAPT_PLOT_MAX_SERIES, ADAPT_PLOT_MAX_LINES);
    return false;
  }
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  int points = 0;
  for (int s = 0; s < p->series_count; s++)
    for (int i = 0; i < p->series[s].n; i++) {
      double x = p->series[s].x[i], y = p->series[s].y[i];
      if (!(x > 0) || !(y > 0) || !isfinite(x) || !isfinite(y)) continue;
      xmin = fmin(xmin, x); xmax = fmax(xmax, x); ymin = fmin(ymin, y); ymax = fmax(ymax, y);
      points++;
    }
  if (points == 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "plot: no point with positive finite x and y to draw");
    return false;
  }
  for (int l = 0; l < p->line_count; l++)
    if (p->lines[l].y > 0 && isfinite(p->lines[l].y)) { ymin = fmin(ymin, p->lines[l].y); ymax = fmax(ymax, p->lines[l].y); }
  double x0, x1, y0, y1;
  decades(xmin, xmax, &x0, &x1);
  decades(ymin, ymax, &y0, &y1);

  canvas c = {calloc((size_t)W * (size_t)H, 4), W, H};
  if (!c.rgba) { adapt_error_set(err, ADAPT_ERR_NOMEM, "plot: out of memory for %dx%d", W, H); return false; }
  fill(&c, 0, 0, W, H, (rgb){255, 255, 255});

  const int scale = 2, left = 90, right = 30, top = 60, bottom = 70;
  const int pw = W - left - right, ph = H - top - bottom;
  double lx0 = log10(x0), lx1 = log10(x1), ly0 = log10(y0), ly1 = log10(y1);
#define PX(v) (left + (log10(v) - lx0) / (lx1 - lx0) * pw)
#define PY(v) (top + ph - (log10(v) - ly0) / (ly1 - ly0) * ph)
  char buf[64];
  /* grid: minor lines at 2..9 of each decade, major at the decades, labelled */
  for (double d = x0; d < x1 * 1.0001; d *= 10.0) {
    for (int m = 2; m <= 9 && d * m < x1 * 0.9999; m++) line(&c, PX(d * m), top, PX(d * m), top + ph, 1, 0, MINOR);
    line(&c, PX(d), top, PX(d), top + ph, 1, 0, GRID);
    label_of(d, buf, sizeof buf);
    text(&c, (int)PX(d) - text_width(buf, scale) / 2, top + ph + 10, scale, buf, INK);
  }
  for (double d = y0; d < y1 * 1.0001; d *= 10.0) {
    for (int m = 2; m <= 9 && d * m < y1 * 0.9999; m++) line(&c, left, PY(d * m), left + pw, PY(d * m), 1, 0, MINOR);
    line(&c, left, PY(d), left + pw, PY(d), 1, 0, GRID);
    label_of(d, buf, sizeof buf);
    text(&c, left - 10 - text_width(buf, scale), (int)PY(d) - 7, scale, buf, INK);
  }
  /* frame */
  line(&c, left, top, left + pw, top, 2, 0, INK);
  line(&c, left, top + ph, left + pw, top + ph, 2, 0, INK);
  line(&c, left, top, left, top + ph, 2, 0, INK);
  line(&c, left + pw, top, left + pw, top + ph, 2, 0, INK);
  /* reference lines, labelled at their right end */
  for (int l = 0; l < p->line_count; l++) {
    double y = p->lines[l].y;
    if (!(y > 0) || !isfinite(y)) continue;
    line(&c, left, PY(y), left + pw, PY(y), 2, 8, REF);
    if (p->lines[l].label) text(&c, left + pw - text_width(p->lines[l].label, scale) - 6, (int)PY(y) - 22, scale, p->lines[l].label, REF);
  }
  /* series: lines between consecutive drawable points, a marker on each */
  for (int s = 0; s < p->series_count; s++) {
    const adapt_plot_series *se = &p->series[s];
    rgb k = PALETTE[s];
    bool have = false;
    double px = 0, py = 0;
    for (int i = 0; i < se->n; i++) {
      double x = se->x[i], y = se->y[i];
      if (!(x > 0) || !(y > 0) || !isfinite(x) || !isfinite(y)) { have = false; continue; }
      double qx = PX(x), qy = PY(y);
      if (have) line(&c, px, py, qx, qy, 3, 0, k);
      fill(&c, (int)qx - 5, (int)qy - 5, (int)qx + 6, (int)qy + 6, k);
      px = qx; py = qy; have = true;
    }
    /* legend, top right inside the frame */
    if (se->label) {
      int ly = top + 12 + s * 28, lx = left + pw - 20 - text_width(se->label, scale) - 40;
      line(&c, lx, ly + 7, lx + 30, ly + 7, 3, 0, k);
      fill(&c, lx + 10, ly + 2, lx + 21, ly + 13, k);
      text(&c, lx + 40, ly, scale, se->label, INK);
    }
  }
#undef PX
#undef PY
  if (p->title) text(&c, left, 8, scale, p->title, INK);
  if (p->x_label) text(&c, left + pw / 2 - text_width(p->x_label, scale) / 2, top + ph + 40, scale, p->x_label, INK);
  if (p->y_label) text(&c, 10, top - 22, scale, p->y_label, INK);
  bool ok = adapt_image_write_png(path, c.rgba, W, H, err);
  free(c.rgba);
  return ok;
}

/* ---- bar charts ------------------------------------------------------------ */

static const rgb GOOD = {44, 160, 44}, WARN = {230, 120, 30};

bool adapt_bars_write_png(const adapt_bars *b, const char *path, adapt_error *err) {
  int W = b->width ? b->width : 1200;
  if (W < 400 || W > 8000) { adapt_error_set(err, ADAPT_ERR_INVALID, "plot: width %d is outside 400..8000", W); return false; }
  if (b->rows <= 0 || b->rows > 400 || b->panel_count <= 0 || b->panel_count > ADAPT_BARS_MAX_PANELS) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "plot: a bar chart needs 1..400 rows and 1..%d panels (has %d and %d)", ADAPT_BARS_MAX_PANELS, b->rows, b->panel_count);
    return false;
  }
  const int scale = 2, row_h = 22, top = 80, bottom = 30;
  int label_w = 0;
  for (int r = 0; r < b->rows; r++) {
    int w = text_width(b->labels[r] ? b->labels[r] : "", scale);
    if (w > label_w) label_w = w;
  }
  label_w = label_w + 16 > W / 3 ? W / 3 : label_w + 16;
  double axis[ADAPT_BARS_MAX_PANELS];
  for (int k = 0; k < b->panel_count; k++) {
    const adapt_bar_panel *pn = &b->panels[k];
    double m = pn->max;
    for (int r = 0; r < b->rows; r++) {
      if (!isfinite(pn->value[r])) { adapt_error_set(err, ADAPT_ERR_INVALID, "plot: panel '%s' row %d is not a finite number", pn->title ? pn->title : "", r + 1); return false; }
      if (pn->max <= 0 && pn->value[r] > m) m = pn->value[r];
    }
    if (pn->log) { double lo, hi; decades(1, m > 1 ? m : 10, &lo, &hi); m = hi; }
    axis[k] = m > 0 ? m : 1;
  }
  int H = top + b->rows * row_h + bottom;
  canvas c = {calloc((size_t)W * (size_t)H, 4), W, H};
  if (!c.rgba) { adapt_error_set(err, ADAPT_ERR_NOMEM, "plot: out of memory for %dx%d", W, H); return false; }
  fill(&c, 0, 0, W, H, (rgb){255, 255, 255});
  const int gap = 40, pw = (W - label_w - 50 - gap * (b->panel_count - 1)) / b->panel_count;
  char buf[64];
  for (int r = 0; r < b->rows; r++) { /* labels, right-aligned, clipped on the left; stripes */
    int y = top + r * row_h;
    if (r % 2) fill(&c, 0, y, W, y + row_h, (rgb){246, 246, 246});
    const char *l = b->labels[r] ? b->labels[r] : "";
    while (*l && text_width(l, scale) > label_w - 8) l++;
    text(&c, label_w - 8 - text_width(l, scale), y + 4, scale, l, INK);
  }
  for (int k = 0; k < b->panel_count; k++) {
    const adapt_bar_panel *pn = &b->panels[k];
    int x0 = label_w + k * (pw + gap);
    double lmax = log10(axis[k]);
#define BX(v) (x0 + (pn->log ? ((v) < 1 ? 0 : log10(v) / (lmax > 0 ? lmax : 1)) : (v) / axis[k]) * pw)
    /* gridlines: decades on a log axis, fifths on a linear one */
    if (pn->log)
      for (double d = 1; d <= axis[k] * 1.0001; d *= 10) {
        line(&c, BX(d), top - 4, BX(d), top + b->rows * row_h, 1, 0, GRID);
        label_of(d, buf, sizeof buf);
        text(&c, (int)BX(d) - text_width(buf, scale) / 2, top - 22, scale, buf, INK);
      }
    else
      for (int q = 0; q <= 5; q++) {
        double v = axis[k] * q / 5;
        line(&c, BX(v), top - 4, BX(v), top + b->rows * row_h, 1, 0, GRID);
        label_of(v, buf, sizeof buf);
        text(&c, (int)BX(v) - text_width(buf, scale) / 2, top - 22, scale, buf, INK);
      }
    if (pn->title) text(&c, x0, top - 50, scale, pn->title, INK);
    for (int r = 0; r < b->rows; r++) {
      double v = pn->value[r];
      int y = top + r * row_h;
      if (b->notes && b->notes[r]) { text(&c, x0 + 6, y + 4, scale, b->notes[r], REF); continue; }
      int x1 = (int)BX(v > axis[k] ? axis[k] : v);
      rgb k2 = v == pn->good ? GOOD : WARN;
      if (x1 > x0) fill(&c, x0, y + 4, x1, y + row_h - 4, k2);
      snprintf(buf, sizeof buf, "%.0f", v);
      if (v >= 1e6 || (v > 0 && v < 1e-2)) snprintf(buf, sizeof buf, "%.3g", v);
      else if (v != floor(v)) snprintf(buf, sizeof buf, "%.1f", v);
      int tx = x1 + 6;
      if (tx + text_width(buf, scale) > x0 + pw) tx = x1 - 6 - text_width(buf, scale); /* inside the bar's end */
      text(&c, tx, y + 4, scale, buf, tx < x1 ? (rgb){255, 255, 255} : INK);
    }
    line(&c, x0, top - 4, x0, top + b->rows * row_h, 2, 0, INK);
#undef BX
  }
  if (b->title) text(&c, 10, 8, scale, b->title, INK);
  bool ok = adapt_image_write_png(path, c.rgba, W, H, err);
  free(c.rgba);
  return ok;
}

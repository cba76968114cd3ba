/*
** adapt_plot.h -- line charts on log axes, drawn in software into a PNG (no
** GL context): for benchmarks that plot a rate against a count, like the
** paper's Figure 10 (update rate against agents, with the 60 Hz line).
**
** Contract: the caller fills an adapt_plot (series point to its own arrays,
** which must stay valid through the call); adapt_plot_write_png draws it and
** writes the file. Points with x or y <= 0 cannot sit on a log axis and are
** left out (a line breaks there). Axes span whole decades around every point
** and every reference line.
*/
#ifndef ADAPT_PLOT_H
#define ADAPT_PLOT_H

#include <stdbool.h>

#include "core/adapt_status.h"

#define ADAPT_PLOT_MAX_SERIES 8
#define ADAPT_PLOT_MAX_LINES 4

typedef struct adapt_plot_series {
  const char *label;
  const double *x, *y;
  int n;
} adapt_plot_series;

typedef struct adapt_plot_line { /* a horizontal reference line */
  double y;
  const char *label;
} adapt_plot_line;

typedef struct adapt_plot {
  const char *title, *x_label, *y_label;
  adapt_plot_series series[ADAPT_PLOT_MAX_SERIES];
  int series_count;
  adapt_plot_line lines[ADAPT_PLOT_MAX_LINES];
  int line_count;
  int width, height; /* pixels; 0 for 900 x 600 */
} adapt_plot;

/* false (with err) for a plot with nothing to draw, too many series, a size
** out of 200..8000, or a file that cannot be written. */
bool adapt_plot_write_png(const adapt_plot *plot, const char *path, adapt_error *err);

/* Horizontal bar charts: one row per item (a label on the left), one panel
** per measure side by side, each with its own axis; a bar is drawn in the
** panel's "good" colour when its value equals `good`, else in a warning
** colour, with the value written after it. A log panel's axis runs from 1 in
** decades (a value below 1 draws no bar). The height follows the rows. */
#define ADAPT_BARS_MAX_PANELS 4

typedef struct adapt_bar_panel {
  const char *title;
  const double *value;    /* one per row */
  double max;             /* the axis end; 0: the largest value */
  bool log;
  double good;
} adapt_bar_panel;

typedef struct adapt_bars {
  const char *title;
  const char *const *labels; /* one per row */
  const char *const *notes;  /* NULL, or one per row: a row with a note shows it instead of bars */
  int rows;
  adapt_bar_panel panels[ADAPT_BARS_MAX_PANELS];
  int panel_count;
  int width;              /* pixels; 0 for 1200 */
} adapt_bars;

/* false (with err) for no rows or panels, more than 400 rows, a non-finite
** value, a width out of 400..8000, or a file that cannot be written. */
bool adapt_bars_write_png(const adapt_bars *bars, const char *path, adapt_error *err);

#endif

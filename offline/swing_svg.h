/* swing_svg.h - a small SVG plotting library for the report figures (swing_report_svg.c), in
 * plain C without a plotting library: a figure is a list of panels (frame, grid, tick labels,
 * axis labels, clip path), polylines, limit lines, markers and legends, written to a FILE.
 * Coordinates in [px] from the top left; data mapped into a panel by swing_svg_x / _y. */
#ifndef SWING_SVG_H
#define SWING_SVG_H

#include <stddef.h>
#include <stdio.h>

#define SWING_SVG_MAX_POLY 800   /* points per polyline: a figure stays small and smooth */

typedef struct swing_svg_panel {
    double px, py, pw, ph;          /* plot area [px]: left, top, width, height */
    double xmin, xmax, ymin, ymax;  /* data range shown */
    double xstep, ystep;            /* tick spacing (linear axes) */
    int ylog;                       /* 1: log10 y axis */
    int id;                         /* clip path id */
} swing_svg_panel;

typedef struct swing_svg_legend_item {
    const char *color;
    const char *dash;      /* NULL: solid */
    int marker;            /* 0 line, 1 filled circle, 2 diamond, 3 hollow circle */
    const char *text;
} swing_svg_legend_item;

/* Data -> pixel coordinates in panel p (log y axes clamp y at 1e-300). */
double swing_svg_x(const swing_svg_panel *p, double x);
double swing_svg_y(const swing_svg_panel *p, double y);

/* Text s (escaped for XML) at (x, y); anchor: "start", "middle", "end"; size [px]; rot: degrees
 * about (x, y); weight: NULL or e.g. "bold". */
void swing_svg_text(FILE *f, double x, double y, const char *anchor, double size, double rot,
                    const char *weight, const char *s);

/* The document: XML prolog, <svg> of w x h px on a white background / the closing tag. */
void swing_svg_begin(FILE *f, double w, double h);
void swing_svg_end(FILE *f);

/* Widen [*lo, *hi] to hold v (non-finite v ignored) / the n values v[k * stride]. */
void swing_svg_range_add(double *lo, double *hi, double v);
void swing_svg_range_of(double *lo, double *hi, const double *v, size_t stride, int n);

/* Frame, grid, tick labels, axis labels, title (each label may be NULL) and the clip path
 * clip<id> of one panel at (px, py), pw x ph px. [xlo, xhi] and [ylo, yhi] are data ranges;
 * linear axes are rounded out to whole ticks, except those marked in exact (bit 0 x, bit 1 y),
 * which are kept as given (ticks inside). ylog: log10 y axis over whole decades. */
void swing_svg_panel_begin(FILE *f, swing_svg_panel *p, int id, double px, double py, double pw,
                           double ph, double xlo, double xhi, int exact, double ylo, double yhi,
                           int ylog, const char *xlabel, const char *ylabel, const char *title);

/* A polyline through n points (x[k*xs], y[k*ys]), decimated to about SWING_SVG_MAX_POLY points,
 * clipped to the panel; dash NULL: solid. */
void swing_svg_line(FILE *f, const swing_svg_panel *p, const double *x, size_t xs,
                    const double *y, size_t ys, int n, const char *color, double width,
                    const char *dash);

/* A horizontal line at data y across the panel (a limit). */
void swing_svg_hline(FILE *f, const swing_svg_panel *p, double y, const char *color,
                     const char *dash);

/* A vertical line at data x, labelled (NULL: none): labels starting with 't' (t_f) sit top
 * left of the line, others (a fault) bottom right. */
void swing_svg_vline(FILE *f, const swing_svg_panel *p, double x, const char *color,
                     const char *dash, const char *label);

/* A marker at pixel (X, Y): 2 diamond, 3 hollow circle, else filled circle. */
void swing_svg_marker(FILE *f, double X, double Y, int marker, const char *color);

/* Legend box of n items with its top-right corner at pixel (x, y). */
void swing_svg_legend(FILE *f, double x, double y, const swing_svg_legend_item *it, int n);

#endif

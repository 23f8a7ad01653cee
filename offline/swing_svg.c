/* swing_svg.c - a small SVG plotting library (swing_svg.h): panels with nice ticks, linear or
 * log axes, clipped polylines, limit lines, markers and legends; writes to a FILE. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "swing_svg.h"

double swing_svg_x(const swing_svg_panel *p, double x)
{
    return p->px + (x - p->xmin) / (p->xmax - p->xmin) * p->pw;
}

double swing_svg_y(const swing_svg_panel *p, double y)
{
    if (p->ylog) {
        double ly = log10(y > 1e-300 ? y : 1e-300);
        return p->py + p->ph - (ly - log10(p->ymin)) / (log10(p->ymax) - log10(p->ymin)) * p->ph;
    }
    return p->py + p->ph - (y - p->ymin) / (p->ymax - p->ymin) * p->ph;
}

static void svg_text_esc(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '<')
            fputs("&lt;", f);
        else if (*s == '>')
            fputs("&gt;", f);
        else if (*s == '&')
            fputs("&amp;", f);
        else
            fputc(*s, f);
    }
}

void swing_svg_text(FILE *f, double x, double y, const char *anchor, double size, double rot,
                    const char *weight, const char *s)
{
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\" font-size=\"%.0f\"", x, y, anchor,
            size);
    if (weight)
        fprintf(f, " font-weight=\"%s\"", weight);
    if (rot != 0.0)
        fprintf(f, " transform=\"rotate(%.0f %.1f %.1f)\"", rot, x, y);
    fputc('>', f);
    svg_text_esc(f, s);
    fputs("</text>\n", f);
}

void swing_svg_begin(FILE *f, double w, double h)
{
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Helvetica, Arial, "
               "sans-serif\" font-size=\"12\">\n"
               "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n",
            w, h, w, h, w, h);
}

void swing_svg_end(FILE *f)
{
    fputs("</svg>\n", f);
}

/* A "nice" tick step (1, 2, 5 x 10^k) giving about `target` intervals over [lo, hi]. */
static double nice_step(double lo, double hi, double target)
{
    double raw = (hi - lo) / target, mag, nrm;
    if (!(raw > 0) || !isfinite(raw))
        return 1.0;
    mag = pow(10.0, floor(log10(raw)));
    nrm = raw / mag;
    return (nrm < 1.5 ? 1.0 : nrm < 3.0 ? 2.0 : nrm < 7.0 ? 5.0 : 10.0) * mag;
}

static void fmt_tick(char *buf, size_t cap, double v, double step)
{
    int dec = 0;
    if (fabs(v) < 1e-9 * step)
        v = 0.0;
    if (step < 1.0)
        dec = (int)ceil(-log10(step) - 1e-9);
    if (fabs(v) >= 1e5 || (v != 0.0 && fabs(v) < 1e-4))
        snprintf(buf, cap, "%g", v);
    else
        snprintf(buf, cap, "%.*f", dec, v);
}

/* Data range -> shown range: pad, guard a flat range, round out to whole ticks. */
static void axis_fit(double lo, double hi, double target, double *amin, double *amax,
                     double *step)
{
    double pad;
    if (!isfinite(lo) || !isfinite(hi) || lo > hi) {
        lo = 0.0;
        hi = 1.0;
    }
    if (hi - lo < 1e-12 * (fabs(lo) + fabs(hi)) + 1e-12) {
        pad = fabs(lo) > 0 ? 0.1 * fabs(lo) : 1.0;
        lo -= pad;
        hi += pad;
    }
    /* a little air, so a curve or a limit line does not run along the frame */
    pad = 0.03 * (hi - lo);
    lo = (lo >= 0 && lo - pad < 0) ? 0.0 : lo - pad;   /* keep a one-signed range one-signed */
    hi = (hi <= 0 && hi + pad > 0) ? 0.0 : hi + pad;
    *step = nice_step(lo, hi, target);
    *amin = floor(lo / *step + 1e-9) * *step;
    *amax = ceil(hi / *step - 1e-9) * *step;
}

void swing_svg_range_add(double *lo, double *hi, double v)
{
    if (!isfinite(v))
        return;
    if (v < *lo)
        *lo = v;
    if (v > *hi)
        *hi = v;
}

void swing_svg_range_of(double *lo, double *hi, const double *v, size_t stride, int n)
{
    int k;
    for (k = 0; k < n; k++)
        swing_svg_range_add(lo, hi, v[(size_t)k * stride]);
}

/* Frame, grid, tick labels, axis labels, title and the clip path of one panel. The x and y
 * ranges given are data ranges; linear axes are rounded out to whole ticks, except those
 * marked in exact (bit 0 x, bit 1 y), which are kept as given (ticks inside). */
void swing_svg_panel_begin(FILE *f, swing_svg_panel *p, int id, double px, double py, double pw,
                           double ph, double xlo, double xhi, int exact, double ylo, double yhi,
                           int ylog, const char *xlabel, const char *ylabel, const char *title)
{
    char buf[64];
    double v;
    int dec, k;

    p->px = px;
    p->py = py;
    p->pw = pw;
    p->ph = ph;
    p->id = id;
    p->ylog = ylog;
    if ((exact & 1) && xhi > xlo) {
        p->xmin = xlo;
        p->xmax = xhi;
        p->xstep = nice_step(xlo, xhi, pw / 90.0);
    } else {
        axis_fit(xlo, xhi, pw / 90.0, &p->xmin, &p->xmax, &p->xstep);
    }
    if (ylog) {
        if (!(ylo > 0))
            ylo = 1e-3;
        if (!(yhi > ylo))
            yhi = 10.0 * ylo;
        p->ymin = pow(10.0, floor(log10(ylo) + 1e-9));
        p->ymax = pow(10.0, ceil(log10(yhi) - 1e-9));
        p->ystep = 0;
    } else if ((exact & 2) && yhi > ylo) {
        p->ymin = ylo;
        p->ymax = yhi;
        p->ystep = nice_step(ylo, yhi, ph / 40.0);
    } else {
        axis_fit(ylo, yhi, ph / 40.0, &p->ymin, &p->ymax, &p->ystep);
    }

    fprintf(f, "<defs><clipPath id=\"clip%d\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
               "height=\"%.1f\"/></clipPath></defs>\n", id, px, py, pw, ph);
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#fbfbfb\" "
               "stroke=\"none\"/>\n", px, py, pw, ph);
    /* x grid and labels */
    for (k = (int)ceil(p->xmin / p->xstep - 1e-9); k * p->xstep <= p->xmax + 1e-9 * p->xstep;
         k++) {
        double X;
        v = k * p->xstep;
        X = swing_svg_x(p, v);
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e2e2e2\"/>\n",
                X, py, X, py + ph);
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n", X,
                py + ph, X, py + ph + 4);
        fmt_tick(buf, sizeof(buf), v, p->xstep);
        swing_svg_text(f, X, py + ph + 16, "middle", 11, 0, 0, buf);
    }
    /* y grid and labels */
    if (ylog) {
        int d0 = (int)floor(log10(p->ymin) + 0.5), d1 = (int)floor(log10(p->ymax) + 0.5), d, m;
        for (d = d0; d <= d1; d++) {
            for (m = 1; m <= 9; m++) {
                double Y;
                v = m * pow(10.0, d);
                if (v > p->ymax * (1 + 1e-9))
                    break;
                Y = swing_svg_y(p, v);
                fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                           "stroke=\"%s\"/>\n", px, Y, px + pw, Y, m == 1 ? "#d8d8d8" : "#f0f0f0");
                if (m == 1 || ((m == 2 || m == 5) && d1 - d0 <= 2)) {
                    fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                               "stroke=\"#333\"/>\n", px - 4, Y, px, Y);
                    dec = d < 0 ? -d : 0;
                    snprintf(buf, sizeof(buf), "%.*f", dec, v);
                    swing_svg_text(f, px - 7, Y + 4, "end", 11, 0, 0, buf);
                }
            }
        }
    } else {
        for (k = (int)ceil(p->ymin / p->ystep - 1e-9);
             k * p->ystep <= p->ymax + 1e-9 * p->ystep; k++) {
            double Y;
            v = k * p->ystep;
            Y = swing_svg_y(p, v);
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                       "stroke=\"%s\"/>\n", px, Y, px + pw, Y, k == 0 ? "#b0b0b0" : "#e2e2e2");
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n",
                    px - 4, Y, px, Y);
            fmt_tick(buf, sizeof(buf), v, p->ystep);
            swing_svg_text(f, px - 7, Y + 4, "end", 11, 0, 0, buf);
        }
    }
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
               "stroke=\"#333\"/>\n", px, py, pw, ph);
    if (xlabel)
        swing_svg_text(f, px + pw / 2, py + ph + 34, "middle", 12, 0, 0, xlabel);
    if (ylabel)
        swing_svg_text(f, px - 52, py + ph / 2, "middle", 12, -90, 0, ylabel);
    if (title)
        swing_svg_text(f, px, py - 8, "start", 13, 0, "bold", title);
}

void swing_svg_line(FILE *f, const swing_svg_panel *p, const double *x, size_t xs,
                    const double *y, size_t ys, int n, const char *color, double width,
                    const char *dash)
{
    int k, col = 0;
    int step = n > SWING_SVG_MAX_POLY ? (n + SWING_SVG_MAX_POLY - 1) / SWING_SVG_MAX_POLY : 1;
    if (n < 1)
        return;
    fprintf(f, "<polyline clip-path=\"url(#clip%d)\" fill=\"none\" stroke=\"%s\" "
               "stroke-width=\"%.1f\" stroke-linejoin=\"round\"", p->id, color, width);
    if (dash)
        fprintf(f, " stroke-dasharray=\"%s\"", dash);
    fputs(" points=\"", f);
    for (k = 0;; k += step) {
        if (k > n - 1)
            k = n - 1;
        col += fprintf(f, "%.1f,%.1f ", swing_svg_x(p, x[(size_t)k * xs]),
                       swing_svg_y(p, y[(size_t)k * ys]));
        if (col > 90) {
            fputc('\n', f);
            col = 0;
        }
        if (k == n - 1)
            break;
    }
    fputs("\"/>\n", f);
}

void swing_svg_hline(FILE *f, const swing_svg_panel *p, double y, const char *color,
                     const char *dash)
{
    fprintf(f, "<line clip-path=\"url(#clip%d)\" x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
               "stroke=\"%s\" stroke-width=\"1.3\"%s%s%s/>\n", p->id, p->px, swing_svg_y(p, y),
            p->px + p->pw, swing_svg_y(p, y), color, dash ? " stroke-dasharray=\"" : "",
            dash ? dash : "", dash ? "\"" : "");
}

void swing_svg_vline(FILE *f, const swing_svg_panel *p, double x, const char *color,
                     const char *dash, const char *label)
{
    double X = swing_svg_x(p, x);
    fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
               "stroke-width=\"1\"%s%s%s/>\n", X, p->py, X, p->py + p->ph, color,
            dash ? " stroke-dasharray=\"" : "", dash ? dash : "", dash ? "\"" : "");
    /* t_f-like labels sit top left of the line, others (a fault) bottom right */
    if (label && label[0] == 't')
        swing_svg_text(f, X - 3, p->py + 12, "end", 10, 0, 0, label);
    else if (label)
        swing_svg_text(f, X + 3, p->py + p->ph - 5, "start", 10, 0, 0, label);
}

void swing_svg_marker(FILE *f, double X, double Y, int marker, const char *color)
{
    if (marker == 2)
        fprintf(f, "<path d=\"M %.1f %.1f l 6 6 l -6 6 l -6 -6 z\" fill=\"%s\" stroke=\"#222\" "
                   "stroke-width=\"0.8\"/>\n", X, Y - 6, color);
    else
        fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4.5\" fill=\"%s\" stroke=\"%s\" "
                   "stroke-width=\"1.5\"/>\n", X, Y, marker == 3 ? "white" : color, color);
}

void swing_svg_legend(FILE *f, double x, double y, const swing_svg_legend_item *it, int n)
{
    double w = 0, h = 8 + 16.0 * n;
    int i;
    for (i = 0; i < n; i++) {
        double tw = 6.5 * (double)strlen(it[i].text) + 40;
        if (tw > w)
            w = tw;
    }
    x -= w;
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"white\" "
               "fill-opacity=\"0.92\" stroke=\"#999\"/>\n", x, y, w, h);
    for (i = 0; i < n; i++) {
        double Y = y + 14 + 16.0 * i;
        if (it[i].marker)
            swing_svg_marker(f, x + 18, Y - 4, it[i].marker, it[i].color);
        else
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                       "stroke-width=\"2\"%s%s%s/>\n", x + 6, Y - 4, x + 30, Y - 4, it[i].color,
                    it[i].dash ? " stroke-dasharray=\"" : "", it[i].dash ? it[i].dash : "",
                    it[i].dash ? "\"" : "");
        swing_svg_text(f, x + 36, Y, "start", 11, 0, 0, it[i].text);
    }
}

/*
 * csv_close.c — are two results tables the same within a bound?
 *
 *   csv_close A.csv B.csv RELTOL
 *
 * Same header, same number of rows, and every value within RELTOL of the
 * largest magnitude in its column (NaN only where the other is NaN).
 * Prints the largest difference found; exit 0 if within, 1 if not, 2 on a
 * bad file.  Used for runs whose values reach the model by a parameter's
 * affine map (docs/codegen.md): they agree to round-off, not bit for bit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAXC = 256 };

typedef struct table {
    char header[8192];
    double *v;
    long rows;
    int cols;
} table;

static int load(const char *path, table *t)
{
    FILE *f = fopen(path, "r");
    t->v = NULL;
    if (!f || !fgets(t->header, sizeof t->header, f)) {
        fprintf(stderr, "csv_close: cannot read %s\n", path);
        if (f) fclose(f);
        return -1;
    }
    t->cols = 1;
    for (const char *c = t->header; *c; c++) t->cols += *c == ',';
    long cap = 1024;
    t->v = malloc((size_t)cap * t->cols * sizeof *t->v);
    t->rows = 0;
    char line[65536];
    while (t->v && fgets(line, sizeof line, f)) {
        if (t->rows == cap) {
            cap *= 2;
            double *nv = realloc(t->v, (size_t)cap * t->cols * sizeof *nv);
            if (!nv) break;
            t->v = nv;
        }
        char *p = line;
        for (int c = 0; c < t->cols; c++) {
            t->v[t->rows * t->cols + c] = strtod(p, &p);
            if (*p == ',') p++;
        }
        t->rows++;
    }
    fclose(f);
    return t->v ? 0 : -1;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: csv_close A.csv B.csv RELTOL\n");
        return 2;
    }
    table a, b;
    if (load(argv[1], &a) || load(argv[2], &b)) return 2;
    double tol = atof(argv[3]);
    if (strcmp(a.header, b.header) != 0 || a.rows != b.rows) {
        fprintf(stderr, "csv_close: %s and %s differ in columns or rows (%ld, %ld)\n", argv[1],
                argv[2], a.rows, b.rows);
        free(a.v);
        free(b.v);
        return 1;
    }
    double worst = 0;
    int bad = 0;
    for (int c = 0; c < a.cols; c++) {
        double scale = 0;
        for (long r = 0; r < a.rows; r++)
            if (isfinite(a.v[r * a.cols + c])) scale = fmax(scale, fabs(a.v[r * a.cols + c]));
        for (long r = 0; r < a.rows; r++) {
            double x = a.v[r * a.cols + c], y = b.v[r * a.cols + c];
            if (isnan(x) || isnan(y)) {
                bad |= isnan(x) != isnan(y);
                continue;
            }
            double d = scale > 0 ? fabs(x - y) / scale : fabs(x - y);
            worst = fmax(worst, d);
        }
    }
    printf("largest difference %.3g of the column's largest value (bound %.3g)\n", worst, tol);
    free(a.v);
    free(b.v);
    return bad || worst > tol ? 1 : 0;
}

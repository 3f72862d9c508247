/* tess_common.h: the tessellator plumbing shared by the c_tests/tess_*.c programs: callbacks that draw with
 * glBegin/glEdgeFlag/glVertex3dv/glEnd, a combine callback that takes new vertices from a pool (and records each
 * request, to print them sorted: GLU's order of crossings is not part of the comparison), an error callback that
 * prints the codes it receives, and contours drawn from arrays of doubles.
 */
#ifndef SOFTGL_TESS_COMMON_H
#define SOFTGL_TESS_COMMON_H

#include "common.h"

#define TESS_POOL 4096

/* Vertices the combine callback made, and the requests it saw. */
static GLdouble tess_pool[TESS_POOL][3];
static int tess_pool_used;
typedef struct {
    double coords[3];
    int data[4]; /* index in the current vertex array, -2 for a combined vertex, -1 for NULL */
    float weights[4];
} tess_request;
static tess_request tess_requests[TESS_POOL];
static int tess_request_count;
/* The vertex array being tessellated (to name the combine's data pointers). */
static const GLdouble *tess_verts;
static int tess_nverts;
/* The text file errors go to (NULL: not printed). */
static const char *tess_errors_to;

static int tess_name(const void *p)
{
    const GLdouble *d = (const GLdouble *)p;
    if (!p)
        return -1;
    if (tess_verts && d >= tess_verts && d < tess_verts + 3 * tess_nverts)
        return (int)((d - tess_verts) / 3);
    return -2;
}

static SG_UNUSED void GLAPIENTRY tess_begin(GLenum type) { glBegin(type); }
static SG_UNUSED void GLAPIENTRY tess_vertex(void *data) { glVertex3dv((const GLdouble *)data); }
static SG_UNUSED void GLAPIENTRY tess_end(void) { glEnd(); }
static SG_UNUSED void GLAPIENTRY tess_edge_flag(GLboolean flag) { glEdgeFlag(flag); }
static SG_UNUSED void GLAPIENTRY tess_error(GLenum code)
{
    if (tess_errors_to)
        sg_text(tess_errors_to, "error %u (%s)\n", (unsigned)code, (const char *)gluErrorString(code));
}

static SG_UNUSED void GLAPIENTRY tess_combine(GLdouble coords[3], void *data[4], GLfloat weights[4], void **out)
{
    tess_request *r;
    int i;
    if (tess_pool_used >= TESS_POOL) {
        *out = NULL;
        return;
    }
    r = &tess_requests[tess_request_count++];
    for (i = 0; i < 3; i++) {
        r->coords[i] = coords[i];
        tess_pool[tess_pool_used][i] = coords[i];
    }
    for (i = 0; i < 4; i++) {
        r->data[i] = tess_name(data[i]);
        r->weights[i] = weights[i];
    }
    *out = tess_pool[tess_pool_used++];
}

static int tess_request_cmp(const void *a, const void *b)
{
    const tess_request *x = (const tess_request *)a, *y = (const tess_request *)b;
    if (x->coords[0] != y->coords[0])
        return x->coords[0] < y->coords[0] ? -1 : 1;
    if (x->coords[1] != y->coords[1])
        return x->coords[1] < y->coords[1] ? -1 : 1;
    return 0;
}

/* Prints the combine requests seen since the last call, sorted by position, and forgets them. */
static SG_UNUSED void tess_print_requests(const char *file, const char *label)
{
    int i;
    qsort(tess_requests, (size_t)tess_request_count, sizeof(tess_request), tess_request_cmp);
    sg_text(file, "%s: %d combine requests\n", label, tess_request_count);
    for (i = 0; i < tess_request_count; i++) {
        const tess_request *r = &tess_requests[i];
        sg_text(file, "  at (%.5f, %.5f, %.5f) weights %.5f %.5f %.5f %.5f\n", r->coords[0], r->coords[1],
                r->coords[2], r->weights[0], r->weights[1], r->weights[2], r->weights[3]);
    }
    tess_request_count = 0;
}

/* A tessellator with the drawing callbacks (and the edge-flag one if asked). */
static SG_UNUSED GLUtesselator *tess_new(int edge_flags)
{
    GLUtesselator *t = gluNewTess();
    if (!t)
        sg_fail("gluNewTess");
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)tess_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)tess_vertex);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)tess_end);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)tess_combine);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)tess_error);
    if (edge_flags)
        gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)tess_edge_flag);
    return t;
}

/* Tessellates one polygon: `ncontours` contours of counts[i] vertices taken in turn from `v` (x, y, z each). */
static SG_UNUSED void tess_polygon(GLUtesselator *t, GLdouble (*v)[3], const int *counts, int ncontours)
{
    int c, i, k = 0, total = 0;
    for (c = 0; c < ncontours; c++)
        total += counts[c];
    tess_verts = &v[0][0];
    tess_nverts = total;
    gluTessBeginPolygon(t, NULL);
    for (c = 0; c < ncontours; c++) {
        gluTessBeginContour(t);
        for (i = 0; i < counts[c]; i++, k++)
            gluTessVertex(t, v[k], v[k]);
        gluTessEndContour(t);
    }
    gluTessEndPolygon(t);
}

/* An orthographic W x H view in pixels, black background. */
static SG_UNUSED void tess_view(int w, int h)
{
    sg_make_context(w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

#endif /* SOFTGL_TESS_COMMON_H */

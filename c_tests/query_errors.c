/* query_errors: the query objects' errors and state as Mesa gives them: names, glIsQuery before and after the
 * first begin, the shared occlusion binding, target mismatches, glEndQuery without a query, deleting the active
 * query, glGetQueryiv and glGetQueryObject*v pnames, and every call between glBegin and glEnd.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_ANY_SAMPLES_PASSED
#define GL_ANY_SAMPLES_PASSED 0x8C2F
#endif
#ifndef GL_ANY_SAMPLES_PASSED_CONSERVATIVE
#define GL_ANY_SAMPLES_PASSED_CONSERVATIVE 0x8D6A
#endif
#ifndef GL_QUERY_TARGET
#define GL_QUERY_TARGET 0x82EA
#endif

#define T "errors"
#define E(label) sg_err(T, label)

int main(int argc, char **argv)
{
    GLuint q[4] = {0, 0, 0, 0};
    GLint v;
    GLuint uv;

    sg_init(argc, argv);
    sg_make_context(16, 16);

    glGenQueries(-1, q);
    E("gen -1");
    glGenQueries(3, q);
    E("gen 3");
    sg_text(T, "names %u %u %u\n", q[0], q[1], q[2]);
    sg_text(T, "is query (generated only) %d\n", glIsQuery(q[0]));
    glDeleteQueries(1, &q[1]);
    E("delete one");
    glGenQueries(1, &q[3]);
    sg_text(T, "next name %u\n", q[3]);
    glDeleteQueries(-1, q);
    E("delete -1");
    v = -7;
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    E("result of a query never begun");
    sg_text(T, "untouched %d\n", v);

    glBeginQuery(GL_SAMPLES_PASSED, 0);
    E("begin id 0");
    glBeginQuery(0x1234, q[0]);
    E("begin bad target");
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    E("begin");
    sg_text(T, "is query (active) %d\n", glIsQuery(q[0]));
    v = -7;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    E("current query");
    sg_text(T, "current SAMPLES_PASSED %d\n", v);
    v = -7;
    glGetQueryiv(GL_ANY_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    sg_text(T, "current ANY_SAMPLES_PASSED %d\n", v);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    E("begin while one is active");
    glBeginQuery(GL_ANY_SAMPLES_PASSED, q[2]);
    E("begin another occlusion target while one is active");
    glBeginQuery(GL_ANY_SAMPLES_PASSED, q[0]);
    E("begin the active one");
    v = -7;
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    E("result of the active query");
    sg_text(T, "untouched %d\n", v);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    E("end with the other target");
    glEndQuery(0x1234);
    E("end bad target");
    glBegin(GL_POINTS);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    E("end between begin and end");
    glEndQuery(GL_SAMPLES_PASSED);
    E("end");
    glEndQuery(GL_SAMPLES_PASSED);
    E("end again");
    sg_text(T, "is query (ended) %d\n", glIsQuery(q[0]));

    v = -7;
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    E("result");
    sg_text(T, "result %d\n", v);
    glGetQueryObjectiv(q[0], 0x1234, &v);
    E("bad pname");
    v = -7;
    glGetQueryObjectiv(q[0], GL_QUERY_TARGET, &v);
    E("GL_QUERY_TARGET");
    sg_text(T, "target 0x%x\n", v);
    glGetQueryObjectiv(0, GL_QUERY_RESULT, &v);
    E("result of id 0");
    glGetQueryObjectiv(999, GL_QUERY_RESULT, &v);
    E("result of an unused name");
    glGetQueryObjectiv(999, 0x1234, &v);
    E("bad pname of an unused name");

    /* A query keeps its first target. */
    glBeginQuery(GL_ANY_SAMPLES_PASSED, q[0]);
    E("begin with another target");
    sg_text(T, "%d\n", 0);

    /* An unused name becomes a query at its first begin; names go on after it. */
    glBeginQuery(GL_SAMPLES_PASSED, 50);
    E("begin unused name 50");
    sg_text(T, "is query 50 %d, 51 %d\n", glIsQuery(50), glIsQuery(51));
    glDeleteQueries(1, (GLuint[]){50});
    E("delete the active query");
    v = -7;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    sg_text(T, "current after delete %d, is query %d\n", v, glIsQuery(50));
    glEndQuery(GL_SAMPLES_PASSED);
    E("end after delete");
    glGenQueries(2, q);
    sg_text(T, "names after 50: %u %u\n", q[0], q[1]);

    glBeginQuery(GL_ANY_SAMPLES_PASSED_CONSERVATIVE, 60);
    E("begin conservative");
    glRectf(-1, -1, 1, 1);
    glEndQuery(GL_ANY_SAMPLES_PASSED_CONSERVATIVE);
    uv = 77;
    glGetQueryObjectuiv(60, GL_QUERY_RESULT, &uv);
    E("conservative result");
    sg_text(T, "conservative %u\n", uv);

    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    sg_text(T, "bits SAMPLES_PASSED %d\n", v);
    glGetQueryiv(GL_ANY_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    sg_text(T, "bits ANY_SAMPLES_PASSED %d\n", v);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    E("glGetQueryiv bad pname");
    glGetQueryiv(0x1234, GL_CURRENT_QUERY, &v);
    E("glGetQueryiv bad target");
    glGetIntegerv(GL_CURRENT_QUERY, &v);
    E("glGetIntegerv(GL_CURRENT_QUERY)");

    /* Between glBegin and glEnd every query call is GL_INVALID_OPERATION. */
    glBegin(GL_TRIANGLES);
    glGenQueries(1, q);
    glEnd();
    E("gen in begin/end");
    glBegin(GL_TRIANGLES);
    sg_text(T, "is query in begin/end %d\n", glIsQuery(60));
    glEnd();
    E("is query in begin/end");
    glBegin(GL_TRIANGLES);
    glBeginQuery(GL_SAMPLES_PASSED, 70);
    glEnd();
    E("begin query in begin/end");
    sg_text(T, "is query 70 %d\n", glIsQuery(70));
    glBegin(GL_TRIANGLES);
    glGetQueryObjectuiv(60, GL_QUERY_RESULT, &uv);
    glEnd();
    E("result in begin/end");
    glBegin(GL_TRIANGLES);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    glEnd();
    E("glGetQueryiv in begin/end");
    glBegin(GL_TRIANGLES);
    glDeleteQueries(1, (GLuint[]){60});
    glEnd();
    E("delete in begin/end");
    sg_text(T, "is query 60 %d\n", glIsQuery(60));
    return 0;
}

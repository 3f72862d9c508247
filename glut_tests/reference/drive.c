/*
 * drive.c: the freeglut side of tests/glut_compare.rs. An LD_PRELOAD shim that makes an unmodified freeglut program
 * follow the main-loop contract of softgl's headless GLUT (SOFTGL_GLUT_FRAMES / _TICK_MS / _OUTPUT / _EVENTS, the
 * iteration order and the event syntax, as softgl's GLUT documents them), so that the same program gives the same
 * frames, with the same names, under freeglut + Xvfb as under softgl's GLUT.
 *
 * Choices where the contract leaves room, the same as softgl's GLUT: the timers run in an iteration are those due
 * when the timer step starts (one a timer registers waits for the next iteration); key, special and menu-status
 * callbacks get the last scripted pointer position in that window (0,0 before any); every frame captured in the
 * iteration that reaches SOFTGL_GLUT_FRAMES is written. A scripted reshape resizes the X window and waits until
 * freeglut reports the new size, then rebinds the context so that Mesa sees it.
 *
 * Built by the test as `cc -shared -fPIC drive.c -o libglut_drive.so -ldl -lGL`; the real freeglut entry points
 * are reached with dlsym(RTLD_NEXT, ...). What it takes over:
 *  - glutMainLoop / glutMainLoopEvent: the contract's loop (clock i*T, reshape + visibility/status/entry for
 *    every window at i = 0, the scripted events, the timers due, idle, the posted redisplays), letting freeglut
 *    process its X events (real glutMainLoopEvent) at the start of each iteration; ends after the iteration of the
 *    N-th frame, on glutLeaveMainLoop, or when nothing more can happen; exits 0 unless GLUT_ACTION_ON_WINDOW_CLOSE
 *    is GLUT_ACTION_CONTINUE_EXECUTION or glutLeaveMainLoop was called.
 *  - every callback setter: the user's callbacks are kept here; freeglut gets only a no-op display and a no-op
 *    reshape per window (freeglut needs a display callback, and its default reshape would call glViewport when X
 *    resizes a window).
 *  - glutPostRedisplay, glutPostWindowRedisplay, glutTimerFunc, glutIdleFunc, glutGet(GLUT_ELAPSED_TIME) (the
 *    scripted clock), glutGetModifiers (the scripted modifiers), glutLeaveMainLoop, glutSetOption (to see
 *    GLUT_ACTION_ON_WINDOW_CLOSE), glutGet(GLUT_MENU_NUM_ITEMS).
 *  - the menu functions: a model of the menus (entries, submenus, attachments per window and button), so that
 *    `menu:` events call the right callback with glutGetMenu answering that menu. Each menu is also created (never
 *    filled nor attached) in freeglut, for its id and because freeglut gives every menu a window id.
 *  - glutSwapBuffers: for a double-buffered window, the back buffer is read (glReadPixels) before the real swap;
 *    the display callback of a single-buffered window: the front buffer is read after it returns (glFinish first).
 * Frames are written to SOFTGL_GLUT_OUTPUT (`%w` window id, `%f` frame number per window, 4 digits; `.pam` writes
 * PAM, anything else PNG with stored deflate blocks), rows top first, RGBA.
 *
 * Written for softgl; no code taken from freeglut (whose behaviour it works around, read from its documentation and
 * seen under Xvfb: e.g. freeglut sets the callbacks of its menu windows through the public glut*Func names, which
 * this shim passes on for windows it does not know).
 */
#define _GNU_SOURCE
#include <GL/freeglut.h>
#include <GL/gl.h>
#include <GL/glx.h>
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_WINDOWS 64
#define MAX_MENUS 64
#define MAX_ITEMS 64
#define MAX_TIMERS 256
#define MAX_EVENTS 512

static void die(const char *what, const char *detail) {
    fprintf(stderr, "glut_drive: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(70);
}

/* ---- the real freeglut ----------------------------------------------------------------------------------------- */

static void *real(const char *name) {
    void *p = dlsym(RTLD_NEXT, name);
    if (!p) die("freeglut has no", name);
    return p;
}
#define REAL(ret, name, args) \
    static ret(*real_##name) args;  \
    static ret(*get_##name(void)) args { \
        if (!real_##name) real_##name = (ret(*) args)real(#name); \
        return real_##name; \
    }
REAL(int, glutCreateWindow, (const char *))
REAL(int, glutCreateSubWindow, (int, int, int, int, int))
REAL(void, glutDestroyWindow, (int))
REAL(void, glutDisplayFunc, (void (*)(void)))
REAL(void, glutReshapeFunc, (void (*)(int, int)))
REAL(int, glutGet, (GLenum))
REAL(int, glutGetWindow, (void))
REAL(void, glutSetWindow, (int))
REAL(void, glutSwapBuffers, (void))
REAL(void, glutMainLoopEvent, (void))
REAL(void, glutReshapeWindow, (int, int))
REAL(void, glutSetOption, (GLenum, int))
REAL(int, glutCreateMenu, (void (*)(int)))
REAL(void, glutDestroyMenu, (int))

/* ---- the model ------------------------------------------------------------------------------------------------- */

typedef struct {
    int id, alive, double_buffered;
    int width, height;           /* the size the loop knows (creation, then reshape events) */
    int redisplay;
    int exposed;                 /* freeglut called our no-op display: the X window is mapped */
    int frames;
    int menu[3];                 /* attached menu per button (0 none) */
    int mouse_x, mouse_y;
    void (*display)(void);
    void (*reshape)(int, int);
    void (*keyboard)(unsigned char, int, int);
    void (*keyboard_up)(unsigned char, int, int);
    void (*special)(int, int, int);
    void (*special_up)(int, int, int);
    void (*mouse)(int, int, int, int);
    void (*motion)(int, int);
    void (*passive)(int, int);
    void (*visibility)(int);
    void (*window_status)(int);
    void (*entry)(int);
} GWin;

typedef struct {
    char *label;
    int value;    /* the value passed to the callback, or the submenu id */
    int submenu;  /* 1 when `value` is a submenu */
} Item;

typedef struct {
    int id, alive;
    void (*callback)(int);
    int n;
    Item items[MAX_ITEMS];
} Menu;

typedef struct {
    long due;
    long seq;
    void (*fn)(int);
    int value, window;
} Timer;

typedef struct {
    long iter;
    char text[96];
} Event;

static GWin windows[MAX_WINDOWS];
static int nwindows;
static Menu menus[MAX_MENUS];
static int nmenus, current_menu;
static Timer timers[MAX_TIMERS];
static int ntimers;
static long timer_seq;
static Event events[MAX_EVENTS];
static int nevents, next_event;
static void (*idle)(void);
static void (*menu_status)(int, int, int);
static void (*menu_state)(int);
static long clock_ms;       /* 0 until the loop starts */
static long tick_ms = 40;
static long frames_wanted = 1;
static long frames_total;
static const char *output_pattern = "glut_%w_%f.png";
static int modifiers;       /* while a scripted callback runs */
static int in_event;
static int leave_loop;
static int action_on_close = GLUT_ACTION_EXIT;
static long iteration;
static int loop_started, configured;

static GWin *window_by_id(int id) {
    for (int i = 0; i < nwindows; i++)
        if (windows[i].id == id && windows[i].alive) return &windows[i];
    return NULL;
}

static GWin *current_window(void) { return window_by_id(get_glutGetWindow()()); }

static Menu *menu_by_id(int id) {
    for (int i = 0; i < nmenus; i++)
        if (menus[i].id == id && menus[i].alive) return &menus[i];
    return NULL;
}

/* ---- configuration --------------------------------------------------------------------------------------------- */

static void configure(void) {
    if (configured) return;
    configured = 1;
    const char *s;
    if ((s = getenv("SOFTGL_GLUT_FRAMES")) && *s) frames_wanted = atol(s);
    if ((s = getenv("SOFTGL_GLUT_TICK_MS")) && *s) tick_ms = atol(s);
    if ((s = getenv("SOFTGL_GLUT_OUTPUT")) && *s) output_pattern = s;
    if ((s = getenv("SOFTGL_GLUT_EVENTS")) && *s) {
        const char *p = s;
        while (*p) {
            const char *end = strchr(p, ';');
            size_t len = end ? (size_t)(end - p) : strlen(p);
            if (len > 0) {
                if (nevents == MAX_EVENTS) die("too many events", NULL);
                char item[128];
                if (len >= sizeof item) die("event too long", p);
                memcpy(item, p, len);
                item[len] = 0;
                char *colon = strchr(item, ':');
                if (!colon) die("event without ITER:", item);
                *colon = 0;
                char *num_end;
                long it = strtol(item, &num_end, 10);
                if (*num_end || num_end == item || it < 0) die("bad event iteration", item);
                events[nevents].iter = it;
                snprintf(events[nevents].text, sizeof events[nevents].text, "%s", colon + 1);
                nevents++;
            }
            p += len + (end ? 1 : 0);
        }
        /* Delivered in script order within an iteration: a stable sort by iteration. */
        for (int i = 1; i < nevents; i++)
            for (int j = i; j > 0 && events[j - 1].iter > events[j].iter; j--) {
                Event t = events[j];
                events[j] = events[j - 1];
                events[j - 1] = t;
            }
    }
}

/* ---- images ---------------------------------------------------------------------------------------------------- */

static uint32_t crc_table[256];
static uint32_t crc(uint32_t c, const unsigned char *p, size_t n) {
    if (!crc_table[1])
        for (uint32_t i = 0; i < 256; i++) {
            uint32_t v = i;
            for (int k = 0; k < 8; k++) v = (v & 1) ? 0xEDB88320u ^ (v >> 1) : v >> 1;
            crc_table[i] = v;
        }
    c ^= 0xFFFFFFFFu;
    while (n--) c = crc_table[(c ^ *p++) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

static void be32(unsigned char *p, uint32_t v) {
    p[0] = v >> 24; p[1] = v >> 16; p[2] = v >> 8; p[3] = v;
}

static void chunk(FILE *f, const char *type, const unsigned char *data, size_t n) {
    unsigned char head[8];
    be32(head, (uint32_t)n);
    memcpy(head + 4, type, 4);
    fwrite(head, 1, 8, f);
    if (n) fwrite(data, 1, n, f);
    uint32_t c = crc(crc(0, (const unsigned char *)type, 4), data, n);
    unsigned char tail[4];
    be32(tail, c);
    fwrite(tail, 1, 4, f);
}

/* RGBA rows top first. PNG: zlib stream of stored (uncompressed) deflate blocks. */
static void write_png(FILE *f, int w, int h, const unsigned char *rgba) {
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    fwrite(sig, 1, 8, f);
    unsigned char ihdr[13];
    be32(ihdr, w);
    be32(ihdr + 4, h);
    ihdr[8] = 8; ihdr[9] = 6; ihdr[10] = 0; ihdr[11] = 0; ihdr[12] = 0;
    chunk(f, "IHDR", ihdr, 13);
    size_t raw_len = (size_t)h * (1 + (size_t)w * 4);
    unsigned char *raw = malloc(raw_len);
    for (int y = 0; y < h; y++) {
        raw[y * (1 + (size_t)w * 4)] = 0;
        memcpy(raw + y * (1 + (size_t)w * 4) + 1, rgba + (size_t)y * w * 4, (size_t)w * 4);
    }
    size_t blocks = raw_len / 65535 + 1;
    size_t z_len = 2 + raw_len + blocks * 5 + 4;
    unsigned char *z = malloc(z_len), *q = z;
    *q++ = 0x78; *q++ = 0x01;
    size_t at = 0;
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < raw_len; i++) {
        a = (a + raw[i]) % 65521;
        b = (b + a) % 65521;
    }
    do {
        size_t n = raw_len - at > 65535 ? 65535 : raw_len - at;
        *q++ = (at + n == raw_len) ? 1 : 0;
        *q++ = n & 0xFF; *q++ = n >> 8;
        *q++ = ~n & 0xFF; *q++ = (~n >> 8) & 0xFF;
        memcpy(q, raw + at, n);
        q += n;
        at += n;
    } while (at < raw_len);
    be32(q, (b << 16) | a);
    q += 4;
    chunk(f, "IDAT", z, (size_t)(q - z));
    chunk(f, "IEND", NULL, 0);
    free(raw);
    free(z);
}

static void write_frame(GWin *win, const unsigned char *rgba_bottom_up, int w, int h) {
    char path[4096];
    size_t n = 0;
    for (const char *p = output_pattern; *p && n < sizeof path - 16; p++) {
        if (p[0] == '%' && p[1] == 'w') {
            n += snprintf(path + n, sizeof path - n, "%d", win->id);
            p++;
        } else if (p[0] == '%' && p[1] == 'f') {
            n += snprintf(path + n, sizeof path - n, "%04d", win->frames);
            p++;
        } else {
            path[n++] = *p;
        }
    }
    path[n] = 0;
    unsigned char *top = malloc((size_t)w * h * 4);
    for (int y = 0; y < h; y++)
        memcpy(top + (size_t)y * w * 4, rgba_bottom_up + (size_t)(h - 1 - y) * w * 4, (size_t)w * 4);
    FILE *f = fopen(path, "wb");
    if (!f) die("cannot write", path);
    if (n >= 4 && strcmp(path + n - 4, ".pam") == 0) {
        fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
        fwrite(top, 1, (size_t)w * h * 4, f);
    } else {
        write_png(f, w, h, top);
    }
    fclose(f);
    free(top);
    win->frames++;
    frames_total++;
}

/* Reads the current window's `buffer` (GL_BACK or GL_FRONT) without disturbing the program's GL state. */
static void capture(GWin *win, GLenum buffer) {
    int w = get_glutGet()(GLUT_WINDOW_WIDTH), h = get_glutGet()(GLUT_WINDOW_HEIGHT);
    if (w <= 0 || h <= 0) return;
    unsigned char *px = malloc((size_t)w * h * 4);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
    glPixelStorei(GL_PACK_LSB_FIRST, 0);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    static const GLenum scales[] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE};
    static const GLenum biases[] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS};
    for (int i = 0; i < 4; i++) {
        glPixelTransferf(scales[i], 1.0f);
        glPixelTransferf(biases[i], 0.0f);
    }
    glReadBuffer(buffer);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glPopClientAttrib();
    glPopAttrib();
    write_frame(win, px, w, h);
    free(px);
}

/* ---- windows --------------------------------------------------------------------------------------------------- */

static void noop_display(void) {
    GWin *w = current_window();
    if (w) w->exposed = 1;
}
static void noop_reshape(int w, int h) { (void)w; (void)h; }

static int add_window(int id, int w, int h) {
    configure();
    if (nwindows == MAX_WINDOWS) die("too many windows", NULL);
    GWin *win = &windows[nwindows++];
    memset(win, 0, sizeof *win);
    win->id = id;
    win->alive = 1;
    win->width = w;
    win->height = h;
    win->double_buffered = get_glutGet()(GLUT_WINDOW_DOUBLEBUFFER);
    get_glutDisplayFunc()(noop_display);
    get_glutReshapeFunc()(noop_reshape);
    return id;
}

int glutCreateWindow(const char *title) {
    int id = get_glutCreateWindow()(title);
    return add_window(id, get_glutGet()(GLUT_INIT_WINDOW_WIDTH), get_glutGet()(GLUT_INIT_WINDOW_HEIGHT));
}

int glutCreateSubWindow(int parent, int x, int y, int w, int h) {
    int id = get_glutCreateSubWindow()(parent, x, y, w, h);
    return add_window(id, w, h);
}

void glutDestroyWindow(int id) {
    GWin *w = window_by_id(id);
    if (w) w->alive = 0;
    get_glutDestroyWindow()(id);
}

typedef void (*VoidFn)(void);
typedef void (*SizeFn)(int, int);
typedef void (*KeyFn)(unsigned char, int, int);
typedef void (*SpecialFn)(int, int, int);
typedef void (*MouseFn)(int, int, int, int);
typedef void (*IntFn)(int);
/* A window freeglut made for itself (each menu's) gets its callbacks from freeglut's code through these same
   public names: those go to freeglut. */
#define SETTER(name, field, type)                           \
    void name(type fn) {                                    \
        static void (*real_fn)(type);                       \
        GWin *w = current_window();                         \
        if (w) {                                            \
            w->field = fn;                                  \
            return;                                         \
        }                                                   \
        if (!real_fn) real_fn = (void (*)(type))real(#name); \
        real_fn(fn);                                        \
    }
SETTER(glutDisplayFunc, display, VoidFn)
SETTER(glutReshapeFunc, reshape, SizeFn)
SETTER(glutKeyboardFunc, keyboard, KeyFn)
SETTER(glutKeyboardUpFunc, keyboard_up, KeyFn)
SETTER(glutSpecialFunc, special, SpecialFn)
SETTER(glutSpecialUpFunc, special_up, SpecialFn)
SETTER(glutMouseFunc, mouse, MouseFn)
SETTER(glutMotionFunc, motion, SizeFn)
SETTER(glutPassiveMotionFunc, passive, SizeFn)
SETTER(glutVisibilityFunc, visibility, IntFn)
SETTER(glutWindowStatusFunc, window_status, IntFn)
SETTER(glutEntryFunc, entry, IntFn)

void glutIdleFunc(void (*fn)(void)) { idle = fn; }
void glutMenuStatusFunc(void (*fn)(int, int, int)) { menu_status = fn; }
void glutMenuStateFunc(void (*fn)(int)) { menu_state = fn; }

void glutTimerFunc(unsigned int msecs, void (*fn)(int), int value) {
    if (!fn) return;
    if (ntimers == MAX_TIMERS) die("too many timers", NULL);
    timers[ntimers++] = (Timer){clock_ms + (long)msecs, timer_seq++, fn, value, get_glutGetWindow()()};
}

void glutPostRedisplay(void) {
    GWin *w = current_window();
    if (w) w->redisplay = 1;
}

void glutPostWindowRedisplay(int id) {
    GWin *w = window_by_id(id);
    if (w) w->redisplay = 1;
}

void glutSwapBuffers(void) {
    GWin *w = current_window();
    if (w && w->double_buffered) {
        glFinish();
        capture(w, GL_BACK);
    }
    get_glutSwapBuffers()();
}

int glutGet(GLenum what) {
    if (what == GLUT_ELAPSED_TIME) return (int)clock_ms;
    if (what == GLUT_MENU_NUM_ITEMS) {
        Menu *m = menu_by_id(current_menu);
        return m ? m->n : 0;
    }
    return get_glutGet()(what);
}

/* Outside a scripted key, special or mouse callback freeglut's own answer (a warning and -1). */
int glutGetModifiers(void) {
    static int (*real_fn)(void);
    if (in_event) return modifiers;
    if (!real_fn) real_fn = (int (*)(void))real("glutGetModifiers");
    return real_fn();
}

void glutLeaveMainLoop(void) { leave_loop = 1; }

void glutSetOption(GLenum what, int value) {
    if (what == GLUT_ACTION_ON_WINDOW_CLOSE) action_on_close = value;
    get_glutSetOption()(what, value);
}

/* ---- menus ----------------------------------------------------------------------------------------------------- */

static void noop_menu(int value) { (void)value; }

int glutCreateMenu(void (*callback)(int)) {
    if (nmenus == MAX_MENUS) die("too many menus", NULL);
    /* freeglut's own menu, never attached, gives the id (and takes the window id freeglut gives each menu's
       window, so that windows created later get freeglut's ids). */
    int cur = get_glutGetWindow()();
    int id = get_glutCreateMenu()(noop_menu);
    if (cur && window_by_id(cur) && get_glutGetWindow()() != cur) get_glutSetWindow()(cur);
    Menu *m = &menus[nmenus++];
    memset(m, 0, sizeof *m);
    m->id = id;
    m->alive = 1;
    m->callback = callback;
    current_menu = m->id;
    return m->id;
}

void glutDestroyMenu(int id) {
    Menu *m = menu_by_id(id);
    if (m) {
        m->alive = 0;
        get_glutDestroyMenu()(id);
    }
    if (current_menu == id) current_menu = 0;
}

int glutGetMenu(void) { return current_menu; }

void glutSetMenu(int id) {
    if (menu_by_id(id)) current_menu = id;
}

static void add_item(const char *label, int value, int submenu) {
    Menu *m = menu_by_id(current_menu);
    if (!m || m->n == MAX_ITEMS) return;
    m->items[m->n++] = (Item){strdup(label ? label : ""), value, submenu};
}

void glutAddMenuEntry(const char *label, int value) { add_item(label, value, 0); }
void glutAddSubMenu(const char *label, int submenu) { add_item(label, submenu, 1); }

static void change_item(int item, const char *label, int value, int submenu) {
    Menu *m = menu_by_id(current_menu);
    if (!m || item < 1 || item > m->n) return;
    free(m->items[item - 1].label);
    m->items[item - 1] = (Item){strdup(label ? label : ""), value, submenu};
}

void glutChangeToMenuEntry(int item, const char *label, int value) { change_item(item, label, value, 0); }
void glutChangeToSubMenu(int item, const char *label, int submenu) { change_item(item, label, submenu, 1); }

void glutRemoveMenuItem(int item) {
    Menu *m = menu_by_id(current_menu);
    if (!m || item < 1 || item > m->n) return;
    free(m->items[item - 1].label);
    memmove(&m->items[item - 1], &m->items[item], (size_t)(m->n - item) * sizeof(Item));
    m->n--;
}

static int button_index(int button) {
    return button == GLUT_LEFT_BUTTON ? 0 : button == GLUT_MIDDLE_BUTTON ? 1 : button == GLUT_RIGHT_BUTTON ? 2 : -1;
}

void glutAttachMenu(int button) {
    GWin *w = current_window();
    int b = button_index(button);
    if (w && b >= 0 && menu_by_id(current_menu)) w->menu[b] = current_menu;
}

void glutDetachMenu(int button) {
    GWin *w = current_window();
    int b = button_index(button);
    if (w && b >= 0) w->menu[b] = 0;
}

/* ---- the loop -------------------------------------------------------------------------------------------------- */

static void make_current(GWin *w) { get_glutSetWindow()(w->id); }

/* Lets freeglut handle its X events, keeping the current window. */
static void pump(void) {
    int cur = get_glutGetWindow()();
    get_glutMainLoopEvent()();
    if (cur && window_by_id(cur)) get_glutSetWindow()(cur);
}

static double now_s(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

/* Waits (at most 5 s) until freeglut has shown every window (its first Expose reached our no-op display). */
static void wait_mapped(void) {
    double start = now_s();
    for (;;) {
        int all = 1;
        for (int i = 0; i < nwindows; i++)
            if (windows[i].alive && !windows[i].exposed) all = 0;
        if (all) return;
        if (now_s() - start > 5.0) die("windows not mapped by the X server within 5 s", NULL);
        pump();
        struct timespec ms = {0, 1000000};
        nanosleep(&ms, NULL);
    }
}

static void do_reshape(GWin *w) {
    make_current(w);
    if (w->reshape)
        w->reshape(w->width, w->height);
    else
        glViewport(0, 0, w->width, w->height);
}

/* The X window must really have the new size before anything is drawn into it. */
static void resize(GWin *w, int width, int height) {
    make_current(w);
    get_glutReshapeWindow()(width, height);
    double start = now_s();
    while (get_glutGet()(GLUT_WINDOW_WIDTH) != width || get_glutGet()(GLUT_WINDOW_HEIGHT) != height) {
        if (now_s() - start > 5.0) die("the X server did not resize a window within 5 s", NULL);
        pump();
        make_current(w);
        struct timespec ms = {0, 1000000};
        nanosleep(&ms, NULL);
    }
    w->width = width;
    w->height = height;
    /* Mesa's GLX learns a drawable's new size when it validates it; for the front buffer of a single-buffered
       window that may be later than the next glReadPixels. Rebinding the context makes it look now. */
    Display *dpy = glXGetCurrentDisplay();
    GLXDrawable drawable = glXGetCurrentDrawable();
    GLXContext ctx = glXGetCurrentContext();
    if (dpy && drawable && ctx) {
        glXMakeCurrent(dpy, None, NULL);
        glXMakeCurrent(dpy, drawable, ctx);
    }
}

static int special_code(const char *name) {
    static const struct { const char *name; int code; } keys[] = {
        {"F1", GLUT_KEY_F1}, {"F2", GLUT_KEY_F2}, {"F3", GLUT_KEY_F3}, {"F4", GLUT_KEY_F4},
        {"F5", GLUT_KEY_F5}, {"F6", GLUT_KEY_F6}, {"F7", GLUT_KEY_F7}, {"F8", GLUT_KEY_F8},
        {"F9", GLUT_KEY_F9}, {"F10", GLUT_KEY_F10}, {"F11", GLUT_KEY_F11}, {"F12", GLUT_KEY_F12},
        {"LEFT", GLUT_KEY_LEFT}, {"UP", GLUT_KEY_UP}, {"RIGHT", GLUT_KEY_RIGHT}, {"DOWN", GLUT_KEY_DOWN},
        {"PAGE_UP", GLUT_KEY_PAGE_UP}, {"PAGE_DOWN", GLUT_KEY_PAGE_DOWN}, {"HOME", GLUT_KEY_HOME},
        {"END", GLUT_KEY_END}, {"INSERT", GLUT_KEY_INSERT},
    };
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (strcmp(keys[i].name, name) == 0) return keys[i].code;
    die("unknown special key", name);
    return 0;
}

/* Splits off `+shift` / `+ctrl` / `+alt` suffixes (from the end) into the modifier mask; never the first character. */
static int strip_modifiers(char *s) {
    int mods = 0;
    for (;;) {
        char *plus = strrchr(s, '+');
        if (!plus || plus == s) return mods;
        if (strcmp(plus, "+shift") == 0) mods |= GLUT_ACTIVE_SHIFT;
        else if (strcmp(plus, "+ctrl") == 0) mods |= GLUT_ACTIVE_CTRL;
        else if (strcmp(plus, "+alt") == 0) mods |= GLUT_ACTIVE_ALT;
        else return mods;
        *plus = 0;
    }
}

static GWin *first_window(void) {
    for (int i = 0; i < nwindows; i++)
        if (windows[i].alive) return &windows[i];
    return NULL;
}

static void choose_menu(GWin *w, int button, const char *path) {
    int b = button_index(button);
    Menu *m = b >= 0 ? menu_by_id(w->menu[b]) : NULL;
    if (!m) return;
    /* Walk I/J/...: every step but the last must name a submenu. */
    const char *p = path;
    Item *item = NULL;
    for (;;) {
        char *end;
        long i = strtol(p, &end, 10);
        if (end == p || i < 1 || i > m->n) die("menu entry out of range", path);
        item = &m->items[i - 1];
        if (*end == '/') {
            if (!item->submenu) die("menu path goes through an entry that is not a submenu", path);
            m = menu_by_id(item->value);
            if (!m) return;
            p = end + 1;
            continue;
        }
        if (*end) die("bad menu path", path);
        break;
    }
    if (item->submenu) return; /* choosing a submenu entry itself does nothing */
    make_current(w);
    if (menu_status) menu_status(GLUT_MENU_IN_USE, w->mouse_x, w->mouse_y);
    if (menu_state) menu_state(GLUT_MENU_IN_USE);
    make_current(w);
    int saved = current_menu;
    current_menu = m->id;
    if (m->callback) m->callback(item->value);
    if (menu_by_id(saved)) current_menu = saved;
    make_current(w);
    if (menu_status) menu_status(GLUT_MENU_NOT_IN_USE, w->mouse_x, w->mouse_y);
    if (menu_state) menu_state(GLUT_MENU_NOT_IN_USE);
}

static void deliver(const char *text) {
    char ev[96];
    snprintf(ev, sizeof ev, "%s", text);
    GWin *w = NULL;
    char *at = strrchr(ev, '@');
    if (at && at != ev) {
        w = window_by_id(atoi(at + 1));
        *at = 0;
        if (!w) return;
    } else {
        w = first_window();
    }
    if (!w) return;
    char *colon = strchr(ev, ':');
    if (!colon) die("bad event", text);
    *colon = 0;
    const char *kind = ev;
    char *arg = colon + 1;
    int mods = 0;
    if (!strcmp(kind, "key") || !strcmp(kind, "keyup") || !strcmp(kind, "special") || !strcmp(kind, "specialup") ||
        !strcmp(kind, "mouse"))
        mods = strip_modifiers(arg); /* stops at the first character: a key's own character may be '+' */
    make_current(w);
    modifiers = mods;
    in_event = 1;
    if (!strcmp(kind, "key") || !strcmp(kind, "keyup")) {
        unsigned char c = arg[0] == '#' && arg[1] ? (unsigned char)atoi(arg + 1) : (unsigned char)arg[0];
        void (*fn)(unsigned char, int, int) = !strcmp(kind, "key") ? w->keyboard : w->keyboard_up;
        if (fn) fn(c, w->mouse_x, w->mouse_y);
    } else if (!strcmp(kind, "special") || !strcmp(kind, "specialup")) {
        int code = special_code(arg);
        void (*fn)(int, int, int) = !strcmp(kind, "special") ? w->special : w->special_up;
        if (fn) fn(code, w->mouse_x, w->mouse_y);
    } else if (!strcmp(kind, "mouse")) {
        char button[16], state[16];
        int x, y;
        if (sscanf(arg, "%15[a-z]:%15[a-z]:%d,%d", button, state, &x, &y) != 4) die("bad mouse event", text);
        int b = !strcmp(button, "left") ? GLUT_LEFT_BUTTON
                : !strcmp(button, "middle") ? GLUT_MIDDLE_BUTTON
                : !strcmp(button, "right") ? GLUT_RIGHT_BUTTON : -1;
        int s = !strcmp(state, "down") ? GLUT_DOWN : !strcmp(state, "up") ? GLUT_UP : -1;
        if (b < 0 || s < 0) die("bad mouse event", text);
        w->mouse_x = x;
        w->mouse_y = y;
        if (w->mouse) w->mouse(b, s, x, y);
    } else if (!strcmp(kind, "motion") || !strcmp(kind, "passive")) {
        int x, y;
        if (sscanf(arg, "%d,%d", &x, &y) != 2) die("bad motion event", text);
        w->mouse_x = x;
        w->mouse_y = y;
        void (*fn)(int, int) = !strcmp(kind, "motion") ? w->motion : w->passive;
        if (fn) fn(x, y);
    } else if (!strcmp(kind, "menu")) {
        char button[16];
        int n = 0;
        if (sscanf(arg, "%15[a-z]:%n", button, &n) != 1 || !n) die("bad menu event", text);
        int b = !strcmp(button, "left") ? GLUT_LEFT_BUTTON
                : !strcmp(button, "middle") ? GLUT_MIDDLE_BUTTON
                : !strcmp(button, "right") ? GLUT_RIGHT_BUTTON : -1;
        if (b < 0) die("bad menu button", text);
        in_event = 0;
        choose_menu(w, b, arg + n);
    } else if (!strcmp(kind, "reshape")) {
        int width, height;
        if (sscanf(arg, "%d,%d", &width, &height) != 2 || width <= 0 || height <= 0) die("bad reshape", text);
        in_event = 0;
        resize(w, width, height);
        do_reshape(w);
        w->redisplay = 1;
    } else {
        die("unknown event", text);
    }
    in_event = 0;
    modifiers = 0;
}

static int timer_cmp(const void *a, const void *b) {
    const Timer *x = a, *y = b;
    if (x->due != y->due) return x->due < y->due ? -1 : 1;
    return x->seq < y->seq ? -1 : x->seq > y->seq;
}

static void run_timers(void) {
    /* The timers due when this step starts; one registered by a timer waits for the next iteration. */
    qsort(timers, (size_t)ntimers, sizeof(Timer), timer_cmp);
    int due = 0;
    while (due < ntimers && timers[due].due <= clock_ms) due++;
    Timer now[MAX_TIMERS];
    memcpy(now, timers, (size_t)due * sizeof(Timer));
    memmove(timers, timers + due, (size_t)(ntimers - due) * sizeof(Timer));
    ntimers -= due;
    for (int i = 0; i < due; i++) {
        GWin *w = window_by_id(now[i].window);
        if (w) make_current(w);
        now[i].fn(now[i].value);
    }
}

/* One iteration; returns 0 when the loop is over. */
static int iterate(void) {
    configure();
    if (!loop_started) {
        loop_started = 1;
        wait_mapped();
    }
    clock_ms = iteration * tick_ms;
    pump();
    if (iteration == 0)
        for (int i = 0; i < nwindows; i++) {
            GWin *w = &windows[i];
            if (!w->alive) continue;
            do_reshape(w);
            make_current(w);
            if (w->visibility) w->visibility(GLUT_VISIBLE);
            make_current(w);
            if (w->window_status) w->window_status(GLUT_FULLY_RETAINED);
            make_current(w);
            if (w->entry) w->entry(GLUT_ENTERED);
            w->redisplay = 1;
        }
    while (next_event < nevents && events[next_event].iter == iteration) deliver(events[next_event++].text);
    /* Events scheduled for iterations already past (none, as the list is sorted) are skipped. */
    while (next_event < nevents && events[next_event].iter < iteration) next_event++;
    if (!leave_loop) run_timers();
    if (!leave_loop && idle) idle();
    for (int i = 0; i < nwindows && !leave_loop; i++) {
        GWin *w = &windows[i];
        if (!w->alive || !w->redisplay) continue;
        w->redisplay = 0;
        make_current(w);
        if (w->display) {
            w->display();
            if (!w->double_buffered && window_by_id(w->id)) {
                make_current(w);
                glFinish();
                capture(w, GL_FRONT);
            }
        }
    }
    iteration++;
    if (leave_loop || frames_total >= frames_wanted) return 0;
    int pending = idle != NULL || ntimers > 0 || next_event < nevents;
    for (int i = 0; i < nwindows; i++)
        if (windows[i].alive && windows[i].redisplay) pending = 1;
    return pending;
}

void glutMainLoopEvent(void) {
    iterate();
}

void glutMainLoop(void) {
    while (iterate()) {
    }
    fflush(stdout);
    if (leave_loop || action_on_close == GLUT_ACTION_CONTINUE_EXECUTION) return;
    exit(0);
}

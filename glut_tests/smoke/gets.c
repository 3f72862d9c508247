/* glutGet, glutDeviceGet and glutLayerGet for windows of several display modes, printed for comparing softgl's
 * GLUT with freeglut under Xvfb. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
static void d(void) {}
static const struct { GLenum e; const char *n; } q[] = {
    {GLUT_WINDOW_X, "x"}, {GLUT_WINDOW_Y, "y"}, {GLUT_WINDOW_WIDTH, "w"}, {GLUT_WINDOW_HEIGHT, "h"},
    {GLUT_WINDOW_BORDER_WIDTH, "border"}, {GLUT_WINDOW_HEADER_HEIGHT, "header"},
    {GLUT_WINDOW_BUFFER_SIZE, "bufsize"}, {GLUT_WINDOW_STENCIL_SIZE, "stencil"}, {GLUT_WINDOW_DEPTH_SIZE, "depth"},
    {GLUT_WINDOW_RED_SIZE, "red"}, {GLUT_WINDOW_GREEN_SIZE, "green"}, {GLUT_WINDOW_BLUE_SIZE, "blue"},
    {GLUT_WINDOW_ALPHA_SIZE, "alpha"}, {GLUT_WINDOW_ACCUM_RED_SIZE, "ar"}, {GLUT_WINDOW_ACCUM_GREEN_SIZE, "ag"},
    {GLUT_WINDOW_ACCUM_BLUE_SIZE, "ab"}, {GLUT_WINDOW_ACCUM_ALPHA_SIZE, "aa"}, {GLUT_WINDOW_DOUBLEBUFFER, "double"},
    {GLUT_WINDOW_RGBA, "rgba"}, {GLUT_WINDOW_PARENT, "parent"}, {GLUT_WINDOW_NUM_CHILDREN, "children"},
    {GLUT_WINDOW_COLORMAP_SIZE, "cmap"}, {GLUT_WINDOW_NUM_SAMPLES, "samples"}, {GLUT_WINDOW_STEREO, "stereo"},
    {GLUT_WINDOW_CURSOR, "cursor"}, {GLUT_SCREEN_WIDTH, "sw"}, {GLUT_SCREEN_HEIGHT, "sh"},
    {GLUT_SCREEN_WIDTH_MM, "swmm"}, {GLUT_SCREEN_HEIGHT_MM, "shmm"}, {GLUT_MENU_NUM_ITEMS, "items"},
    {GLUT_DISPLAY_MODE_POSSIBLE, "possible"}, {GLUT_INIT_WINDOW_X, "ix"}, {GLUT_INIT_WINDOW_Y, "iy"},
    {GLUT_INIT_WINDOW_WIDTH, "iw"}, {GLUT_INIT_WINDOW_HEIGHT, "ih"}, {GLUT_INIT_DISPLAY_MODE, "imode"},
    {GLUT_INIT_STATE, "init"}, {GLUT_VERSION, "version"}, {GLUT_WINDOW_FORMAT_ID, "format"},
    {GLUT_ACTION_ON_WINDOW_CLOSE, "action"}, {GLUT_RENDERING_CONTEXT, "ctx"}, {GLUT_DIRECT_RENDERING, "direct"},
    {GLUT_FULL_SCREEN, "full"}, {GLUT_INIT_MAJOR_VERSION, "major"}, {GLUT_INIT_MINOR_VERSION, "minor"},
    {GLUT_INIT_FLAGS, "flags"}, {GLUT_INIT_PROFILE, "profile"}, {GLUT_MULTISAMPLE, "ms"},
    {GLUT_SKIP_STALE_MOTION_EVENTS, "stale"}, {GLUT_GEOMETRY_VISUALIZE_NORMALS, "normals"},
    {GLUT_STROKE_FONT_DRAW_JOIN_DOTS, "dots"}, {GLUT_AUX, "aux"}, {GLUT_WINDOW_SRGB, "srgb"}};
static const struct { GLenum e; const char *n; } dq[] = {
    {GLUT_HAS_KEYBOARD, "kbd"}, {GLUT_HAS_MOUSE, "mouse"}, {GLUT_HAS_SPACEBALL, "spaceball"},
    {GLUT_HAS_DIAL_AND_BUTTON_BOX, "dials"}, {GLUT_HAS_TABLET, "tablet"}, {GLUT_NUM_MOUSE_BUTTONS, "buttons"},
    {GLUT_NUM_SPACEBALL_BUTTONS, "sbb"}, {GLUT_NUM_BUTTON_BOX_BUTTONS, "bbb"}, {GLUT_NUM_DIALS, "ndials"},
    {GLUT_NUM_TABLET_BUTTONS, "tb"}, {GLUT_DEVICE_IGNORE_KEY_REPEAT, "ignore"}, {GLUT_DEVICE_KEY_REPEAT, "repeat"},
    {GLUT_HAS_JOYSTICK, "joy"}, {GLUT_OWNS_JOYSTICK, "ownjoy"}, {GLUT_JOYSTICK_BUTTONS, "jb"},
    {GLUT_JOYSTICK_AXES, "jaxes"}, {GLUT_JOYSTICK_POLL_RATE, "jpoll"}};
static const struct { GLenum e; const char *n; } lq[] = {
    {GLUT_OVERLAY_POSSIBLE, "possible"}, {GLUT_LAYER_IN_USE, "inuse"}, {GLUT_HAS_OVERLAY, "has"},
    {GLUT_TRANSPARENT_INDEX, "transparent"}, {GLUT_NORMAL_DAMAGED, "ndamaged"}, {GLUT_OVERLAY_DAMAGED, "odamaged"}};
static void dump(const char *when) {
    unsigned i;
    printf("%s:", when);
    for (i = 0; i < sizeof q / sizeof q[0]; i++) printf(" %s=%d", q[i].n, glutGet(q[i].e));
    printf("\n device:");
    for (i = 0; i < sizeof dq / sizeof dq[0]; i++) printf(" %s=%d", dq[i].n, glutDeviceGet(dq[i].e));
    printf("\n layer:");
    for (i = 0; i < sizeof lq / sizeof lq[0]; i++) printf(" %s=%d", lq[i].n, glutLayerGet(lq[i].e));
    printf("\n");
}
int main(int argc, char **argv) {
    static const unsigned modes[] = {GLUT_RGB | GLUT_SINGLE, GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH,
        GLUT_RGBA | GLUT_ALPHA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL | GLUT_ACCUM};
    unsigned i;
    glutInit(&argc, argv);
    /* (freeglut 3.4 crashes on some window queries without a window: only these before the first.) */
    printf("no window: sw=%d sh=%d init=%d imode=%d w=%d\n", glutGet(GLUT_SCREEN_WIDTH), glutGet(GLUT_SCREEN_HEIGHT),
           glutGet(GLUT_INIT_STATE), glutGet(GLUT_INIT_DISPLAY_MODE), glutGet(GLUT_WINDOW_WIDTH));
    for (i = 0; i < 3; i++) {
        char name[32];
        glutInitDisplayMode(modes[i]);
        if (i == 1) glutInitWindowSize(200, 150);
        if (i == 2) glutInitWindowPosition(30, 40);
        glutCreateWindow("gets");
        glutDisplayFunc(d);
        sprintf(name, "mode %u", modes[i]);
        dump(name);
    }
    glutInitDisplayString("rgba double depth>=16 stencil");
    printf("display string mode %d possible %d\n", glutGet(GLUT_INIT_DISPLAY_MODE), glutGet(GLUT_DISPLAY_MODE_POSSIBLE));
    glutInitDisplayMode(GLUT_INDEX);
    printf("index possible %d\n", glutGet(GLUT_DISPLAY_MODE_POSSIBLE));
    printf("ext GL_ARB_multitexture %d nope %d\n", glutExtensionSupported("GL_ARB_multitexture"), glutExtensionSupported("GL_nope"));
    glutGameModeString("640x480:24@60");
    printf("game %d %d %d %d %d\n", glutGameModeGet(GLUT_GAME_MODE_WIDTH), glutGameModeGet(GLUT_GAME_MODE_HEIGHT),
           glutGameModeGet(GLUT_GAME_MODE_PIXEL_DEPTH), glutGameModeGet(GLUT_GAME_MODE_REFRESH_RATE),
           glutGameModeGet(GLUT_GAME_MODE_ACTIVE));
    fflush(stdout);
    return 0;
}

//! softgl's headless GLUT: the GLUT 3.7 API and the freeglut 3.4 extensions programs use, behaving as freeglut
//! 3.4 does on X11 where a headless library can (window ids, menus, callbacks, glutGet's answers), with the
//! main loop of the shared headless contract (`script.rs`) and frames written as PNG/PAM images.
//!
//! This module is the safe state: windows (each with its OSMesa-like context, which the FFI owns), menus, the
//! callbacks registry, timers, display modes and glutGet / glutDeviceGet / glutLayerGet / glutGetModifiers.
//! Callbacks are stored as C function pointers; only the FFI (src/ffi/glut.rs) calls them, as the loop's
//! [`script::Action`]s say.

pub mod enums;
mod font_data;
pub mod fonts;
pub mod script;
pub mod shapes;
mod stroke_data;

use enums::*;
use std::collections::BTreeMap;

/// A callback without arguments (display, idle, close, overlay display).
pub type VoidFn = unsafe extern "C" fn();
/// A callback taking one int (visibility, entry, window status, menu state, menu, timer).
pub type IntFn = unsafe extern "C" fn(i32);
/// A callback taking two ints (reshape, motion, passive motion).
pub type Int2Fn = unsafe extern "C" fn(i32, i32);
/// The reshape callback.
pub type ReshapeFn = Int2Fn;
/// A callback taking three ints (special, special up, menu status, mouse wheel's three of four...).
pub type Int3Fn = unsafe extern "C" fn(i32, i32, i32);
/// The keyboard callback (key, x, y).
pub type KeyFn = unsafe extern "C" fn(u8, i32, i32);
/// The mouse callback (button, state, x, y) and the mouse wheel callback (wheel, direction, x, y).
pub type MouseFn = unsafe extern "C" fn(i32, i32, i32, i32);

/// The width and height of the screen softgl's GLUT reports (GLUT_SCREEN_WIDTH/HEIGHT), as Xvfb's
/// `-screen 0 1024x768x24`.
pub const SCREEN: (i32, i32) = (1024, 768);
/// GLUT_SCREEN_WIDTH_MM / HEIGHT_MM, as Xvfb reports for 1024x768 (its default 0.28 mm... see CONFORMANCE).
pub const SCREEN_MM: (i32, i32) = (260, 195);

/// A window's callbacks.
#[derive(Clone, Copy, Debug, Default)]
#[allow(missing_docs)]
pub struct Callbacks {
    pub display: Option<VoidFn>,
    pub reshape: Option<ReshapeFn>,
    pub keyboard: Option<KeyFn>,
    pub keyboard_up: Option<KeyFn>,
    pub special: Option<Int3Fn>,
    pub special_up: Option<Int3Fn>,
    pub mouse: Option<MouseFn>,
    pub motion: Option<Int2Fn>,
    pub passive: Option<Int2Fn>,
    pub visibility: Option<IntFn>,
    pub entry: Option<IntFn>,
    pub window_status: Option<IntFn>,
    pub close: Option<VoidFn>,
    pub mouse_wheel: Option<MouseFn>,
    pub overlay_display: Option<VoidFn>,
}

/// A window (top-level or subwindow).
#[derive(Clone, Debug)]
pub struct Window {
    /// Its id (1, 2, ... in creation order; ids are not reused).
    pub id: i32,
    /// The parent of a subwindow.
    pub parent: Option<i32>,
    /// Subwindows, in creation order.
    pub children: Vec<i32>,
    /// Position (relative to the parent for a subwindow).
    pub x: i32,
    /// Position.
    pub y: i32,
    /// Size.
    pub w: i32,
    /// Size.
    pub h: i32,
    /// A size asked for by glutReshapeWindow / glutFullScreen, applied at the next loop iteration.
    pub pending_size: Option<(i32, i32)>,
    /// The display mode it was created with.
    pub mode: u32,
    /// Its title.
    pub title: String,
    /// Its callbacks.
    pub callbacks: Callbacks,
    /// A redisplay is posted.
    pub redisplay: bool,
    /// Shown (glutHideWindow / glutIconifyWindow clear it; hidden windows are not displayed).
    pub visible: bool,
    /// The menu attached to each button (left, middle, right).
    pub menus: [Option<i32>; 3],
    /// The last scripted pointer position (keyboard callbacks get it).
    pub pointer: (i32, i32),
    /// glutSetWindowData's pointer.
    pub data: usize,
    /// Frames captured from it (the `%f` of the next one).
    pub frames: u32,
    /// glutSetCursor's cursor.
    pub cursor: i32,
}

/// A menu item.
#[derive(Clone, Debug, PartialEq)]
pub enum MenuItem {
    /// An entry with its value.
    Entry {
        /// Label.
        label: String,
        /// The value the callback gets.
        value: i32,
    },
    /// A submenu.
    Sub {
        /// Label.
        label: String,
        /// The submenu's id.
        menu: i32,
    },
}

/// A menu.
#[derive(Clone, Debug, Default)]
pub struct Menu {
    /// Its callback.
    pub callback: Option<IntFn>,
    /// Its items, in order.
    pub items: Vec<MenuItem>,
    /// glutSetMenuData's pointer.
    pub data: usize,
}

/// A pending timer.
#[derive(Clone, Copy, Debug)]
pub struct Timer {
    /// Due time, ms on the loop's clock.
    pub due: u64,
    /// Registration order.
    pub seq: u64,
    /// The callback.
    pub f: IntFn,
    /// Its argument.
    pub value: i32,
    /// The window current at glutTimerFunc.
    pub window: Option<i32>,
}

/// The whole GLUT state.
#[derive(Debug)]
pub struct Glut {
    /// glutInit was called.
    pub initialised: bool,
    /// argv[0].
    pub program: String,
    /// glutInitWindowSize.
    pub init_size: (i32, i32),
    /// glutInitWindowPosition.
    pub init_pos: (i32, i32),
    /// glutInitDisplayMode.
    pub init_mode: u32,
    /// Windows by id (creation order).
    pub windows: BTreeMap<i32, Window>,
    /// The current window.
    pub current: Option<i32>,
    next_window: i32,
    /// Menus by id.
    pub menus: BTreeMap<i32, Menu>,
    /// The current menu.
    pub current_menu: Option<i32>,
    next_menu: i32,
    /// Pending timers.
    pub timers: Vec<Timer>,
    next_timer: u64,
    /// The idle callback.
    pub idle: Option<VoidFn>,
    /// glutMenuStatusFunc.
    pub menu_status: Option<Int3Fn>,
    /// glutMenuStateFunc.
    pub menu_state: Option<IntFn>,
    /// The modifiers while an input callback runs (None outside).
    pub modifiers: Option<i32>,
    /// The loop's clock (GLUT_ELAPSED_TIME).
    pub clock_ms: u64,
    /// The script.
    pub script: script::Script,
    /// The loop's state.
    pub lp: script::LoopState,
    /// Frames captured over all windows.
    pub frames_captured: u32,
    /// glutMainLoopEvent: stop after one iteration.
    pub single_step: bool,
    /// glutSetOption values (GLUT_ACTION_ON_WINDOW_CLOSE, ...), by option.
    pub options: BTreeMap<i32, i32>,
    /// glutGameModeString's size.
    pub game_mode: (i32, i32),
    /// The game mode window.
    pub game_window: Option<i32>,
    /// glutIgnoreKeyRepeat.
    pub ignore_key_repeat: bool,
    /// glutSetKeyRepeat.
    pub key_repeat: i32,
}

impl Default for Glut {
    fn default() -> Self {
        Glut {
            initialised: false,
            program: String::new(),
            init_size: (300, 300),
            init_pos: (-1, -1),
            init_mode: (GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH) as u32,
            windows: BTreeMap::new(),
            current: None,
            next_window: 1,
            menus: BTreeMap::new(),
            current_menu: None,
            next_menu: 1,
            timers: Vec::new(),
            next_timer: 0,
            idle: None,
            menu_status: None,
            menu_state: None,
            modifiers: None,
            clock_ms: 0,
            script: script::Script::default(),
            lp: script::LoopState::default(),
            frames_captured: 0,
            single_step: false,
            options: BTreeMap::new(),
            game_mode: SCREEN,
            game_window: None,
            ignore_key_repeat: false,
            key_repeat: GLUT_KEY_REPEAT_DEFAULT,
        }
    }
}

/// The buffers a display mode asks for: depth, stencil and accumulation bits (as OSMesa gives them: 24, 8, 16)
/// and whether the window is double-buffered / has alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Buffers {
    /// Depth bits (24 with GLUT_DEPTH, llvmpipe's visual under Xvfb).
    pub depth: i32,
    /// Stencil bits (8 with GLUT_STENCIL).
    pub stencil: i32,
    /// Accumulation bits per channel (16 with GLUT_ACCUM).
    pub accum: i32,
    /// GLUT_DOUBLE.
    pub double: bool,
    /// GLUT_ALPHA.
    pub alpha: bool,
}

/// The buffers of display mode `mode`.
pub fn buffers(mode: u32) -> Buffers {
    let m = mode as i32;
    Buffers {
        depth: if m & GLUT_DEPTH != 0 { 24 } else { 0 },
        stencil: if m & GLUT_STENCIL != 0 { 8 } else { 0 },
        accum: if m & GLUT_ACCUM != 0 { 16 } else { 0 },
        double: m & GLUT_DOUBLE != 0,
        alpha: m & GLUT_ALPHA != 0,
    }
}

/// Parses glutInitDisplayString's words (`rgba depth>=16 double stencil~8 ...`) into a display mode; unknown
/// words are ignored (freeglut warns about them).
pub fn display_string_mode(s: &str) -> u32 {
    let mut mode = 0;
    for word in s.split_whitespace() {
        let name: String = word.chars().take_while(|c| c.is_ascii_alphabetic()).collect();
        let zero = word.ends_with("=0") && !word.contains(">=") && !word.contains("<=");
        let bit = match name.as_str() {
            "alpha" | "acca" => GLUT_ALPHA,
            "acc" => GLUT_ACCUM,
            "depth" => GLUT_DEPTH,
            "double" => GLUT_DOUBLE,
            "single" => GLUT_SINGLE,
            "stencil" => GLUT_STENCIL,
            "stereo" => GLUT_STEREO,
            "samples" => GLUT_MULTISAMPLE,
            "index" => GLUT_INDEX,
            "rgb" | "rgba" | "red" | "green" | "blue" | "buffer" | "conformant" | "luminance" | "num" | "slow"
            | "xvisual" | "xstaticgray" | "xgrayscale" | "xstaticcolor" | "xpseudocolor" | "xtruecolor"
            | "xdirectcolor" | "borderless" | "aux" => 0,
            _ => 0,
        };
        if !zero {
            mode |= bit;
        }
        if name == "rgba" {
            mode |= GLUT_ALPHA;
        }
    }
    mode as u32
}

/// Parses X11's geometry syntax `[=][WxH][{+-}X{+-}Y]` as XParseGeometry (and freeglut's glutInit) reads it:
/// (width, height, x, y), each None when absent; a negative position counts from the right / bottom screen edge.
pub fn parse_geometry(s: &str) -> (Option<i32>, Option<i32>, Option<i32>, Option<i32>) {
    let s = s.strip_prefix('=').unwrap_or(s);
    let num = |t: &str| -> (Option<i32>, usize) {
        let n: String = t.chars().take_while(|c| c.is_ascii_digit()).collect();
        (n.parse().ok(), n.len())
    };
    let (mut w, mut h, mut x, mut y) = (None, None, None, None);
    let mut rest = s;
    if !rest.starts_with(['+', '-']) {
        let (v, n) = num(rest);
        w = v;
        rest = &rest[n..];
        if let Some(r) = rest.strip_prefix(['x', 'X']) {
            let (v, n) = num(r);
            h = v;
            rest = &r[n..];
        }
    }
    let signed = |r: &mut &str| -> Option<(bool, i32)> {
        let neg = r.starts_with('-');
        let t = r.strip_prefix(['+', '-'])?;
        let (v, n) = num(t);
        *r = &t[n..];
        v.map(|v| (neg, v))
    };
    let sx = signed(&mut rest);
    let sy = signed(&mut rest);
    let (sw, sh) = SCREEN;
    if let Some((neg, v)) = sx {
        x = Some(if neg { sw - v - w.unwrap_or(300) } else { v });
    }
    if let Some((neg, v)) = sy {
        y = Some(if neg { sh - v - h.unwrap_or(300) } else { v });
    }
    (w, h, x, y)
}

/// What the context of a window reports for glutGet's buffer queries (the FFI reads them with glGetIntegerv).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[allow(missing_docs)]
pub struct ContextBits {
    pub red: i32,
    pub green: i32,
    pub blue: i32,
    pub alpha: i32,
    pub depth: i32,
    pub stencil: i32,
    pub accum: [i32; 4],
}

impl Glut {
    /// Creates a window with the initial size, position and mode (a subwindow: the given geometry, relative to
    /// `parent`), makes it current and returns its id.
    pub fn create_window(&mut self, title: &str, parent: Option<i32>, geometry: Option<[i32; 4]>) -> i32 {
        let id = self.next_window;
        self.next_window += 1;
        let (x, y, w, h) = match geometry {
            Some([x, y, w, h]) => (x, y, w.max(1), h.max(1)),
            None => {
                let (px, py) = self.init_pos;
                (px.max(0), py.max(0), self.init_size.0.max(1), self.init_size.1.max(1))
            }
        };
        // freeglut creates every window, subwindows too, with the current initial display mode.
        let mode = self.init_mode;
        let win = Window {
            id,
            parent,
            children: Vec::new(),
            x,
            y,
            w,
            h,
            pending_size: None,
            mode,
            title: title.to_string(),
            callbacks: Callbacks::default(),
            redisplay: false,
            visible: true,
            menus: [None; 3],
            pointer: (0, 0),
            data: 0,
            frames: 0,
            cursor: GLUT_CURSOR_INHERIT,
        };
        if let Some(p) = parent.and_then(|p| self.windows.get_mut(&p)) {
            p.children.push(id);
        }
        self.windows.insert(id, win);
        // A window created while the loop runs gets its first reshape and display as at iteration 0.
        if !matches!(self.lp.phase, script::Phase::Start) || self.lp.iter > 0 {
            self.windows.get_mut(&id).expect("inserted").pending_size = Some((w, h));
        }
        self.current = Some(id);
        id
    }

    /// Destroys window `id` and its subwindows (deepest first): the ids destroyed, in order.
    pub fn destroy_window(&mut self, id: i32) -> Vec<i32> {
        let mut out = Vec::new();
        self.collect_tree(id, &mut out);
        for w in &out {
            if let Some(win) = self.windows.remove(w)
                && let Some(p) = win.parent.and_then(|p| self.windows.get_mut(&p))
            {
                p.children.retain(|c| c != w);
            }
            if self.current == Some(*w) {
                self.current = None;
            }
            for t in self.timers.iter_mut().filter(|t| t.window == Some(*w)) {
                t.window = None;
            }
            if self.game_window == Some(*w) {
                self.game_window = None;
            }
        }
        out
    }

    /// Window `id` and its subwindows, deepest first: the order glutDestroyWindow destroys them in.
    pub fn destroy_window_order(&self, id: i32) -> Vec<i32> {
        let mut out = Vec::new();
        self.collect_tree(id, &mut out);
        out
    }

    fn collect_tree(&self, id: i32, out: &mut Vec<i32>) {
        if let Some(w) = self.windows.get(&id) {
            for c in &w.children {
                self.collect_tree(*c, out);
            }
            out.push(id);
        }
    }

    /// The current window, mutably.
    pub fn window_mut(&mut self) -> Option<&mut Window> {
        self.current.and_then(|id| self.windows.get_mut(&id))
    }

    /// The current window.
    pub fn window(&self) -> Option<&Window> {
        self.current.and_then(|id| self.windows.get(&id))
    }

    /// Registers a timer of `ms` from now.
    pub fn add_timer(&mut self, ms: u32, f: IntFn, value: i32) {
        let seq = self.next_timer;
        self.next_timer += 1;
        self.timers.push(Timer { due: self.clock_ms + ms as u64, seq, f, value, window: self.current });
    }

    /// Creates a menu with `f` as its callback and makes it current.
    pub fn create_menu(&mut self, f: Option<IntFn>) -> i32 {
        let id = self.next_menu;
        self.next_menu += 1;
        // freeglut gives each menu a window of its own, which takes the next window id.
        self.next_window += 1;
        self.menus.insert(id, Menu { callback: f, ..Default::default() });
        self.current_menu = Some(id);
        id
    }

    /// Destroys menu `id`: detached from every window button, removed from the menus that had it as a submenu.
    pub fn destroy_menu(&mut self, id: i32) {
        if self.menus.remove(&id).is_none() {
            return;
        }
        for w in self.windows.values_mut() {
            for m in w.menus.iter_mut().filter(|m| **m == Some(id)) {
                *m = None;
            }
        }
        for m in self.menus.values_mut() {
            m.items.retain(|i| !matches!(i, MenuItem::Sub { menu, .. } if *menu == id));
        }
        if self.current_menu == Some(id) {
            self.current_menu = None;
        }
    }

    /// The current menu, mutably.
    pub fn menu_mut(&mut self) -> Option<&mut Menu> {
        self.current_menu.and_then(|id| self.menus.get_mut(&id))
    }

    /// The window a frame is being captured from gets its next frame number; None when the capture is over
    /// (N frames already captured): then the path of the image to write.
    pub fn next_frame_path(&mut self, id: i32) -> Option<String> {
        if self.frames_captured >= self.script.frames {
            return None;
        }
        let w = self.windows.get_mut(&id)?;
        let f = w.frames;
        w.frames += 1;
        self.frames_captured += 1;
        Some(self.script.path(id, f))
    }

    /// glutGet, given what the current window's context reports (`bits`).
    pub fn get(&self, what: i32, bits: Option<ContextBits>) -> i32 {
        let win = self.window();
        let b = bits.unwrap_or_default();
        let wmode = win.map(|w| w.mode as i32).unwrap_or(0);
        match what {
            GLUT_WINDOW_X => win.map_or(0, |w| w.x),
            GLUT_WINDOW_Y => win.map_or(0, |w| w.y),
            GLUT_WINDOW_WIDTH => win.map_or(0, |w| w.w),
            GLUT_WINDOW_HEIGHT => win.map_or(0, |w| w.h),
            GLUT_WINDOW_BORDER_WIDTH | GLUT_WINDOW_HEADER_HEIGHT => 0,
            GLUT_WINDOW_BUFFER_SIZE => win.map_or(0, |_| b.red + b.green + b.blue + b.alpha),
            GLUT_WINDOW_STENCIL_SIZE => win.map_or(0, |_| b.stencil),
            GLUT_WINDOW_DEPTH_SIZE => win.map_or(0, |_| b.depth),
            GLUT_WINDOW_RED_SIZE => win.map_or(0, |_| b.red),
            GLUT_WINDOW_GREEN_SIZE => win.map_or(0, |_| b.green),
            GLUT_WINDOW_BLUE_SIZE => win.map_or(0, |_| b.blue),
            GLUT_WINDOW_ALPHA_SIZE => win.map_or(0, |_| if wmode & GLUT_ALPHA != 0 { b.alpha } else { 0 }),
            GLUT_WINDOW_ACCUM_RED_SIZE => win.map_or(0, |_| b.accum[0]),
            GLUT_WINDOW_ACCUM_GREEN_SIZE => win.map_or(0, |_| b.accum[1]),
            GLUT_WINDOW_ACCUM_BLUE_SIZE => win.map_or(0, |_| b.accum[2]),
            GLUT_WINDOW_ACCUM_ALPHA_SIZE => win.map_or(0, |_| b.accum[3]),
            GLUT_WINDOW_DOUBLEBUFFER => win.map_or(0, |_| (wmode & GLUT_DOUBLE != 0) as i32),
            GLUT_WINDOW_RGBA => win.map_or(0, |_| 1),
            GLUT_WINDOW_COLORMAP_SIZE | GLUT_WINDOW_NUM_SAMPLES | GLUT_WINDOW_STEREO => 0,
            GLUT_WINDOW_PARENT => win.and_then(|w| w.parent).unwrap_or(0),
            GLUT_WINDOW_NUM_CHILDREN => win.map_or(0, |w| w.children.len() as i32),
            GLUT_WINDOW_CURSOR => win.map_or(0, |w| w.cursor),
            GLUT_WINDOW_FORMAT_ID => 0,
            GLUT_SCREEN_WIDTH => SCREEN.0,
            GLUT_SCREEN_HEIGHT => SCREEN.1,
            GLUT_SCREEN_WIDTH_MM => SCREEN_MM.0,
            GLUT_SCREEN_HEIGHT_MM => SCREEN_MM.1,
            GLUT_MENU_NUM_ITEMS => {
                self.current_menu.and_then(|m| self.menus.get(&m)).map_or(0, |m| m.items.len() as i32)
            }
            GLUT_DISPLAY_MODE_POSSIBLE => {
                let m = self.init_mode as i32;
                (m & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE) == 0) as i32
            }
            GLUT_INIT_WINDOW_X => self.init_pos.0,
            GLUT_INIT_WINDOW_Y => self.init_pos.1,
            GLUT_INIT_WINDOW_WIDTH => self.init_size.0,
            GLUT_INIT_WINDOW_HEIGHT => self.init_size.1,
            GLUT_INIT_DISPLAY_MODE => self.init_mode as i32,
            GLUT_ELAPSED_TIME => self.clock_ms.min(i32::MAX as u64) as i32,
            GLUT_INIT_STATE => self.initialised as i32,
            GLUT_VERSION => 30400,
            GLUT_FULL_SCREEN => 0,
            GLUT_RENDERING_CONTEXT => GLUT_CREATE_NEW_CONTEXT,
            GLUT_DIRECT_RENDERING => GLUT_TRY_DIRECT_CONTEXT,
            GLUT_SKIP_STALE_MOTION_EVENTS | GLUT_GEOMETRY_VISUALIZE_NORMALS | GLUT_STROKE_FONT_DRAW_JOIN_DOTS => {
                self.options.get(&what).copied().unwrap_or(0)
            }
            GLUT_ACTION_ON_WINDOW_CLOSE => self.options.get(&what).copied().unwrap_or(GLUT_ACTION_EXIT),
            GLUT_WINDOW_SRGB => 0,
            GLUT_AUX => 0,
            GLUT_MULTISAMPLE => 4,
            GLUT_INIT_MAJOR_VERSION => self.options.get(&what).copied().unwrap_or(1),
            GLUT_INIT_MINOR_VERSION => self.options.get(&what).copied().unwrap_or(0),
            GLUT_INIT_FLAGS | GLUT_INIT_PROFILE => self.options.get(&what).copied().unwrap_or(0),
            _ => -1,
        }
    }

    /// glutDeviceGet: a three-button mouse and a keyboard, as under Xvfb.
    pub fn device_get(&self, what: i32) -> i32 {
        match what {
            GLUT_HAS_KEYBOARD | GLUT_HAS_MOUSE => 1,
            GLUT_NUM_MOUSE_BUTTONS => 3,
            GLUT_DEVICE_IGNORE_KEY_REPEAT => self.ignore_key_repeat as i32,
            GLUT_DEVICE_KEY_REPEAT => self.key_repeat,
            GLUT_HAS_SPACEBALL | GLUT_HAS_DIAL_AND_BUTTON_BOX | GLUT_HAS_TABLET | GLUT_HAS_JOYSTICK => 0,
            GLUT_NUM_SPACEBALL_BUTTONS | GLUT_NUM_BUTTON_BOX_BUTTONS | GLUT_NUM_DIALS | GLUT_NUM_TABLET_BUTTONS => 0,
            GLUT_OWNS_JOYSTICK | GLUT_JOYSTICK_BUTTONS | GLUT_JOYSTICK_AXES | GLUT_JOYSTICK_POLL_RATE => 0,
            _ => -1,
        }
    }

    /// glutLayerGet: no overlays.
    pub fn layer_get(&self, what: i32) -> i32 {
        match what {
            GLUT_OVERLAY_POSSIBLE | GLUT_HAS_OVERLAY | GLUT_OVERLAY_DAMAGED => 0,
            GLUT_LAYER_IN_USE => GLUT_NORMAL,
            GLUT_NORMAL_DAMAGED => 0,
            GLUT_TRANSPARENT_INDEX => -1,
            _ => -1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometry_as_xparsegeometry() {
        assert_eq!(parse_geometry("640x480+10+20"), (Some(640), Some(480), Some(10), Some(20)));
        assert_eq!(parse_geometry("100x50"), (Some(100), Some(50), None, None));
        assert_eq!(parse_geometry("+5+6"), (None, None, Some(5), Some(6)));
        assert_eq!(parse_geometry("100x100-0-0"), (Some(100), Some(100), Some(924), Some(668)));
    }

    #[test]
    fn display_strings() {
        let m = display_string_mode("rgb double depth>=16 stencil");
        assert_eq!(m as i32, GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL);
        assert_eq!(display_string_mode("rgba acc") as i32, GLUT_ALPHA | GLUT_ACCUM);
    }

    #[test]
    fn windows_menus_and_gets() {
        let mut g = Glut { init_size: (200, 100), ..Default::default() };
        let a = g.create_window("a", None, None);
        let b = g.create_window("b", Some(a), Some([10, 10, 50, 40]));
        assert_eq!((a, b), (1, 2));
        assert_eq!((g.get(GLUT_WINDOW_WIDTH, None), g.get(GLUT_WINDOW_PARENT, None)), (50, 1));
        g.current = Some(a);
        assert_eq!((g.get(GLUT_WINDOW_HEIGHT, None), g.get(GLUT_WINDOW_NUM_CHILDREN, None)), (100, 1));
        let m = g.create_menu(None);
        g.menu_mut().unwrap().items.push(MenuItem::Entry { label: "x".into(), value: 7 });
        assert_eq!(g.get(GLUT_MENU_NUM_ITEMS, None), 1);
        g.destroy_menu(m);
        assert_eq!(g.get(GLUT_MENU_NUM_ITEMS, None), 0);
        assert_eq!(g.destroy_window(a), vec![2, 1]);
        assert!(g.windows.is_empty() && g.current.is_none());
        assert_eq!(g.get(GLUT_WINDOW_WIDTH, None), 0);
        assert_eq!(g.get(GLUT_SCREEN_WIDTH, None), 1024);
    }
}

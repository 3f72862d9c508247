//! The headless main loop's script and schedule: the SOFTGL_GLUT_* settings (frames to capture, the tick, the
//! output pattern, the scripted events) and the loop itself as a state machine. `Glut::next_action` answers,
//! one at a time, which callback the FFI must call next (an [`Action`], in the style of GLU's tessellator
//! answering with events the FFI replays); the FFI calls it and asks again, so callbacks may change the state
//! (post redisplays, add timers, create windows) between steps. The order is the shared contract's
//! (docs in /work/shared and the crate's CONFORMANCE.md): at iteration i the clock is i*T; at i = 0 every window
//! gets reshape, visibility / window status and entry, and a redisplay; then the events scripted for i, the
//! timers due, the idle callback, and the display callbacks of the windows with a redisplay posted.

use super::enums::*;
use super::{Callbacks, Glut, MenuItem};
use std::fmt;

/// SOFTGL_GLUT_FRAMES, SOFTGL_GLUT_TICK_MS, SOFTGL_GLUT_OUTPUT and SOFTGL_GLUT_EVENTS, parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct Script {
    /// Frames to capture before the loop ends (default 1).
    pub frames: u32,
    /// Milliseconds per iteration (default 40).
    pub tick_ms: u32,
    /// The image path pattern (`%w` window id, `%f` frame number as 4 digits; default `glut_%w_%f.png`).
    pub output: String,
    /// The scripted events, in script order.
    pub events: Vec<Scripted>,
}

/// One scripted event: the iteration it is delivered at, the event, and its window (None: the first created
/// top-level window).
#[derive(Clone, Debug, PartialEq)]
pub struct Scripted {
    /// The loop iteration.
    pub iter: u64,
    /// What happens.
    pub event: Event,
    /// `@ID`.
    pub window: Option<i32>,
}

/// A mouse button of the script.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Button {
    /// GLUT_LEFT_BUTTON.
    Left,
    /// GLUT_MIDDLE_BUTTON.
    Middle,
    /// GLUT_RIGHT_BUTTON.
    Right,
}

impl Button {
    /// The GLUT button number.
    pub fn glut(self) -> i32 {
        match self {
            Button::Left => GLUT_LEFT_BUTTON,
            Button::Middle => GLUT_MIDDLE_BUTTON,
            Button::Right => GLUT_RIGHT_BUTTON,
        }
    }
}

/// A scripted input event.
#[derive(Clone, Debug, PartialEq)]
#[allow(missing_docs)]
pub enum Event {
    /// `key:C`: the keyboard callback with the character.
    Key { key: u8, up: bool, mods: i32 },
    /// `special:NAME`: the special callback with GLUT_KEY_*.
    Special { key: i32, up: bool, mods: i32 },
    /// `mouse:BUTTON:STATE:X,Y`.
    Mouse { button: Button, down: bool, x: i32, y: i32, mods: i32 },
    /// `motion:X,Y` (a drag).
    Motion { x: i32, y: i32 },
    /// `passive:X,Y`.
    Passive { x: i32, y: i32 },
    /// `menu:BUTTON:I[/J...]`: the 1-based entries down the submenus.
    Menu { button: Button, path: Vec<usize> },
    /// `reshape:W,H`.
    Reshape { w: i32, h: i32 },
}

/// A malformed setting: which one and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScriptError(pub String);

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl Default for Script {
    fn default() -> Self {
        Script { frames: 1, tick_ms: 40, output: "glut_%w_%f.png".to_string(), events: Vec::new() }
    }
}

fn err<T>(s: impl Into<String>) -> Result<T, ScriptError> {
    Err(ScriptError(s.into()))
}

fn pair(s: &str) -> Result<(i32, i32), ScriptError> {
    let Some((a, b)) = s.split_once(',') else { return err(format!("expected X,Y in {s:?}")) };
    match (a.trim().parse(), b.trim().parse()) {
        (Ok(a), Ok(b)) => Ok((a, b)),
        _ => err(format!("expected two integers in {s:?}")),
    }
}

fn button(s: &str) -> Result<Button, ScriptError> {
    match s {
        "left" => Ok(Button::Left),
        "middle" => Ok(Button::Middle),
        "right" => Ok(Button::Right),
        _ => err(format!("unknown mouse button {s:?}")),
    }
}

/// The GLUT_KEY_* code of a special key's script name.
pub fn special_key(name: &str) -> Option<i32> {
    Some(match name {
        "LEFT" => GLUT_KEY_LEFT,
        "UP" => GLUT_KEY_UP,
        "RIGHT" => GLUT_KEY_RIGHT,
        "DOWN" => GLUT_KEY_DOWN,
        "PAGE_UP" => GLUT_KEY_PAGE_UP,
        "PAGE_DOWN" => GLUT_KEY_PAGE_DOWN,
        "HOME" => GLUT_KEY_HOME,
        "END" => GLUT_KEY_END,
        "INSERT" => GLUT_KEY_INSERT,
        _ => {
            let n: i32 = name.strip_prefix('F')?.parse().ok()?;
            return (1..=12).contains(&n).then_some(GLUT_KEY_F1 + n - 1);
        }
    })
}

/// Splits off the `+shift`/`+ctrl`/`+alt` suffixes: the rest and the GLUT_ACTIVE_* mask.
fn modifiers(s: &str) -> Result<(&str, i32), ScriptError> {
    let mut parts = s.split('+');
    // A key event of the character '+' itself: `key:+` or `key:++shift`.
    let head = parts.next().unwrap_or("");
    let (head, rest): (&str, Vec<&str>) = if head.is_empty() && s.starts_with("+") {
        let mut rest: Vec<&str> = parts.collect();
        if rest.first() == Some(&"") {
            rest.remove(0);
        }
        ("+", rest)
    } else {
        (head, parts.collect())
    };
    let mut mods = 0;
    for m in rest {
        mods |= match m {
            "shift" => GLUT_ACTIVE_SHIFT,
            "ctrl" => GLUT_ACTIVE_CTRL,
            "alt" => GLUT_ACTIVE_ALT,
            _ => return err(format!("unknown modifier {m:?} in {s:?}")),
        };
    }
    Ok((head, mods))
}

/// Parses one EVENT (without the iteration and `@ID`).
pub fn parse_event(s: &str) -> Result<Event, ScriptError> {
    let Some((kind, rest)) = s.split_once(':') else { return err(format!("no ':' in event {s:?}")) };
    Ok(match kind {
        "key" | "keyup" => {
            let (k, mods) = modifiers(rest)?;
            let key = if let Some(n) = k.strip_prefix('#').filter(|n| !n.is_empty()) {
                match n.parse::<u8>() {
                    Ok(v) => v,
                    Err(_) => return err(format!("bad key code {k:?}")),
                }
            } else if k.len() == 1 && k.is_ascii() {
                k.as_bytes()[0]
            } else {
                return err(format!("a key is one ASCII character or #NN: {k:?}"));
            };
            Event::Key { key, up: kind == "keyup", mods }
        }
        "special" | "specialup" => {
            let (k, mods) = modifiers(rest)?;
            let Some(key) = special_key(k) else { return err(format!("unknown special key {k:?}")) };
            Event::Special { key, up: kind == "specialup", mods }
        }
        "mouse" => {
            let f: Vec<&str> = rest.splitn(3, ':').collect();
            if f.len() != 3 {
                return err(format!("expected mouse:BUTTON:STATE:X,Y in {s:?}"));
            }
            let down = match f[1] {
                "down" => true,
                "up" => false,
                st => return err(format!("unknown button state {st:?}")),
            };
            let (xy, mods) = modifiers(f[2])?;
            let (x, y) = pair(xy)?;
            Event::Mouse { button: button(f[0])?, down, x, y, mods }
        }
        "motion" => {
            let (x, y) = pair(rest)?;
            Event::Motion { x, y }
        }
        "passive" => {
            let (x, y) = pair(rest)?;
            Event::Passive { x, y }
        }
        "menu" => {
            let Some((b, path)) = rest.split_once(':') else { return err(format!("expected menu:BUTTON:I in {s:?}")) };
            let path: Result<Vec<usize>, _> = path.split('/').map(|i| i.trim().parse::<usize>()).collect();
            match path {
                Ok(p) if !p.is_empty() && !p.contains(&0) => Event::Menu { button: button(b)?, path: p },
                _ => return err(format!("menu entries are 1-based integers: {s:?}")),
            }
        }
        "reshape" => {
            let (w, h) = pair(rest)?;
            if w < 1 || h < 1 {
                return err(format!("a window size is at least 1x1: {s:?}"));
            }
            Event::Reshape { w, h }
        }
        _ => return err(format!("unknown event {kind:?}")),
    })
}

/// Parses SOFTGL_GLUT_EVENTS: `ITER:EVENT;ITER:EVENT;...` (empty items are skipped). A key event's character
/// may be ';' only as `#59`.
pub fn parse_events(s: &str) -> Result<Vec<Scripted>, ScriptError> {
    let mut out = Vec::new();
    for item in s.split(';').map(str::trim).filter(|i| !i.is_empty()) {
        let Some((iter, rest)) = item.split_once(':') else { return err(format!("expected ITER:EVENT: {item:?}")) };
        let Ok(iter) = iter.trim().parse::<u64>() else { return err(format!("bad iteration in {item:?}")) };
        // `@ID` at the end, unless it is the key '@' itself (`key:@`).
        let (ev, window) = match rest.rsplit_once('@') {
            Some((ev, id)) if !ev.ends_with(':') && !ev.is_empty() => match id.parse::<i32>() {
                Ok(id) => (ev, Some(id)),
                Err(_) => return err(format!("bad window id in {item:?}")),
            },
            _ => (rest, None),
        };
        out.push(Scripted { iter, event: parse_event(ev)?, window });
    }
    Ok(out)
}

impl Script {
    /// The script from the four settings' values (None: unset).
    ///
    /// # Errors
    /// A setting that does not parse.
    pub fn parse(
        frames: Option<&str>,
        tick: Option<&str>,
        output: Option<&str>,
        events: Option<&str>,
    ) -> Result<Script, ScriptError> {
        let mut s = Script::default();
        if let Some(f) = frames {
            s.frames = f.trim().parse().map_err(|_| ScriptError(format!("SOFTGL_GLUT_FRAMES: {f:?}")))?;
        }
        if let Some(t) = tick {
            s.tick_ms = t.trim().parse().map_err(|_| ScriptError(format!("SOFTGL_GLUT_TICK_MS: {t:?}")))?;
        }
        if let Some(o) = output.filter(|o| !o.is_empty()) {
            s.output = o.to_string();
        }
        if let Some(e) = events {
            s.events = parse_events(e).map_err(|e| ScriptError(format!("SOFTGL_GLUT_EVENTS: {e}")))?;
        }
        Ok(s)
    }

    /// The path of frame `frame` of window `window`: `%w` the id, `%f` the frame as 4 digits, `%%` a '%'.
    pub fn path(&self, window: i32, frame: u32) -> String {
        let mut out = String::new();
        let mut chars = self.output.chars().peekable();
        while let Some(c) = chars.next() {
            if c == '%' {
                match chars.peek() {
                    Some('w') => {
                        chars.next();
                        out += &window.to_string();
                    }
                    Some('f') => {
                        chars.next();
                        out += &format!("{frame:04}");
                    }
                    Some('%') => {
                        chars.next();
                        out.push('%');
                    }
                    _ => out.push('%'),
                }
            } else {
                out.push(c);
            }
        }
        out
    }
}

/// A callback the FFI must call, with its arguments, and the window to make current first.
#[derive(Clone, Copy, Debug)]
#[allow(missing_docs)]
pub enum Action {
    /// The reshape callback (None: GLUT's default, glViewport(0, 0, w, h)).
    Reshape { window: i32, f: Option<super::ReshapeFn>, w: i32, h: i32 },
    /// A callback taking one int (visibility, window status, entry, menu state, timer, menu).
    Int { window: Option<i32>, f: super::IntFn, value: i32 },
    /// The keyboard (or keyboard-up) callback, with the modifiers glutGetModifiers returns meanwhile.
    Key { window: i32, f: super::KeyFn, key: u8, x: i32, y: i32, mods: i32 },
    /// A callback taking (int, int, int): special / special-up (with modifiers), menu status (x, y).
    Int3 { window: Option<i32>, f: super::Int3Fn, a: i32, b: i32, c: i32, mods: Option<i32> },
    /// The mouse callback.
    Mouse { window: i32, f: super::MouseFn, button: i32, state: i32, x: i32, y: i32, mods: i32 },
    /// A callback taking (int, int): motion, passive motion.
    Int2 { window: i32, f: super::Int2Fn, a: i32, b: i32 },
    /// The idle callback.
    Idle { f: super::VoidFn },
    /// A menu callback with the chosen entry's value: glutGetMenu returns `menu` while it runs.
    Menu { window: i32, menu: i32, f: super::IntFn, value: i32 },
    /// The display callback; afterwards a single-buffered window's frame is captured.
    Display { window: i32, f: super::VoidFn },
    /// A window's size changed (glutReshapeWindow, a scripted reshape): the FFI resizes its buffers before the
    /// reshape callback that follows.
    Resize { window: i32, w: i32, h: i32 },
}

/// Where the loop is within an iteration.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Phase {
    /// Before the iteration: the clock is set, and at i = 0 the windows' first notifications are queued.
    #[default]
    Start,
    /// Calling the queued actions of the current step.
    Queue,
    /// The scripted events of this iteration, from this index of the script.
    Events(usize),
    /// The timers due, collected when the phase began (their sequence numbers).
    Timers(Vec<u64>),
    /// The idle callback.
    Idle,
    /// The display callbacks, from this window id on.
    Display(i32),
    /// After the iteration: decide whether the loop ends.
    End,
    /// The loop has ended.
    Done,
}

/// The loop's state: the iteration, the phase and the actions queued by the current step.
#[derive(Clone, Debug, Default)]
pub struct LoopState {
    /// The iteration.
    pub iter: u64,
    /// The phase.
    pub phase: Phase,
    /// What to do after the queue drains.
    pub after: Option<Box<Phase>>,
    /// Actions queued by one step (a window's first notifications, one event's menu callbacks).
    pub queue: std::collections::VecDeque<Action>,
    /// Set by glutLeaveMainLoop.
    pub leave: bool,
}

impl Glut {
    /// The next callback to call, None when the loop has ended (the N-th frame was captured, glutLeaveMainLoop
    /// was called, or nothing more can happen).
    pub fn next_action(&mut self) -> Option<Action> {
        loop {
            let phase = std::mem::take(&mut self.lp.phase);
            match phase {
                Phase::Start => {
                    self.clock_ms = self.lp.iter * self.script.tick_ms as u64;
                    if self.lp.iter == 0 {
                        let ids: Vec<i32> = self.windows.keys().copied().collect();
                        for id in ids {
                            let w = &self.windows[&id];
                            let cb = w.callbacks;
                            let (ww, wh) = (w.w, w.h);
                            self.lp.queue.push_back(Action::Reshape { window: id, f: cb.reshape, w: ww, h: wh });
                            if let Some(f) = cb.visibility {
                                self.lp.queue.push_back(Action::Int { window: Some(id), f, value: GLUT_VISIBLE });
                            }
                            if let Some(f) = cb.window_status {
                                let value = GLUT_FULLY_RETAINED;
                                self.lp.queue.push_back(Action::Int { window: Some(id), f, value });
                            }
                            if let Some(f) = cb.entry {
                                self.lp.queue.push_back(Action::Int { window: Some(id), f, value: GLUT_ENTERED });
                            }
                            if let Some(w) = self.windows.get_mut(&id) {
                                w.redisplay = true;
                            }
                        }
                    }
                    self.lp.after = Some(Box::new(Phase::Events(0)));
                    self.lp.phase = Phase::Queue;
                }
                Phase::Queue => {
                    if let Some(a) = self.lp.queue.pop_front() {
                        self.lp.phase = Phase::Queue;
                        return Some(a);
                    }
                    self.lp.phase = self.lp.after.take().map_or(Phase::End, |p| *p);
                }
                Phase::Events(k) => {
                    // Size changes asked for by the program (glutReshapeWindow, glutFullScreen) come first.
                    if k == 0 {
                        self.queue_pending_reshapes();
                    }
                    let Some(ev) = self.script.events.iter().skip(k).position(|e| e.iter == self.lp.iter) else {
                        self.lp.after = Some(Box::new(Phase::Timers(self.due_timers())));
                        self.lp.phase = Phase::Queue;
                        continue;
                    };
                    let idx = k + ev;
                    let e = self.script.events[idx].clone();
                    self.queue_event(&e);
                    self.lp.after = Some(Box::new(Phase::Events(idx + 1)));
                    self.lp.phase = Phase::Queue;
                }
                Phase::Timers(mut due) => {
                    if due.is_empty() {
                        self.lp.phase = Phase::Idle;
                        continue;
                    }
                    let seq = due.remove(0);
                    self.lp.phase = Phase::Timers(due);
                    if let Some(i) = self.timers.iter().position(|t| t.seq == seq) {
                        let t = self.timers.remove(i);
                        return Some(Action::Int { window: t.window, f: t.f, value: t.value });
                    }
                }
                Phase::Idle => {
                    self.lp.phase = Phase::Display(0);
                    if let Some(f) = self.idle {
                        return Some(Action::Idle { f });
                    }
                }
                Phase::Display(from) => {
                    let next = self
                        .windows
                        .range(from..)
                        .find(|(_, w)| w.redisplay && w.visible)
                        .map(|(id, w)| (*id, w.callbacks.display));
                    match next {
                        None => self.lp.phase = Phase::End,
                        Some((id, f)) => {
                            self.lp.phase = Phase::Display(id + 1);
                            if let Some(w) = self.windows.get_mut(&id) {
                                w.redisplay = false;
                            }
                            if let Some(f) = f {
                                return Some(Action::Display { window: id, f });
                            }
                        }
                    }
                }
                Phase::End => {
                    let frames_done = self.frames_captured >= self.script.frames;
                    let pending_events = self.script.events.iter().any(|e| e.iter > self.lp.iter);
                    let can_happen = self.idle.is_some()
                        || !self.timers.is_empty()
                        || pending_events
                        || self.windows.values().any(|w| {
                            (w.redisplay && w.visible)
                                || w.pending_size.is_some()
                                || w.pending_position
                                || w.pending_visibility.is_some()
                        });
                    // (glutMainLoopEvent's iterations go on when nothing is pending: the program drives them.)
                    let idle_end = !can_happen && !self.single_step;
                    if frames_done || self.lp.leave || idle_end || self.windows.is_empty() {
                        self.lp.phase = Phase::Done;
                        return None;
                    }
                    self.lp.iter += 1;
                    self.lp.phase = Phase::Start;
                    // One iteration per glutMainLoopEvent: the FFI stops at the next Start.
                    if self.single_step {
                        return None;
                    }
                }
                Phase::Done => {
                    self.lp.phase = Phase::Done;
                    return None;
                }
            }
        }
    }

    /// The sequence numbers of the timers due now, by due time then registration.
    fn due_timers(&self) -> Vec<u64> {
        let mut due: Vec<(u64, u64)> =
            self.timers.iter().filter(|t| t.due <= self.clock_ms).map(|t| (t.due, t.seq)).collect();
        due.sort();
        due.into_iter().map(|(_, s)| s).collect()
    }

    /// The size changes, shows, hides and moves the program asked for since the last iteration: resize, reshape
    /// and redisplay; visibility and window status; the position callback.
    fn queue_pending_reshapes(&mut self) {
        let ids: Vec<i32> = self.windows.iter().filter(|(_, w)| w.pending_size.is_some()).map(|(i, _)| *i).collect();
        for id in ids {
            let w = self.windows.get_mut(&id).expect("listed");
            let (nw, nh) = w.pending_size.take().expect("listed");
            self.resize(id, nw, nh);
        }
        for (id, w) in self.windows.iter_mut().filter(|(_, w)| w.pending_visibility.is_some()) {
            let shown = w.pending_visibility.take() == Some(true);
            if shown {
                w.visible = true;
                w.redisplay = true;
            }
            let window = Some(*id);
            if let Some(f) = w.callbacks.visibility {
                let value = if shown { GLUT_VISIBLE } else { GLUT_NOT_VISIBLE };
                self.lp.queue.push_back(Action::Int { window, f, value });
            }
            if let Some(f) = w.callbacks.window_status {
                let value = if shown { GLUT_FULLY_RETAINED } else { GLUT_HIDDEN };
                self.lp.queue.push_back(Action::Int { window, f, value });
            }
        }
        for (id, w) in self.windows.iter_mut().filter(|(_, w)| w.pending_position) {
            w.pending_position = false;
            if let Some(f) = w.callbacks.position {
                self.lp.queue.push_back(Action::Int2 { window: *id, f, a: w.x, b: w.y });
            }
        }
    }

    /// A window's size changes: resize, reshape callback, redisplay.
    fn resize(&mut self, id: i32, nw: i32, nh: i32) {
        let Some(w) = self.windows.get_mut(&id) else { return };
        w.w = nw;
        w.h = nh;
        w.redisplay = true;
        let f = w.callbacks.reshape;
        self.lp.queue.push_back(Action::Resize { window: id, w: nw, h: nh });
        self.lp.queue.push_back(Action::Reshape { window: id, f, w: nw, h: nh });
    }

    /// The target window of a scripted event: `@ID`, else the first top-level window.
    fn target(&self, e: &Scripted) -> Option<i32> {
        match e.window {
            Some(id) => self.windows.contains_key(&id).then_some(id),
            None => self.windows.iter().find(|(_, w)| w.parent.is_none()).map(|(id, _)| *id),
        }
    }

    fn queue_event(&mut self, e: &Scripted) {
        let Some(id) = self.target(e) else { return };
        let cb: Callbacks = self.windows[&id].callbacks;
        let q = &mut self.lp.queue;
        match e.event {
            Event::Key { key, up, mods } => {
                let (x, y) = self.windows[&id].pointer;
                if let Some(f) = if up { cb.keyboard_up } else { cb.keyboard } {
                    q.push_back(Action::Key { window: id, f, key, x, y, mods });
                }
            }
            Event::Special { key, up, mods } => {
                let (x, y) = self.windows[&id].pointer;
                if let Some(f) = if up { cb.special_up } else { cb.special } {
                    q.push_back(Action::Int3 { window: Some(id), f, a: key, b: x, c: y, mods: Some(mods) });
                }
            }
            Event::Mouse { button, down, x, y, mods } => {
                if let Some(w) = self.windows.get_mut(&id) {
                    w.pointer = (x, y);
                }
                if let Some(f) = cb.mouse {
                    let state = if down { GLUT_DOWN } else { GLUT_UP };
                    q.push_back(Action::Mouse { window: id, f, button: button.glut(), state, x, y, mods });
                }
            }
            Event::Motion { x, y } | Event::Passive { x, y } => {
                if let Some(w) = self.windows.get_mut(&id) {
                    w.pointer = (x, y);
                }
                let f = if matches!(e.event, Event::Motion { .. }) { cb.motion } else { cb.passive };
                if let Some(f) = f {
                    q.push_back(Action::Int2 { window: id, f, a: x, b: y });
                }
            }
            Event::Reshape { w, h } => self.resize(id, w, h),
            Event::Menu { button, ref path } => {
                let Some(mut menu) = self.windows[&id].menus[button.glut() as usize] else { return };
                let mut value = None;
                for (depth, &i) in path.iter().enumerate() {
                    let Some(item) = self.menus.get(&menu).and_then(|m| m.items.get(i - 1)) else { return };
                    match item {
                        MenuItem::Entry { value: v, .. } if depth + 1 == path.len() => value = Some(*v),
                        MenuItem::Sub { menu: sub, .. } if depth + 1 < path.len() => menu = *sub,
                        _ => return,
                    }
                }
                let (Some(value), Some(f)) = (value, self.menus.get(&menu).and_then(|m| m.callback)) else { return };
                let (x, y) = self.windows[&id].pointer;
                let q = &mut self.lp.queue;
                if let Some(s) = self.menu_status {
                    q.push_back(Action::Int3 { window: Some(id), f: s, a: GLUT_MENU_IN_USE, b: x, c: y, mods: None });
                }
                if let Some(s) = self.menu_state {
                    q.push_back(Action::Int { window: Some(id), f: s, value: GLUT_MENU_IN_USE });
                }
                q.push_back(Action::Menu { window: id, menu, f, value });
                if let Some(s) = self.menu_status {
                    let a = GLUT_MENU_NOT_IN_USE;
                    q.push_back(Action::Int3 { window: Some(id), f: s, a, b: x, c: y, mods: None });
                }
                if let Some(s) = self.menu_state {
                    q.push_back(Action::Int { window: Some(id), f: s, value: GLUT_MENU_NOT_IN_USE });
                }
            }
        }
    }
}

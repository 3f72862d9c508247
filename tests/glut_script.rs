//! softgl's headless GLUT without C: the SOFTGL_GLUT_* parser and the main loop's state machine
//! (`Glut::next_action`), driven as the FFI drives it, with the callbacks' effects simulated between steps.

use softgl::glut::enums::*;
use softgl::glut::script::{Action, Button, Event, Script, parse_events};
use softgl::glut::{Glut, MenuItem};

unsafe extern "C" fn v() {}
unsafe extern "C" fn i1(_: i32) {}
unsafe extern "C" fn i2(_: i32, _: i32) {}
unsafe extern "C" fn key(_: u8, _: i32, _: i32) {}
unsafe extern "C" fn mouse(_: i32, _: i32, _: i32, _: i32) {}

#[test]
fn settings_parse() {
    let s = Script::parse(
        Some("3"),
        Some("20"),
        Some("out/%w-%f.pam"),
        Some("0:key:a;2:mouse:left:down:10,20+shift+ctrl@2"),
    )
    .unwrap();
    assert_eq!((s.frames, s.tick_ms), (3, 20));
    assert_eq!(s.path(2, 7), "out/2-0007.pam");
    assert_eq!(s.events.len(), 2);
    assert_eq!(s.events[0].event, Event::Key { key: b'a', up: false, mods: 0 });
    assert_eq!(s.events[1].window, Some(2));
    let mods = GLUT_ACTIVE_SHIFT | GLUT_ACTIVE_CTRL;
    assert_eq!(s.events[1].event, Event::Mouse { button: Button::Left, down: true, x: 10, y: 20, mods });
    let d = Script::parse(None, None, None, None).unwrap();
    assert_eq!((d.frames, d.tick_ms, d.path(1, 0).as_str()), (1, 40, "glut_1_0000.png"));
}

#[test]
fn every_event_kind_parses_and_bad_ones_do_not() {
    let e = parse_events(
        "1:key:#59;1:keyup:@;2:special:F12+alt;2:specialup:PAGE_DOWN;3:motion:1,2;3:passive:3,4;4:menu:right:2/1;5:reshape:64,32",
    )
    .unwrap();
    assert_eq!(e[0].event, Event::Key { key: b';', up: false, mods: 0 });
    assert_eq!((&e[1].event, e[1].window), (&Event::Key { key: b'@', up: true, mods: 0 }, None));
    assert_eq!(e[2].event, Event::Special { key: GLUT_KEY_F12, up: false, mods: GLUT_ACTIVE_ALT });
    assert_eq!(e[3].event, Event::Special { key: GLUT_KEY_PAGE_DOWN, up: true, mods: 0 });
    assert_eq!(e[6].event, Event::Menu { button: Button::Right, path: vec![2, 1] });
    assert_eq!(e[7].event, Event::Reshape { w: 64, h: 32 });
    for bad in [
        "x:key:a",
        "1:key:ab",
        "1:special:F13",
        "1:mouse:left:sideways:1,2",
        "1:menu:left:0",
        "1:reshape:0,5",
        "1:nothing:1",
    ] {
        assert!(parse_events(bad).is_err(), "{bad} parsed");
    }
}

/// A short name of an action, for comparing sequences.
fn name(a: &Action) -> String {
    match a {
        Action::Reshape { window, w, h, .. } => format!("reshape{window}:{w}x{h}"),
        Action::Resize { window, w, h } => format!("resize{window}:{w}x{h}"),
        Action::Int { value, window, .. } => format!("int{}:{value}", window.unwrap_or(0)),
        Action::Key { key, mods, .. } => format!("key:{}:{mods}", *key as char),
        Action::Int3 { a, .. } => format!("int3:{a}"),
        Action::Mouse { button, state, x, y, .. } => format!("mouse:{button}:{state}:{x},{y}"),
        Action::Int2 { a, b, .. } => format!("int2:{a},{b}"),
        Action::Idle { .. } => "idle".into(),
        Action::Menu { menu, value, .. } => format!("menu{menu}:{value}"),
        Action::Display { window, .. } => format!("display{window}"),
    }
}

#[test]
fn the_loop_follows_the_contract() {
    let mut g = Glut::default();
    g.init_size = (100, 80);
    g.script =
        Script::parse(Some("3"), Some("40"), None, Some("1:key:q+shift;1:menu:right:2;2:reshape:50,60")).unwrap();
    let w = g.create_window("a", None, None);
    {
        let cb = &mut g.windows.get_mut(&w).unwrap().callbacks;
        cb.display = Some(v);
        cb.reshape = Some(i2);
        cb.visibility = Some(i1);
        cb.keyboard = Some(key);
        cb.mouse = Some(mouse);
    }
    g.create_menu(Some(i1));
    g.menu_mut().unwrap().items.push(MenuItem::Entry { label: "a".into(), value: 10 });
    g.menu_mut().unwrap().items.push(MenuItem::Entry { label: "b".into(), value: 20 });
    g.windows.get_mut(&w).unwrap().menus[GLUT_RIGHT_BUTTON as usize] = g.current_menu;
    g.menu_state = Some(i1);
    g.add_timer(40, i1, 5);
    let mut seen = Vec::new();
    while let Some(a) = g.next_action() {
        seen.push(format!("t{}:{}", g.clock_ms, name(&a)));
        // The display callback swaps a double-buffered window (or returns, single-buffered): a frame.
        if let Action::Display { window, .. } = a {
            assert!(g.next_frame_path(window).is_some());
            // An animating program posts its next redisplay.
            g.windows.get_mut(&window).unwrap().redisplay = true;
        }
    }
    let want = [
        "t0:reshape1:100x80",
        "t0:int1:1",
        "t0:display1",
        "t40:key:q:1",
        // Menu state GLUT_MENU_IN_USE (1), menu 1's callback with entry 2's value, GLUT_MENU_NOT_IN_USE (0).
        "t40:int1:1",
        "t40:menu1:20",
        "t40:int1:0",
        // The timer, due at 40 ms, with the window current at glutTimerFunc.
        "t40:int1:5",
        "t40:display1",
        "t80:resize1:50x60",
        "t80:reshape1:50x60",
        "t80:display1",
    ];
    assert_eq!(seen, want);
    assert_eq!(g.frames_captured, 3);
    assert_eq!(g.script.path(1, 2), "glut_1_0002.png");
}

#[test]
fn the_loop_ends_when_nothing_can_happen() {
    let mut g = Glut::default();
    g.script = Script::parse(Some("100"), None, None, None).unwrap();
    let w = g.create_window("a", None, None);
    g.windows.get_mut(&w).unwrap().callbacks.display = Some(v);
    let mut n = 0;
    while let Some(a) = g.next_action() {
        if let Action::Display { window, .. } = a {
            g.next_frame_path(window);
        }
        n += 1;
    }
    // The default reshape and one display; then no idle, timer, redisplay or event is left.
    assert_eq!((n, g.frames_captured, g.lp.iter), (2, 1, 0));
}

#[test]
fn idle_and_leave() {
    let mut g = Glut::default();
    let w = g.create_window("a", None, None);
    g.windows.get_mut(&w).unwrap().callbacks.display = Some(v);
    g.idle = Some(v);
    g.script.frames = 1000;
    let mut idles = 0;
    while let Some(a) = g.next_action() {
        if let Action::Idle { .. } = a {
            idles += 1;
            if idles == 5 {
                g.lp.leave = true;
            }
        }
    }
    assert_eq!((idles, g.lp.iter), (5, 4));
}

#[test]
fn program_reshapes_and_moves_take_effect_at_the_next_iteration() {
    let mut g = Glut::default();
    g.script.frames = 2;
    let w = g.create_window("a", None, None);
    {
        let cb = &mut g.windows.get_mut(&w).unwrap().callbacks;
        cb.display = Some(v);
        cb.reshape = Some(i2);
        cb.position = Some(i2);
    }
    let mut seen = Vec::new();
    while let Some(a) = g.next_action() {
        seen.push(format!("t{}:{}", g.clock_ms, name(&a)));
        if let Action::Display { window, .. } = a {
            g.next_frame_path(window);
            // The display callback calls glutReshapeWindow(40, 30) and glutPositionWindow(5, 6) once.
            let win = g.windows.get_mut(&window).unwrap();
            if win.w == 300 {
                win.pending_size = Some((40, 30));
                (win.x, win.y, win.pending_position) = (5, 6, true);
            }
        }
    }
    let want = [
        "t0:reshape1:300x300",
        "t0:display1",
        "t40:resize1:40x30",
        "t40:reshape1:40x30",
        "t40:int2:5,6",
        "t40:display1",
    ];
    assert_eq!(seen, want);
}

#[test]
fn hidden_windows_are_not_displayed_and_hear_of_it() {
    let mut g = Glut::default();
    g.script.frames = 3;
    let w = g.create_window("a", None, None);
    {
        let cb = &mut g.windows.get_mut(&w).unwrap().callbacks;
        cb.display = Some(v);
        cb.visibility = Some(i1);
    }
    g.add_timer(40, i1, 7);
    g.add_timer(80, i1, 8);
    let mut seen = Vec::new();
    while let Some(a) = g.next_action() {
        seen.push(format!("t{}:{}", g.clock_ms, name(&a)));
        let win = g.windows.get_mut(&w).unwrap();
        match a {
            Action::Display { window, .. } => {
                g.next_frame_path(window);
            }
            // Timer 7 calls glutHideWindow and glutPostRedisplay; timer 8 glutShowWindow (as src/ffi/glut.rs).
            Action::Int { value: 7, .. } => {
                (win.visible, win.pending_visibility, win.redisplay) = (false, Some(false), true);
            }
            Action::Int { value: 8, .. } => win.pending_visibility = Some(true),
            _ => {}
        }
    }
    // 40: hidden, the posted redisplay waits; 80: visibility GLUT_NOT_VISIBLE (0), the show asked; 120: GLUT_VISIBLE
    // (1) and the display.
    let want = [
        "t0:reshape1:300x300",
        "t0:int1:1",
        "t0:display1",
        "t40:int1:7",
        "t80:int1:0",
        "t80:int1:8",
        "t120:int1:1",
        "t120:display1",
    ];
    assert_eq!(seen, want);
}

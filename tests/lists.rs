//! Display lists through the safe API: a list replays exactly as its commands executed one by one, including the
//! vertex blocks glEndList compiles glBegin … glEnd runs into (tested in the states where a block must fall back
//! to replaying its commands). Independent quads are the exception by design: a replayed list's quads take the
//! draw pipeline's diagonal, as Mesa 22 draws lists indexed (c_tests/dlist_quads.c), so quad strips stand in
//! for them here.

use glam::{DVec3, DVec4, Vec3, Vec4};
use softgl::command::Command;
use softgl::context::lists::ListMode;
use softgl::{Context, ContextConfig, Precision, Primitive};

mod support;

use support::Rng;

/// A glBegin … glEnd run with colours and normals at random places (sometimes none before the first vertex).
fn run(rng: &mut Rng, mode: Primitive, n: usize) -> Vec<Command> {
    let mut cmds = vec![Command::Begin(mode)];
    for _ in 0..n {
        if rng.next().is_multiple_of(3) {
            cmds.push(Command::Color(Vec4::new(rng.f().abs(), rng.f().abs(), rng.f().abs(), 1.0)));
        }
        if rng.next().is_multiple_of(4) {
            cmds.push(Command::Normal(Vec3::new(rng.f(), rng.f(), 1.0)));
        }
        cmds.push(Command::Vertex(DVec4::new(rng.f() as f64, rng.f() as f64, rng.f() as f64 * 0.5, 1.0)));
    }
    if rng.next().is_multiple_of(2) {
        cmds.push(Command::Color(Vec4::new(0.2, 0.9, 0.4, 1.0)));
    }
    cmds.push(Command::End);
    cmds
}

fn context(precision: Precision, lit: bool, color_material: bool) -> Context {
    support::lit_context(48, 40, precision, lit.then_some(Vec4::new(0.3, 0.5, 1.0, 0.0)), color_material)
}

#[test]
fn lists_replay_as_their_commands() {
    let mut rng = Rng(7);
    let modes =
        [Primitive::Triangles, Primitive::TriangleStrip, Primitive::QuadStrip, Primitive::Lines, Primitive::Polygon];
    for case in 0..40usize {
        let precision = if case % 5 == 4 { Precision::Double } else { Precision::Single };
        let (lit, cm) = (case.is_multiple_of(2), case.is_multiple_of(3));
        let mode = modes[case % modes.len()];
        // Some runs longer than a batch (6144 vertices), so that a block is split as glVertex splits them.
        let n = if case.is_multiple_of(7) { 7000 } else { 3 + (rng.next() % 40) as usize };
        let mut cmds = run(&mut rng, mode, n);
        cmds.insert(0, Command::Translate(DVec3::new(0.1, 0.0, 0.0)));
        cmds.extend(run(&mut rng, Primitive::Triangles, 9));
        // Called inside an open glBegin in some cases: the block's own glBegin fails, its vertices join the open
        // primitive.
        let inside = case % 4 == 1;
        let (mut a, mut b) = (context(precision, lit, cm), context(precision, lit, cm));
        for c in [&mut a, &mut b] {
            c.color(Vec4::new(0.5, 0.5, 1.0, 1.0));
            c.normal(Vec3::new(0.0, 0.0, 1.0));
        }
        if inside {
            a.begin(Primitive::Triangles).unwrap();
            b.begin(Primitive::Triangles).unwrap();
        }
        for cmd in &cmds {
            let _ = a.submit(cmd.clone());
        }
        b.new_list(1, ListMode::Compile).unwrap_or(());
        for cmd in &cmds {
            let _ = b.submit(cmd.clone());
        }
        let _ = b.end_list();
        b.call_list(1).unwrap();
        if inside {
            let _ = a.end();
            let _ = b.end();
        }
        assert_eq!(a.get_error(), b.get_error(), "case {case}: errors");
        assert_eq!(a.state().current, b.state().current, "case {case}: current attributes");
        assert_eq!(a.state().lighting.materials, b.state().lighting.materials, "case {case}: materials");
        let (fa, fb) = (a.framebuffer().color.clone(), b.framebuffer().color.clone());
        assert!(fa.iter().any(|p| p[..3] != [0, 0, 0]), "case {case}: something is drawn");
        let differ = fa.iter().zip(&fb).filter(|(x, y)| x != y).count();
        assert_eq!(differ, 0, "case {case}: pixels differ");
    }
}

#[test]
fn compile_does_not_execute_and_compile_and_execute_does() {
    let mut c = Context::with_size(ContextConfig::default(), 8, 8);
    c.new_list(3, ListMode::Compile).unwrap();
    c.submit(Command::Color(Vec4::new(1.0, 0.0, 0.0, 1.0))).unwrap();
    c.end_list().unwrap();
    assert_eq!(c.state().current.color, Vec4::ONE);
    c.new_list(4, ListMode::CompileAndExecute).unwrap();
    c.submit(Command::Color(Vec4::new(0.0, 1.0, 0.0, 1.0))).unwrap();
    c.end_list().unwrap();
    assert_eq!(c.state().current.color, Vec4::new(0.0, 1.0, 0.0, 1.0));
    c.call_list(3).unwrap();
    assert_eq!(c.state().current.color, Vec4::new(1.0, 0.0, 0.0, 1.0));
}

#[test]
fn compile_and_execute_draws_at_once() {
    // GL 1.5 §5.4: under GL_COMPILE_AND_EXECUTE commands execute as they are compiled, so a read inside the list
    // sees what was drawn (Mesa 22.3.6 has not drawn it yet and returns the old pixel: CONFORMANCE.md).
    let mut c = Context::with_size(ContextConfig::default(), 8, 8);
    c.new_list(1, ListMode::CompileAndExecute).unwrap();
    c.submit(Command::Color(Vec4::new(0.0, 1.0, 0.0, 1.0))).unwrap();
    c.submit(Command::Rect([-1.0, -1.0, 1.0, 1.0])).unwrap();
    let mut px = [0u8; 4];
    c.read_pixels(4, 4, 1, 1, softgl::enums::GL_RGBA, softgl::enums::GL_UNSIGNED_BYTE, &mut px).unwrap();
    assert_eq!(px, [0, 255, 0, 255]);
    c.end_list().unwrap();
}

#[test]
fn self_calling_call_lists_stop_at_the_work_bound() {
    // A list that calls itself 16 times through glCallLists would run 16^64 lists: it stops after
    // MAX_LIST_CALLS executions with GL_OUT_OF_MEMORY, in well under a second in a release build.
    let mut c = Context::with_size(ContextConfig::default(), 8, 8);
    c.new_list(1, ListMode::Compile).unwrap();
    c.submit(Command::CallLists(vec![1u32; 16].into_boxed_slice())).unwrap();
    c.end_list().unwrap();
    c.call_list(1).unwrap();
    assert_eq!(c.get_error(), Some(softgl::GlError::OutOfMemory));
    // The bound holds for one outermost glCallLists too, however many offsets it has.
    c.call_lists(&[1u32; 64]).unwrap();
    assert_eq!(c.get_error(), Some(softgl::GlError::OutOfMemory));
    // The next call starts a fresh count, and a list that stays within it raises nothing.
    c.new_list(2, ListMode::Compile).unwrap();
    c.submit(Command::CallList(3)).unwrap();
    c.end_list().unwrap();
    c.call_list(2).unwrap();
    assert_eq!(c.get_error(), None);
}

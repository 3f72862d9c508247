//! Evaluators through the safe API, where Mesa 22.3 is wrong and the C comparison cannot be the reference
//! (CONFORMANCE.md): GL 1.5 §5.1 says that evaluated colours, normals and texture coordinates are given to the
//! evaluated vertex only, leaving the current values (and so a tracked colour material) unchanged, and display lists
//! keep every command of a glBegin … glEnd run.

use glam::{Vec3, Vec4};
use softgl::command::Command;
use softgl::context::lists::ListMode;
use softgl::state::eval::{Coord, Map1, Map2, MapKind};
use softgl::state::lighting::LightParam;
use softgl::{Capability, Context, ContextConfig, PolygonMode, Primitive};

/// A horizontal line through the centres of pixel row 16 of a 32 x 32 window.
const LINE: [f32; 6] = [-0.9, 0.03125, 0.0, 0.9, 0.03125, 0.0];

fn line_context() -> Context {
    let mut c = Context::with_size(ContextConfig::default(), 32, 32);
    c.map1(MapKind::Vertex3, Map1::new(MapKind::Vertex3, 0.0, 1.0, 3, 2, &LINE).unwrap()).unwrap();
    c.set_enabled(Capability::Map1(MapKind::Vertex3 as u8), true).unwrap();
    c.map_grid1(8, 0.0, 1.0).unwrap();
    c
}

/// Mesa leaves another attribute's value (the current colour's, or zero) in the current normal after a mesh with
/// a normal map enabled or just disabled.
#[test]
fn normal_maps_leave_the_current_normal() {
    let mut c = line_context();
    let n = Map1::new(MapKind::Normal, 0.0, 1.0, 3, 2, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0]).unwrap();
    c.map1(MapKind::Normal, n).unwrap();
    c.color(Vec4::new(1.0, 1.0, 1.0, 1.0));
    c.normal(Vec3::new(0.0, 1.0, 0.0));
    c.set_enabled(Capability::Map1(MapKind::Normal as u8), true).unwrap();
    c.eval_mesh1(PolygonMode::Line, 0, 8).unwrap();
    assert_eq!(c.state().current.normal, Vec3::Y);
    c.set_enabled(Capability::Map1(MapKind::Normal as u8), false).unwrap();
    c.eval_mesh1(PolygonMode::Line, 0, 8).unwrap();
    assert_eq!(c.state().current.normal, Vec3::Y);
    // Lit by a light along +y with the current normal: 0.2·0.2 ambient + 0.8 diffuse.
    c.set_enabled(Capability::Lighting, true).unwrap();
    c.set_enabled(Capability::Light(0), true).unwrap();
    c.light(0, LightParam::Position(Vec4::new(0.0, 1.0, 0.0, 0.0))).unwrap();
    c.eval_mesh1(PolygonMode::Line, 0, 8).unwrap();
    let fb = c.framebuffer();
    assert_eq!(fb.color[16 * 32 + 16], [214, 214, 214, 255]);
}

/// Mesa writes garbage ((0, 0, 0, 0), or misaligned material values) into the tracked material after a mesh with
/// a colour map under GL_COLOR_MATERIAL; the material follows the current colour, not the evaluated ones.
#[test]
fn colour_maps_leave_the_tracked_material() {
    let mut c = Context::with_size(ContextConfig::default(), 16, 16);
    let p = [-1.0, -1.0, 0.0, -1.0, 1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 1.0, 0.0];
    c.map2(MapKind::Vertex3, Map2::new(MapKind::Vertex3, [0.0, 1.0, 0.0, 1.0], [6, 3], [2, 2], &p).unwrap()).unwrap();
    let red_blue = [1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0];
    let col = Map2::new(MapKind::Color4, [0.0, 1.0, 0.0, 1.0], [8, 4], [2, 2], &red_blue).unwrap();
    c.map2(MapKind::Color4, col).unwrap();
    for k in [MapKind::Vertex3, MapKind::Color4] {
        c.set_enabled(Capability::Map2(k as u8), true).unwrap();
    }
    c.material(
        softgl::Face::Front,
        softgl::state::lighting::MaterialParam::Shininess(softgl::state::lighting::Exponent::new(30.0).unwrap()),
    );
    c.color(Vec4::new(0.0, 1.0, 0.0, 1.0));
    c.set_enabled(Capability::ColorMaterial, true).unwrap();
    c.set_enabled(Capability::Lighting, true).unwrap();
    c.map_grid2(4, 0.0, 1.0, 4, 0.0, 1.0).unwrap();
    c.eval_mesh2(PolygonMode::Fill, 0, 4, 0, 4).unwrap();
    let m = c.state().lighting.materials[0];
    assert_eq!((m.ambient, m.diffuse), (Vec4::new(0.0, 1.0, 0.0, 1.0), Vec4::new(0.0, 1.0, 0.0, 1.0)));
    assert_eq!(c.state().current.color, Vec4::new(0.0, 1.0, 0.0, 1.0));
}

/// Mesa drops a glColor compiled between glBegin and glEnd together with glEvalCoord or glEvalPoint (the vertices
/// take the colour current when the list runs, and the list leaves that colour current).
#[test]
fn lists_keep_colours_beside_evaluations() {
    let mut c = line_context();
    c.point_size(3.0).unwrap();
    c.color(Vec4::new(1.0, 0.5, 0.0, 1.0));
    c.new_list(1, ListMode::Compile).unwrap();
    for cmd in [
        Command::Begin(Primitive::Points),
        Command::Color(Vec4::new(0.0, 1.0, 1.0, 1.0)),
        Command::EvalPoint1(4),
        Command::EvalCoord(Coord::U(0.25)),
        Command::End,
    ] {
        c.submit(cmd).unwrap();
    }
    c.end_list().unwrap();
    c.call_list(1).unwrap();
    assert_eq!(c.state().current.color, Vec4::new(0.0, 1.0, 1.0, 1.0));
    let fb = c.framebuffer();
    // u = 0.5 → x = 0: pixel column 16 (the point covers 15..=17); u = 0.25 → x = −0.45: column 8 or 9.
    assert_eq!(fb.color[16 * 32 + 16], [0, 255, 255, 255]);
    assert!(fb.color[16 * 32 + 7..16 * 32 + 11].contains(&[0, 255, 255, 255]));
}

/// The largest meshes below glEvalMesh's work bound, and one above it (GL_OUT_OF_MEMORY, nothing drawn).
#[test]
fn mesh_work_is_bounded() {
    let mut c = Context::with_size(ContextConfig::default(), 32, 32);
    c.map1(MapKind::Vertex3, Map1::new(MapKind::Vertex3, 0.0, 1.0, 3, 1, &[0.0, 0.0, 0.0]).unwrap()).unwrap();
    c.set_enabled(Capability::Map1(MapKind::Vertex3 as u8), true).unwrap();
    let t = std::time::Instant::now();
    // 2^24 / (32 + 3) vertices.
    c.eval_mesh1(PolygonMode::Point, 0, 470_000).unwrap();
    c.framebuffer();
    eprintln!("1-D order 1, 470K points: {:?}", t.elapsed());
    assert_eq!(c.eval_mesh1(PolygonMode::Point, 0, 490_000), Err(softgl::GlError::OutOfMemory));
    let p: Vec<f32> = (0..30 * 30 * 4).map(|i| (i % 7) as f32 * 0.1).collect();
    let m = Map2::new(MapKind::Vertex4, [0.0, 1.0, 0.0, 1.0], [120, 4], [30, 30], &p).unwrap();
    c.map2(MapKind::Vertex4, m).unwrap();
    c.set_enabled(Capability::Map2(MapKind::Vertex4 as u8), true).unwrap();
    c.set_enabled(Capability::AutoNormal, true).unwrap();
    c.map_grid2(20, 0.0, 1.0, 20, 0.0, 1.0).unwrap();
    let t = std::time::Instant::now();
    // 2^24 / (32 + 3600 + 3600 · 30) vertices: 21 · 3 · 2 = 126 of a 30 x 30 map.
    c.eval_mesh2(PolygonMode::Fill, 0, 20, 0, 3).unwrap();
    c.framebuffer();
    eprintln!("2-D 30x30 with GL_AUTO_NORMAL, 126 vertices: {:?}", t.elapsed());
    assert_eq!(c.eval_mesh2(PolygonMode::Fill, 0, 20, 0, 4), Err(softgl::GlError::OutOfMemory));
}

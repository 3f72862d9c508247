//! glPushAttrib / glPopAttrib / glPushClientAttrib / glPopClientAttrib through the safe API: every group round
//! trips (set, push, change, pop, query equals the set value), GL_ENABLE_BIT restores the enables and nothing else,
//! GL_ALL_ATTRIB_BITS, the client stack, the stack limits and errors, and the choices `state/attrib.rs` documents.

use glam::{Vec3, Vec4};
use softgl::enums::*;
use softgl::state::lighting::{ColorMaterialMode, Exponent, LightModelParam, LightParam, MaterialParam, SpotCutoff};
use softgl::{
    Capability, ClearMask, CompareFunc, Context, ContextConfig, Face, FrontFace, GlError, HintMode, HintTarget,
    MatrixMode, PolygonMode, Primitive, ShadeModel,
};

fn ctx() -> Context {
    Context::with_size(ContextConfig::default(), 16, 16)
}

/// What glGet returns for each of `pnames`, and glGetLight / glGetMaterial for the lighting group.
fn snapshot(c: &mut Context, pnames: &[u32]) -> Vec<Vec<f64>> {
    let mut v: Vec<Vec<f64>> = pnames.iter().map(|&p| c.get(p).unwrap().raw().to_vec()).collect();
    for light in [0, 2] {
        for p in [GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_CUTOFF] {
            v.push(c.get_light(light, p).unwrap().raw().to_vec());
        }
    }
    for face in [Face::Front, Face::Back] {
        for p in [GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS] {
            v.push(c.get_material(face, p).unwrap().raw().to_vec());
        }
    }
    v
}

/// Every glGet pname of the groups softgl keeps.
const ALL_PNAMES: &[u32] = &[
    GL_CURRENT_COLOR,
    GL_CURRENT_NORMAL,
    GL_POINT_SIZE,
    GL_LINE_WIDTH,
    GL_CULL_FACE,
    GL_CULL_FACE_MODE,
    GL_FRONT_FACE,
    GL_POLYGON_MODE,
    GL_LIGHTING,
    GL_LIGHT0,
    GL_LIGHT2,
    GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_COLOR_CONTROL,
    GL_COLOR_MATERIAL,
    GL_COLOR_MATERIAL_FACE,
    GL_COLOR_MATERIAL_PARAMETER,
    GL_SHADE_MODEL,
    GL_DEPTH_TEST,
    GL_DEPTH_FUNC,
    GL_DEPTH_WRITEMASK,
    GL_DEPTH_CLEAR_VALUE,
    GL_VIEWPORT,
    GL_DEPTH_RANGE,
    GL_MATRIX_MODE,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_COLOR_CLEAR_VALUE,
    GL_COLOR_WRITEMASK,
    GL_DITHER,
    GL_PERSPECTIVE_CORRECTION_HINT,
    GL_POINT_SMOOTH_HINT,
    GL_LINE_SMOOTH_HINT,
    GL_POLYGON_SMOOTH_HINT,
    GL_FOG_HINT,
    GL_SCISSOR_TEST,
    GL_SCISSOR_BOX,
    GL_PACK_ALIGNMENT,
    GL_UNPACK_ROW_LENGTH,
];

/// Sets every group to values other than the defaults (`alt` picks a second set).
fn set_all(c: &mut Context, alt: bool) {
    let k = if alt { 0.5 } else { 0.25 };
    c.color(Vec4::new(k, 0.1, 0.2, 0.3));
    c.normal(Vec3::new(0.0, k, 1.0));
    c.point_size(if alt { 6.0 } else { 3.0 }).unwrap();
    c.line_width(if alt { 4.0 } else { 2.0 }).unwrap();
    c.set_enabled(Capability::CullFace, !alt).unwrap();
    c.cull_face(if alt { Face::FrontAndBack } else { Face::Front }).unwrap();
    c.front_face(if alt { FrontFace::CounterClockwise } else { FrontFace::Clockwise }).unwrap();
    c.polygon_mode(Face::Back, if alt { PolygonMode::Point } else { PolygonMode::Line }).unwrap();
    c.set_enabled(Capability::Lighting, !alt).unwrap();
    c.set_enabled(Capability::Light(0), alt).unwrap();
    c.set_enabled(Capability::Light(2), !alt).unwrap();
    c.light(2, LightParam::Diffuse(Vec4::new(k, 0.5, 0.5, 1.0))).unwrap();
    c.light(2, LightParam::Position(Vec4::new(1.0, k, 3.0, 1.0))).unwrap();
    c.light(0, LightParam::SpotCutoff(SpotCutoff::new(if alt { 30.0 } else { 45.0 }).unwrap())).unwrap();
    c.light_model(LightModelParam::Ambient(Vec4::new(k, k, k, 1.0))).unwrap();
    c.light_model(LightModelParam::LocalViewer(!alt)).unwrap();
    c.light_model(LightModelParam::TwoSide(!alt)).unwrap();
    c.light_model(LightModelParam::SeparateSpecular(!alt)).unwrap();
    c.material(Face::Front, MaterialParam::Emission(Vec4::new(k, 0.0, 0.0, 1.0)));
    c.material(Face::Back, MaterialParam::Shininess(Exponent::new(if alt { 64.0 } else { 10.0 }).unwrap()));
    c.color_material(if alt { Face::Front } else { Face::Back }, ColorMaterialMode::Specular).unwrap();
    c.shade_model(if alt { ShadeModel::Smooth } else { ShadeModel::Flat }).unwrap();
    c.set_enabled(Capability::DepthTest, !alt).unwrap();
    c.depth_func(if alt { CompareFunc::Greater } else { CompareFunc::LessEqual }).unwrap();
    c.depth_mask(alt).unwrap();
    c.clear_depth(k as f64).unwrap();
    c.viewport(1, 2, if alt { 9 } else { 5 }, 6).unwrap();
    c.depth_range(k as f64, 0.75).unwrap();
    c.matrix_mode(if alt { MatrixMode::Texture } else { MatrixMode::Projection }).unwrap();
    c.set_enabled(Capability::Normalize, !alt).unwrap();
    c.set_enabled(Capability::RescaleNormal, !alt).unwrap();
    c.clear_color(Vec4::new(k, 0.0, 1.0, 1.0)).unwrap();
    c.color_mask([alt, true, !alt, true]).unwrap();
    c.set_enabled(Capability::Dither, alt).unwrap();
    let h = if alt { HintMode::Fastest } else { HintMode::Nicest };
    for t in [
        HintTarget::PerspectiveCorrection,
        HintTarget::PointSmooth,
        HintTarget::LineSmooth,
        HintTarget::PolygonSmooth,
        HintTarget::Fog,
    ] {
        c.hint(t, h).unwrap();
    }
    c.set_enabled(Capability::ScissorTest, !alt).unwrap();
    c.scissor(3, 4, if alt { 7 } else { 5 }, 6).unwrap();
}

/// For one bit: the values set before the push come back after the pop, and the pnames of `others` keep the
/// values set after the push.
fn round_trip(bit: u32, mine: &[u32]) {
    let mut c = ctx();
    set_all(&mut c, false);
    let before = snapshot(&mut c, mine);
    c.push_attrib(bit).unwrap();
    set_all(&mut c, true);
    let changed = snapshot(&mut c, mine);
    assert_ne!(before, changed, "bit {bit:#x}: the change must be visible");
    let others: Vec<u32> = ALL_PNAMES.iter().copied().filter(|p| !mine.contains(p)).collect();
    let others_changed: Vec<_> = others.iter().map(|&p| c.get(p).unwrap().raw().to_vec()).collect();
    c.pop_attrib().unwrap();
    let after = snapshot(&mut c, mine);
    let n = mine.len();
    if bit == GL_LIGHTING_BIT {
        assert_eq!(after, before, "the lighting group comes back, lights and materials too");
    } else {
        assert_eq!(after[..n], before[..n], "bit {bit:#x}: the saved group comes back");
        // The lights and materials of `snapshot` are lighting state: only the lighting pop restores them.
        assert_eq!(after[n..], changed[n..], "bit {bit:#x}: lights and materials keep their new values");
    }
    let others_after: Vec<_> = others.iter().map(|&p| c.get(p).unwrap().raw().to_vec()).collect();
    for ((p, a), b) in others.iter().zip(&others_after).zip(&others_changed) {
        assert_eq!(a, b, "bit {bit:#x}: pname {p:#x} is not in the group and keeps its new value");
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn every_group_round_trips() {
    round_trip(GL_CURRENT_BIT, &[GL_CURRENT_COLOR, GL_CURRENT_NORMAL]);
    round_trip(GL_POINT_BIT, &[GL_POINT_SIZE]);
    round_trip(GL_LINE_BIT, &[GL_LINE_WIDTH]);
    round_trip(GL_POLYGON_BIT, &[GL_CULL_FACE, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_POLYGON_MODE]);
    round_trip(
        GL_LIGHTING_BIT,
        &[
            GL_LIGHTING,
            GL_LIGHT0,
            GL_LIGHT2,
            GL_LIGHT_MODEL_AMBIENT,
            GL_LIGHT_MODEL_LOCAL_VIEWER,
            GL_LIGHT_MODEL_TWO_SIDE,
            GL_LIGHT_MODEL_COLOR_CONTROL,
            GL_COLOR_MATERIAL,
            GL_COLOR_MATERIAL_FACE,
            GL_COLOR_MATERIAL_PARAMETER,
            GL_SHADE_MODEL,
        ],
    );
    round_trip(GL_DEPTH_BUFFER_BIT, &[GL_DEPTH_TEST, GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK, GL_DEPTH_CLEAR_VALUE]);
    round_trip(GL_VIEWPORT_BIT, &[GL_VIEWPORT, GL_DEPTH_RANGE]);
    round_trip(GL_TRANSFORM_BIT, &[GL_MATRIX_MODE, GL_NORMALIZE, GL_RESCALE_NORMAL]);
    round_trip(GL_COLOR_BUFFER_BIT, &[GL_COLOR_CLEAR_VALUE, GL_COLOR_WRITEMASK, GL_DITHER]);
    round_trip(
        GL_HINT_BIT,
        &[
            GL_PERSPECTIVE_CORRECTION_HINT,
            GL_POINT_SMOOTH_HINT,
            GL_LINE_SMOOTH_HINT,
            GL_POLYGON_SMOOTH_HINT,
            GL_FOG_HINT,
        ],
    );
    round_trip(GL_SCISSOR_BIT, &[GL_SCISSOR_TEST, GL_SCISSOR_BOX]);
}

#[test]
fn groups_without_state_are_accepted_and_save_nothing() {
    for bit in [
        // (GL_FOG_BIT, GL_ACCUM_BUFFER_BIT and GL_STENCIL_BUFFER_BIT have state now: c_tests/fog_state.c,
        // accum_state.c and stencil_buffer.c push and pop them against OSMesa.)
        GL_POLYGON_STIPPLE_BIT,
        GL_PIXEL_MODE_BIT,
        GL_EVAL_BIT,
        GL_LIST_BIT,
        GL_TEXTURE_BIT,
        0,
    ] {
        round_trip(bit, &[]);
    }
}

#[test]
fn enable_bit_restores_every_enable_and_nothing_else() {
    let mut c = ctx();
    set_all(&mut c, false);
    let caps: Vec<Capability> = Capability::all().collect();
    let before: Vec<bool> = caps.iter().map(|&cap| c.is_enabled(cap).unwrap()).collect();
    c.push_attrib(GL_ENABLE_BIT).unwrap();
    for (&cap, &on) in caps.iter().zip(&before) {
        c.set_enabled(cap, !on).unwrap();
    }
    c.depth_func(CompareFunc::Always).unwrap();
    c.point_size(9.0).unwrap();
    c.cull_face(Face::Back).unwrap();
    c.pop_attrib().unwrap();
    let after: Vec<bool> = caps.iter().map(|&cap| c.is_enabled(cap).unwrap()).collect();
    // GL_COLOR_SUM is the exception, as in Mesa 22.3: glPopAttrib leaves it as it was set (CONFORMANCE.md).
    let want: Vec<bool> =
        caps.iter().zip(&before).map(|(&cap, &on)| if cap == Capability::ColorSum { !on } else { on }).collect();
    assert_eq!(after, want);
    // glGet of the enables agrees with glIsEnabled.
    for (&cap, &on) in caps.iter().zip(&want) {
        assert_eq!(c.get(u32::from(cap)).unwrap().booleans().next(), Some(on), "{cap:?}");
    }
    assert_eq!(c.state().depth.func, CompareFunc::Always);
    assert_eq!(c.state().point.size, 9.0);
    assert_eq!(c.state().polygon.cull_face_mode, Face::Back);
}

#[test]
fn all_attrib_bits_restores_every_group_and_leaves_matrices_and_pixel_store() {
    let mut c = ctx();
    set_all(&mut c, false);
    let before = snapshot(&mut c, ALL_PNAMES);
    c.push_attrib(GL_ALL_ATTRIB_BITS).unwrap();
    set_all(&mut c, true);
    c.translate(Vec3::new(1.0, 2.0, 3.0)).unwrap(); // the texture matrix (set_all's alternative mode)
    c.push_matrix().unwrap();
    c.pixel_store(GL_PACK_ALIGNMENT, 8).unwrap();
    c.pixel_store(GL_UNPACK_ROW_LENGTH, 5).unwrap();
    c.pop_attrib().unwrap();
    let after = snapshot(&mut c, ALL_PNAMES);
    // Everything but the pixel store (client state) comes back.
    let n = ALL_PNAMES.len();
    assert_eq!(after[..n - 2], before[..n - 2]);
    assert_eq!(after[n..], before[n..]);
    assert_eq!(c.get(GL_PACK_ALIGNMENT).unwrap().integers().next(), Some(8));
    assert_eq!(c.get(GL_UNPACK_ROW_LENGTH).unwrap().integers().next(), Some(5));
    // The matrices and their stacks are in no group.
    assert_eq!(c.get(GL_TEXTURE_STACK_DEPTH).unwrap().integers().next(), Some(2));
    assert_eq!(c.get(GL_TEXTURE_MATRIX).unwrap().raw()[12..15], [1.0, 2.0, 3.0]);
}

#[test]
fn client_stack_saves_the_pixel_store() {
    let mut c = ctx();
    c.pixel_store(GL_PACK_ALIGNMENT, 2).unwrap();
    c.pixel_store(GL_UNPACK_SKIP_ROWS, 3).unwrap();
    c.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
    c.pixel_store(GL_PACK_ALIGNMENT, 8).unwrap();
    c.pixel_store(GL_UNPACK_SKIP_ROWS, 7).unwrap();
    c.point_size(5.0).unwrap(); // server state: not the client stack's
    c.pop_client_attrib().unwrap();
    assert_eq!(c.get(GL_PACK_ALIGNMENT).unwrap().integers().next(), Some(2));
    assert_eq!(c.get(GL_UNPACK_SKIP_ROWS).unwrap().integers().next(), Some(3));
    assert_eq!(c.state().point.size, 5.0);
    // The vertex-array bit is accepted (nothing to save yet) and leaves the pixel store alone.
    c.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT).unwrap();
    c.pixel_store(GL_PACK_ALIGNMENT, 1).unwrap();
    c.pop_client_attrib().unwrap();
    assert_eq!(c.get(GL_PACK_ALIGNMENT).unwrap().integers().next(), Some(1));
    c.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS).unwrap();
    c.pixel_store(GL_PACK_ALIGNMENT, 4).unwrap();
    c.pop_client_attrib().unwrap();
    assert_eq!(c.get(GL_PACK_ALIGNMENT).unwrap().integers().next(), Some(1));
    assert_eq!(c.get_error(), None);
}

fn depth(c: &mut Context, pname: u32) -> i32 {
    c.get(pname).unwrap().integers().next().unwrap()
}

#[test]
fn stacks_overflow_at_17_and_underflow_with_nothing_changed() {
    let mut c = ctx();
    assert_eq!((depth(&mut c, GL_MAX_ATTRIB_STACK_DEPTH), depth(&mut c, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH)), (16, 16));
    for i in 0..16 {
        assert_eq!(depth(&mut c, GL_ATTRIB_STACK_DEPTH), i);
        c.point_size(1.0 + i as f32).unwrap();
        c.push_attrib(if i == 0 { 0 } else { GL_POINT_BIT }).unwrap(); // a mask of 0 is an entry too
        c.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
    }
    assert_eq!(depth(&mut c, GL_ATTRIB_STACK_DEPTH), 16);
    assert_eq!(depth(&mut c, GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    let top = c.state().attrib_stack.last().cloned();
    assert_eq!(c.push_attrib(GL_ALL_ATTRIB_BITS), Err(GlError::StackOverflow));
    assert_eq!(c.get_error(), Some(GlError::StackOverflow));
    assert_eq!(c.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS), Err(GlError::StackOverflow));
    assert_eq!(c.get_error(), Some(GlError::StackOverflow));
    assert_eq!(depth(&mut c, GL_ATTRIB_STACK_DEPTH), 16);
    assert_eq!(c.state().attrib_stack.last().cloned(), top);
    c.point_size(30.0).unwrap();
    for i in (0..16).rev() {
        c.pop_attrib().unwrap();
        c.pop_client_attrib().unwrap();
        // Each entry above the first saved the point size set just before it.
        let want = if i == 0 { 2.0 } else { 1.0 + i as f32 };
        assert_eq!(c.state().point.size, want);
    }
    assert_eq!(depth(&mut c, GL_ATTRIB_STACK_DEPTH), 0);
    assert_eq!(c.pop_attrib(), Err(GlError::StackUnderflow));
    assert_eq!(c.get_error(), Some(GlError::StackUnderflow));
    assert_eq!(c.pop_client_attrib(), Err(GlError::StackUnderflow));
    assert_eq!(c.get_error(), Some(GlError::StackUnderflow));
    assert_eq!(c.state().point.size, 2.0);
}

#[test]
fn errors_between_begin_and_end_change_nothing() {
    let mut c = ctx();
    c.push_attrib(GL_POINT_BIT).unwrap();
    c.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
    c.begin(Primitive::Points).unwrap();
    assert_eq!(c.push_attrib(GL_ALL_ATTRIB_BITS), Err(GlError::InvalidOperation));
    assert_eq!(c.pop_attrib(), Err(GlError::InvalidOperation));
    assert_eq!(c.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS), Err(GlError::InvalidOperation));
    assert_eq!(c.pop_client_attrib(), Err(GlError::InvalidOperation));
    c.end().unwrap();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    assert_eq!(depth(&mut c, GL_ATTRIB_STACK_DEPTH), 1);
    assert_eq!(depth(&mut c, GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
}

#[test]
fn light_positions_come_back_in_eye_coordinates() {
    let mut c = ctx();
    c.translate(Vec3::new(0.0, 0.0, -5.0)).unwrap();
    c.light(1, LightParam::Position(Vec4::new(1.0, 2.0, 3.0, 1.0))).unwrap();
    c.light(1, LightParam::SpotDirection(Vec3::new(0.0, 1.0, 0.0))).unwrap();
    let pos = c.get_light(1, GL_POSITION).unwrap().raw().to_vec();
    let dir = c.get_light(1, GL_SPOT_DIRECTION).unwrap().raw().to_vec();
    c.push_attrib(GL_LIGHTING_BIT).unwrap();
    c.rotate(90.0, Vec3::X).unwrap();
    c.light(1, LightParam::Position(Vec4::new(0.0, 0.0, 1.0, 0.0))).unwrap();
    c.pop_attrib().unwrap();
    // As stored at the push, not transformed again by the modelview current at the pop.
    assert_eq!(c.get_light(1, GL_POSITION).unwrap().raw(), &pos[..]);
    assert_eq!(c.get_light(1, GL_SPOT_DIRECTION).unwrap().raw(), &dir[..]);
    assert_eq!(pos, vec![1.0, 2.0, -2.0, 1.0]);
}

#[test]
fn tracked_material_follows_the_current_colour_after_a_pop() {
    let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
    let blue = Vec4::new(0.0, 0.0, 1.0, 1.0);
    let diffuse = |c: &Context| c.state().lighting.materials[0].diffuse;
    // GL_LIGHTING_BIT: the saved materials come back, then the tracked ones take the current colour.
    let mut c = ctx();
    c.color(blue);
    c.set_enabled(Capability::ColorMaterial, true).unwrap();
    c.material(Face::Front, MaterialParam::Specular(blue)); // not tracked: saved and restored
    c.push_attrib(GL_LIGHTING_BIT).unwrap();
    c.color(red);
    c.material(Face::Front, MaterialParam::Specular(red));
    c.pop_attrib().unwrap();
    assert_eq!((diffuse(&c), c.state().lighting.materials[0].specular), (red, blue));
    // GL_CURRENT_BIT: the restored colour is tracked.
    c.push_attrib(GL_CURRENT_BIT).unwrap();
    c.color(blue);
    c.pop_attrib().unwrap();
    assert_eq!((c.state().current.color, diffuse(&c)), (red, red));
    // GL_ENABLE_BIT turning colour material back on tracks the current colour, as glEnable does.
    c.push_attrib(GL_ENABLE_BIT).unwrap();
    c.set_enabled(Capability::ColorMaterial, false).unwrap();
    c.color(blue);
    c.pop_attrib().unwrap();
    assert_eq!(diffuse(&c), blue);
}

#[test]
fn a_pop_rebuilds_the_plan() {
    let mut c = ctx();
    let tri = |c: &mut Context| {
        c.clear(ClearMask::COLOR).unwrap();
        c.begin(Primitive::Triangles).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
            c.vertex(Vec4::new(x, y, 0.0, 1.0));
        }
        c.end().unwrap();
        c.framebuffer().color[8 * 16 + 8]
    };
    assert_eq!(tri(&mut c), [255; 4]);
    c.push_attrib(GL_POLYGON_BIT).unwrap();
    c.set_enabled(Capability::CullFace, true).unwrap();
    c.cull_face(Face::Front).unwrap();
    assert_eq!(tri(&mut c), [0; 4]); // culled, with a plan built for it
    c.pop_attrib().unwrap();
    assert_eq!(tri(&mut c), [255; 4]);
}

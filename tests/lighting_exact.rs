//! Lighting cases where Mesa 22.3 is wrong or unstable, checked against the GL 1.5 lighting equation (§2.14.1)
//! evaluated here in f64, independently of softgl's lighting stage. Each scene is a large triangle whose
//! vertices share one normal, colour and (up to the w divide) eye position, so that every pixel has the lit
//! colour of its vertices, and the centre pixel must equal rint(255·clamp(c)) of the f64 value (±1 LSB for f32).

use glam::{Vec3, Vec4};
use softgl::state::lighting::{ColorMaterialMode, Exponent, LightModelParam, LightParam, MaterialParam};
use softgl::{Capability, Context, ContextConfig, Face, Primitive};

type C3 = [f64; 3];

fn dot(a: C3, b: C3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn sub(a: C3, b: C3) -> C3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: C3, b: C3) -> C3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn unit(a: C3) -> C3 {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

/// One light of the reference equation.
struct RefLight {
    position: [f64; 4],
    diffuse: C3,
    specular: C3,
}

/// The spec's c_pri for one light without spot or attenuation: e + a·a_cs + a·a_l(=0) + d·d_l·(n⊙l) + f·s·s_l·(n⊙ĥ)^sh.
#[allow(clippy::too_many_arguments)]
fn reference(
    eye_v: C3,
    n: C3,
    light: &RefLight,
    local_viewer: bool,
    emission: C3,
    ambient: C3,
    scene: C3,
    diffuse: C3,
    specular: C3,
    shininess: f64,
) -> C3 {
    let p = light.position;
    let vp =
        if p[3] == 0.0 { unit([p[0], p[1], p[2]]) } else { unit(sub([p[0] / p[3], p[1] / p[3], p[2] / p[3]], eye_v)) };
    let ndotl = dot(n, vp);
    let view = if local_viewer { unit([-eye_v[0], -eye_v[1], -eye_v[2]]) } else { [0.0, 0.0, 1.0] };
    let h = unit(add(vp, view));
    let spec = if ndotl > 0.0 { if shininess == 0.0 { 1.0 } else { dot(n, h).max(0.0).powf(shininess) } } else { 0.0 };
    let mut c = [0.0; 3];
    for k in 0..3 {
        c[k] = emission[k]
            + ambient[k] * scene[k]
            + diffuse[k] * light.diffuse[k] * ndotl.max(0.0)
            + specular[k] * light.specular[k] * spec;
    }
    c
}

fn to_byte(v: f64) -> i32 {
    (v.clamp(0.0, 1.0) * 255.0).round() as i32
}

/// Draws one triangle covering the centre of a 16x16 window with identity matrices, all vertices at (x, y, z, w)
/// scaled per vertex so that x/w, y/w span the window; returns the centre pixel.
fn draw(ctx: &mut Context, clockwise: bool, z: f32, w: f32, color: Vec4, normal: Vec3) -> [u8; 4] {
    ctx.clear(softgl::ClearMask::COLOR).unwrap();
    ctx.begin(Primitive::Triangles).unwrap();
    ctx.color(color);
    ctx.normal(normal);
    let mut corners = [(-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0)];
    if clockwise {
        corners.swap(1, 2);
    }
    for (x, y) in corners {
        ctx.vertex(Vec4::new(x * w, y * w, z * w, w));
    }
    ctx.end().unwrap();
    ctx.framebuffer().color[8 * 16 + 8]
}

fn assert_close(got: [u8; 4], want: C3, what: &str) {
    for k in 0..3 {
        let d = (got[k] as i32 - to_byte(want[k])).abs();
        assert!(d <= 1, "{what}: channel {k}: softgl {} vs exact {} ({:?})", got[k], to_byte(want[k]), want);
    }
}

fn lit_context() -> Context {
    let mut ctx = Context::with_size(ContextConfig::default(), 16, 16);
    ctx.set_enabled(Capability::Lighting, true).unwrap();
    ctx.set_enabled(Capability::Light(0), true).unwrap();
    ctx
}

/// Mesa 22.3 gets GL_COLOR_MATERIAL on GL_BACK alone wrong with two-sided lighting (its back triangle comes out
/// cyan where the colour is green); the spec says the back diffuse follows the colour.
#[test]
fn back_face_colour_material_follows_the_colour() {
    let mut ctx = lit_context();
    ctx.light_model(LightModelParam::TwoSide(true)).unwrap();
    ctx.material(Face::Back, MaterialParam::Diffuse(Vec4::new(0.1, 0.2, 0.5, 1.0)));
    ctx.color(Vec4::new(0.0, 1.0, 0.0, 1.0));
    ctx.color_material(Face::Back, ColorMaterialMode::Diffuse).unwrap();
    ctx.set_enabled(Capability::ColorMaterial, true).unwrap();
    // A clockwise (back-facing) triangle whose normal points away, so the flipped normal faces the light.
    let got = draw(&mut ctx, true, 0.0, 1.0, Vec4::new(0.0, 1.0, 0.0, 1.0), Vec3::new(0.0, 0.0, -1.0));
    let light = RefLight { position: [0.0, 0.0, 1.0, 0.0], diffuse: [1.0; 3], specular: [1.0; 3] };
    let want = reference(
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        &light,
        false,
        [0.0; 3],
        [0.2; 3],
        [0.2; 3],
        [0.0, 1.0, 0.0],
        [0.0; 3],
        0.0,
    );
    assert_close(got, want, "back colour material");
    // And glGetMaterial shows the tracked colour right after glEnable (GL 1.5 §2.14.3).
    let v = ctx.get_material(Face::Back, softgl::enums::GL_DIFFUSE).unwrap();
    assert_eq!(v.floats().collect::<Vec<_>>(), vec![0.0, 1.0, 0.0, 1.0]);
}

/// Mesa ignores the vertex w for positional lights; the spec divides: a vertex at (0, 0, -4, 2) is at z = -2.
#[test]
fn positional_lights_see_the_divided_eye_position() {
    for w in [1.0f32, 2.0, 0.5] {
        let mut ctx = lit_context();
        ctx.light(0, LightParam::Position(Vec4::new(0.7, 0.4, 0.0, 1.0))).unwrap();
        let got = draw(&mut ctx, false, -0.5, w, Vec4::ONE, Vec3::Z);
        // The centre pixel's eye position: x = y = 0 (NDC centre), z = -0.5 after the divide by w.
        let light = RefLight { position: [0.7, 0.4, 0.0, 1.0], diffuse: [1.0; 3], specular: [1.0; 3] };
        // Every vertex has eye z = -0.5 after the divide; x, y differ per vertex, so compare with the vertex
        // values interpolated: the reference at the three vertices, averaged as the rasterizer interpolates at
        // the centre (barycentric (0.5, 0.25, 0.25)).
        let verts = [[-1.0, -1.0], [3.0, -1.0], [-1.0, 3.0]];
        let weights = [0.5, 0.25, 0.25];
        let mut want = [0.0; 3];
        for (v, b) in verts.iter().zip(weights) {
            let c = reference(
                [v[0], v[1], -0.5],
                [0.0, 0.0, 1.0],
                &light,
                false,
                [0.0; 3],
                [0.2; 3],
                [0.2; 3],
                [0.8; 3],
                [0.0; 3],
                0.0,
            );
            for k in 0..3 {
                want[k] += b * c[k].clamp(0.0, 1.0);
            }
        }
        assert_close(got, want, &format!("vertex w = {w}"));
    }
}

/// 0⁰ = 1: with shininess exactly 0 the specular term is the full specular colour wherever n·l > 0, even where
/// n·ĥ ≤ 0; a tiny positive shininess gives 0 there.
#[test]
fn shininess_zero_lights_fully() {
    for (shininess, spec_on) in [(0.0f32, true), (1e-6, false)] {
        let mut ctx = lit_context();
        // Light grazing from +x so that n·l > 0 but the half vector points away from n.
        ctx.light(0, LightParam::Position(Vec4::new(1.0, 0.0, 0.01, 0.0))).unwrap();
        ctx.material(Face::Front, MaterialParam::Specular(Vec4::new(0.5, 0.5, 0.5, 1.0)));
        ctx.material(Face::Front, MaterialParam::Diffuse(Vec4::new(0.0, 0.0, 0.0, 1.0)));
        ctx.material(Face::Front, MaterialParam::Shininess(Exponent::new(shininess).unwrap()));
        // Normal tilted towards +x and away from the viewer.
        let n = Vec3::new(0.6, 0.0, -0.8);
        let got = draw(&mut ctx, false, 0.0, 1.0, Vec4::ONE, n);
        let base = 0.2 * 0.2;
        let want = base + if spec_on { 0.5 } else { 0.0 };
        assert_close(got, [want; 3], &format!("shininess {shininess}"));
    }
}

/// GL_PHONG_WIN (GL_WIN_phong_shading) evaluates the equation per fragment: a point light just above the middle
/// of a large triangle lights the middle pixel as the f64 equation at that pixel's eye position says, where
/// Gouraud shading, interpolating the dim vertex colours, is far darker.
#[test]
fn phong_shading_lights_each_pixel() {
    let run = |model: softgl::ShadeModel| {
        let mut ctx = lit_context();
        ctx.light(0, LightParam::Position(Vec4::new(0.0, 0.0, 0.5, 1.0))).unwrap();
        ctx.shade_model(model).unwrap();
        draw(&mut ctx, false, 0.0, 1.0, Vec4::ONE, Vec3::Z)
    };
    let phong = run(softgl::ShadeModel::Phong);
    let gouraud = run(softgl::ShadeModel::Smooth);
    // The centre pixel (8, 8) of 16x16 samples at NDC (1/16, 1/16): eye position (0.0625, 0.0625, 0).
    let light = RefLight { position: [0.0, 0.0, 0.5, 1.0], diffuse: [1.0; 3], specular: [1.0; 3] };
    let want = reference(
        [0.0625, 0.0625, 0.0],
        [0.0, 0.0, 1.0],
        &light,
        false,
        [0.0; 3],
        [0.2; 3],
        [0.2; 3],
        [0.8; 3],
        [0.0; 3],
        0.0,
    );
    assert_close(phong, want, "per-pixel lighting");
    assert!((phong[0] as i32) - (gouraud[0] as i32) > 40, "phong {phong:?} vs gouraud {gouraud:?}");
}

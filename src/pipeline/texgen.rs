//! Texture coordinate generation (GL 1.5 §2.11.4, GL 1.3's REFLECTION_MAP and NORMAL_MAP): each enabled
//! coordinate of a unit computed per vertex, as Mesa 22's fixed-function vertex program (`ffvertex_prog.c`,
//! `build_texture_transform`) computes it in f32 on llvmpipe, before the texture matrix (which the pipeline
//! applies after, to all four coordinates).
//!
//! ```text
//! OBJECT_LINEAR  p_o · (x_o, y_o, z_o, w_o)             (a DP4, summed ((w + z) + y) + x)
//! EYE_LINEAR     p_e · (x_e, y_e, z_e, w_e)             (p_e the plane given times M⁻¹ at glTexGen: TexGen::eye_plane)
//! SPHERE_MAP     u = e · rsq(e · e) (e = eye position xyz), d = n · u, r = u − (d + d)·n,
//!                k = rsq(((1 − (d + d)·n_z) + u_z)² + r_y² + r_x²) · 0.5, s = r_x·k + 0.5, t = r_y·k + 0.5
//! REFLECTION_MAP r (s, t, r = r_x, r_y, r_z)
//! NORMAL_MAP     n (s, t, r = n_x, n_y, n_z)
//! ```
//!
//! Every DP3 and DP4 sums its products from the last ((z + y) + x: NIR's reduction), unlike the MUL/MAD
//! chains of the position transforms (`transform::transform_point`, x first). `n` is the eye-space normal
//! when eye coordinates are needed (every mode but OBJECT_LINEAR needs them in Mesa): the rows of the inverse
//! transpose of the modelview's upper 3×3 dotted with the current normal, then normalized under GL_NORMALIZE
//! (n · rsq(n · n)), otherwise left as it is (`eye_normal`). rsq(x) is 1/√|x| (llvmpipe's exact square root
//! and division). There is no fused multiply-add: llvmpipe lowers the program's MADs to a multiply and an add.
//! A coordinate whose generation is off is the current texture coordinate's.
//!
//! Checked against llvmpipe through GL_FEEDBACK (`tests/texenv_llvmpipe.rs`): OBJECT_LINEAR, EYE_LINEAR,
//! REFLECTION_MAP and NORMAL_MAP bit for bit given Mesa's inverse modelview; SPHERE_MAP bit for bit in 99.5% of
//! the coordinates and otherwise at most 1.2e-7 apart (one ulp of 1.0; a difference not found in the program
//! Mesa runs).

use glam::{Mat4, Vec3, Vec4};

pub use crate::plan::texgen::{Gen, TexGenPlan};

/// A DP4 as llvmpipe runs it: NIR's reduction sums the products from the last, ((w + z) + y) + x.
#[inline]
fn dp4(a: Vec4, b: Vec4) -> f32 {
    ((a.w * b.w + a.z * b.z) + a.y * b.y) + a.x * b.x
}

/// A DP3 likewise: (z + y) + x.
#[inline]
fn dp3(a: Vec3, b: Vec3) -> f32 {
    (a.z * b.z + a.y * b.y) + a.x * b.x
}

/// llvmpipe's RSQ: 1/√|x|.
#[inline]
fn rsq(x: f32) -> f32 {
    1.0 / x.abs().sqrt()
}

/// The reflection vector u − 2(n·u)n with u the normalized eye position, as the program computes it.
#[inline]
fn reflect(eye: Vec4, n: Vec3) -> Vec3 {
    let e = eye.truncate();
    let u = e * rsq(dp3(e, e));
    let d = dp3(n, u);
    let d2 = d + d;
    Vec3::new(u.x - d2 * n.x, u.y - d2 * n.y, u.z - d2 * n.z)
}

/// r_z + 1 for the sphere map: (1 − (d + d)·n_z) + u_z (`reflect`'s terms).
#[inline]
fn reflect_z1(eye: Vec4, n: Vec3) -> f32 {
    let e = eye.truncate();
    let u = e * rsq(dp3(e, e));
    let d = dp3(n, u);
    let d2 = d + d;
    (1.0 - d2 * n.z) + u.z
}

/// The texture coordinates of a vertex under `plan`, before the texture matrix: `object` its position as
/// given, `eye` the modelview times it (a DP4 per row, `transform::transform_point`), `eye_normal` the normal as
/// `eye_normal` gives it, `current` its texture coordinates (kept where nothing is generated).
pub fn generate(plan: &TexGenPlan, object: Vec4, eye: Vec4, eye_normal: Vec3, current: Vec4) -> Vec4 {
    let mut out = current.to_array();
    let reflecting = plan.coords.iter().any(|g| matches!(g, Gen::Sphere | Gen::Reflection));
    let r = if reflecting { reflect(eye, eye_normal) } else { Vec3::ZERO };
    let sphere = if plan.coords.contains(&Gen::Sphere) {
        // r_z + 1 as NIR reassociates it, the constant moved next to the product: (1 − (d + d)·n_z) + u_z.
        let z1 = reflect_z1(eye, eye_normal);
        let m = dp3(Vec3::new(r.x, r.y, z1), Vec3::new(r.x, r.y, z1));
        let k = rsq(m) * 0.5;
        [r.x * k + 0.5, r.y * k + 0.5]
    } else {
        [0.0; 2]
    };
    for (i, (g, o)) in plan.coords.iter().zip(out.iter_mut()).enumerate() {
        match *g {
            Gen::Off => {}
            Gen::Object(p) => *o = dp4(object, p),
            Gen::Eye(p) => *o = dp4(eye, p),
            Gen::Sphere => *o = sphere[i.min(1)],
            Gen::Reflection => *o = r[i.min(2)],
            Gen::Normal => *o = eye_normal[i.min(2)],
        }
    }
    Vec4::from_array(out)
}

/// The eye-space normal Mesa's vertex program uses for texture generation (and lighting in eye space):
/// `n · inverse` (the rows of the inverse's transpose dotted with `n`, summed x, y, z), then under
/// GL_NORMALIZE times rsq(n · n); `rescale` (GL_RESCALE_NORMAL's factor, 1 when off) multiplies it otherwise.
pub fn eye_normal(inverse_modelview: &Mat4, n: Vec3, normalize: bool, rescale: f32) -> Vec3 {
    let m = inverse_modelview.to_cols_array();
    // Column i of the inverse (row i of its transpose) is m[4i..4i+3].
    let row = |i: usize| Vec3::new(m[4 * i], m[4 * i + 1], m[4 * i + 2]);
    let t = Vec3::new(dp3(row(0), n), dp3(row(1), n), dp3(row(2), n));
    if normalize {
        t * rsq(dp3(t, t))
    } else if rescale != 1.0 {
        t * rescale
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enums::*;
    use crate::state::texture::TexGen;
    use crate::state::texture::TexUnit;

    fn plan(modes: [u32; 4]) -> TexGenPlan {
        let mut u = TexUnit::default();
        for (g, m) in u.texgen.iter_mut().zip(modes) {
            g.mode = m;
            g.enabled = m != 0;
        }
        TexGenPlan::new(&u.texgen)
    }

    #[test]
    fn linear_modes_use_their_planes() {
        let mut u = TexUnit::default();
        u.texgen[0] =
            TexGen { mode: GL_OBJECT_LINEAR, object_plane: [1.0, 2.0, 0.0, 3.0], eye_plane: [0.0; 4], enabled: true };
        u.texgen[3] =
            TexGen { mode: GL_EYE_LINEAR, object_plane: [0.0; 4], eye_plane: [0.0, 0.0, -1.0, 0.5], enabled: true };
        let p = TexGenPlan::new(&u.texgen);
        assert!(p.active() && p.needs_eye() && !p.needs_normal());
        let t = generate(&p, Vec4::new(1.0, 1.0, 1.0, 1.0), Vec4::new(0.0, 0.0, -4.0, 1.0), Vec3::Z, Vec4::W);
        assert_eq!(t, Vec4::new(6.0, 0.0, 0.0, 4.5));
    }

    #[test]
    fn sphere_map_of_a_normal_facing_the_viewer_is_the_centre() {
        // Eye on the −z axis, normal (0, 0, 1): r = (0, 0, 1), m = 2·√(0 + 0 + 4)… s = t = 0.5.
        let p = plan([GL_SPHERE_MAP, GL_SPHERE_MAP, 0, 0]);
        let t = generate(&p, Vec4::W, Vec4::new(0.0, 0.0, -5.0, 1.0), Vec3::Z, Vec4::W);
        assert_eq!(t, Vec4::new(0.5, 0.5, 0.0, 1.0));
        // A normal at 45° in x: u = (0, 0, −1), n = (√½, 0, √½): r = (1, 0, 0) (up to rounding), s ≈ 0.5 + 1/(2√2).
        let n = Vec3::new(0.5f32.sqrt(), 0.0, 0.5f32.sqrt());
        let t = generate(&p, Vec4::W, Vec4::new(0.0, 0.0, -5.0, 1.0), n, Vec4::W);
        assert!((t.x - (0.5 + 0.5 / 2f32.sqrt())).abs() < 1e-6 && (t.y - 0.5).abs() < 1e-6, "{t}");
    }

    #[test]
    fn reflection_and_normal_maps() {
        let p = plan([GL_REFLECTION_MAP, GL_REFLECTION_MAP, GL_REFLECTION_MAP, 0]);
        let t = generate(&p, Vec4::W, Vec4::new(0.0, 0.0, -2.0, 1.0), Vec3::Z, Vec4::new(0.0, 0.0, 0.0, 0.5));
        assert_eq!(t, Vec4::new(0.0, 0.0, 1.0, 0.5));
        let p = plan([GL_NORMAL_MAP, GL_NORMAL_MAP, GL_NORMAL_MAP, 0]);
        let n = Vec3::new(0.25, -0.5, 2.0);
        assert_eq!(generate(&p, Vec4::W, Vec4::W, n, Vec4::W), Vec4::new(0.25, -0.5, 2.0, 1.0));
    }

    #[test]
    fn eye_normal_normalizes_only_under_normalize() {
        let inv = Mat4::from_scale(Vec3::new(0.5, 0.5, 0.5));
        assert_eq!(eye_normal(&inv, Vec3::new(0.0, 0.0, 1.0), false, 1.0), Vec3::new(0.0, 0.0, 0.5));
        assert_eq!(eye_normal(&inv, Vec3::new(0.0, 0.0, 1.0), true, 1.0), Vec3::Z);
        assert_eq!(eye_normal(&inv, Vec3::new(0.0, 0.0, 1.0), false, 2.0), Vec3::Z);
    }
}

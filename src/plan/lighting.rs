//! The lighting part of the plan (GL 1.5 §2.14): what `Plan::build` derives from the lighting state once per
//! state change, for the lighting stage (`pipeline/lighting.rs`) to read: the enabled lights in eye space, the unit
//! directions and half vectors of directional lights, cos(cutoff), and which evaluation path runs.

use crate::state::State;
use crate::state::lighting::ColorMaterial;
use glam::{Mat3, Mat4, Vec3, Vec4};

/// Which evaluation of the equation runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    /// Every light directional with cutoff 180, infinite viewer: VP̂ and ĥ are constants per light.
    Infinite,
    /// Anything else: positional lights, attenuation, spots, a local viewer.
    General,
}

/// An enabled light, as lighting needs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanLight {
    /// a_cli, d_cli, s_cli (RGB; light alphas do not matter).
    pub ambient: Vec3,
    /// See `ambient`.
    pub diffuse: Vec3,
    /// See `ambient`.
    pub specular: Vec3,
    /// Eye-space position; w = 0 for a directional light.
    pub position: Vec4,
    /// For a positional light: the point position.xyz / position.w (GL 1.5 §2.14.1, P_pli).
    pub at: Vec3,
    /// For a directional light: VP̂ = normalize(position.xyz).
    pub direction: Vec3,
    /// For a directional light: ĥ = normalize(VP̂ + (0, 0, 1)) (used by the infinite viewer).
    pub half: Vec3,
    /// Unit spot direction ŝ, cos(cutoff) clamped to ≥ 0 and the exponent, when cutoff ≠ 180.
    pub spot: Option<(Vec3, f32, f32)>,
    /// (k0, k1, k2) when the light is positional and they are not (1, 0, 0).
    pub attenuation: Option<[f32; 3]>,
}

/// The derived lighting state.
#[derive(Clone, Debug, PartialEq)]
pub struct LightPlan {
    /// The modelview, for eye positions.
    pub modelview: Mat4,
    /// The f64 modelview under `Precision::Double`: eye positions are computed in f64 from the positions as given
    /// and rounded to f32 once.
    pub modelview64: Option<glam::DMat4>,
    /// n_eye = normal_matrix · n: the transpose of the inverse of the modelview's upper 3×3 (GL 1.5 §2.11.3).
    pub normal_matrix: Mat3,
    /// GL_RESCALE_NORMAL's factor 1/‖third row of M_u⁻¹‖, or 1.
    pub rescale: f32,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// The enabled lights, in order.
    pub lights: Vec<PlanLight>,
    /// a_cs.
    pub scene_ambient: Vec3,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    pub local_viewer: bool,
    /// Back colours are computed (GL_LIGHT_MODEL_TWO_SIDE).
    pub two_side: bool,
    /// GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
    /// Colour material, when enabled.
    pub color_material: Option<ColorMaterial>,
    /// The evaluation path.
    pub path: Path,
}

/// Normalizes as Mesa's vertex program does: v · (1/√(v·v)).
#[inline]
pub(crate) fn normalize(v: Vec3) -> Vec3 {
    v * (1.0 / v.dot(v).sqrt())
}

impl LightPlan {
    /// The plan for `state`, or None when lighting is disabled.
    pub fn build(state: &State) -> Option<LightPlan> {
        let l = &state.lighting;
        if !l.enabled {
            return None;
        }
        let lights: Vec<PlanLight> = l
            .lights
            .iter()
            .filter(|li| li.enabled)
            .map(|li| {
                let directional = li.position.w == 0.0;
                let direction = normalize(li.position.truncate());
                let spot = (li.spot_cutoff != 180.0).then(|| {
                    let cos = ((li.spot_cutoff as f64).to_radians().cos() as f32).max(0.0);
                    (normalize(li.spot_direction), cos, li.spot_exponent)
                });
                PlanLight {
                    ambient: li.ambient.truncate(),
                    diffuse: li.diffuse.truncate(),
                    specular: li.specular.truncate(),
                    position: li.position,
                    at: li.position.truncate() / li.position.w,
                    direction,
                    half: normalize(direction + Vec3::Z),
                    spot,
                    attenuation: (!directional && li.attenuation != [1.0, 0.0, 0.0]).then_some(li.attenuation),
                }
            })
            .collect();
        let infinite = !l.model.local_viewer && lights.iter().all(|li| li.position.w == 0.0 && li.spot.is_none());
        let mut plan = LightPlan {
            modelview: Mat4::IDENTITY,
            modelview64: None,
            normal_matrix: Mat3::IDENTITY,
            rescale: 1.0,
            normalize: state.transform.normalize,
            lights,
            scene_ambient: l.model.ambient.truncate(),
            local_viewer: l.model.local_viewer,
            two_side: l.model.two_side,
            separate_specular: l.model.separate_specular,
            color_material: l.color_material.enabled.then_some(l.color_material),
            path: if infinite { Path::Infinite } else { Path::General },
        };
        plan.set_modelview(state);
        Some(plan)
    }

    /// Takes the modelview's part of the plan from `state`: the modelview, the normal matrix, the rescale factor
    /// (all that a matrix command changes; the lights are in eye space already).
    pub fn set_modelview(&mut self, state: &State) {
        let mv = *state.matrices.modelview.top();
        let mv64 = state.matrices.modelview.top64().copied();
        // Under Precision::Double the normal matrix comes from the f64 modelview, rounded once.
        // Otherwise the upper 3×3 of Mesa's inverse of the modelview (STATE_MODELVIEW_MATRIX_INVTRANS), as the
        // draw's analysis gives it.
        let inverse = match mv64 {
            Some(m) => glam::DMat3::from_mat4(m).inverse().as_mat3(),
            None => Mat3::from_mat4(state.matrices.modelview.current_inverse()),
        };
        // Row vector n · M_u⁻¹ is the column vector (M_u⁻¹)ᵀ · n.
        self.normal_matrix = inverse.transpose();
        self.rescale = rescale_factor(state.transform.rescale_normal, &inverse);
        self.modelview = mv;
        self.modelview64 = mv64;
    }
}

/// GL_RESCALE_NORMAL's factor (GL 1.5 §2.11.3) from the inverse `inverse` of the modelview's upper 3×3:
/// 1 / |its third row (m31, m32, m33)| when `on`, else 1.
pub fn rescale_factor(on: bool, inverse: &Mat3) -> f32 {
    if on {
        let row = inverse.row(2);
        1.0 / row.dot(row).sqrt()
    } else {
        1.0
    }
}

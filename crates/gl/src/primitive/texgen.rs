//! Texture coordinate generation (spec 2.10.4): OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP,
//! REFLECTION_MAP and NORMAL_MAP, applied before the texture matrix.

use super::lighting::{dot3, normalized};
use super::setup::Setup;
use super::transform::dot4;
use crate::enums::*;
use crate::limits::MAX_TEXTURE_UNITS;

/// One unit's generation: per coordinate s, t, r, q, the mode and plane (the object plane
/// for OBJECT_LINEAR, the eye plane, already in eye space, otherwise), None when disabled.
pub(crate) type TexGenUnit = (usize, [Option<(u32, [f32; 4])>; 4]);

/// Replaces the generated coordinates of `tex` for a vertex.
pub(crate) fn generate(
    s: &Setup,
    tex: &mut [[f32; 4]; MAX_TEXTURE_UNITS],
    obj: &[f32; 4],
    eye: &[f32; 4],
    normal: &[f32; 3],
) {
    // Eye normal, and the reflection vector r = u - 2 n (n . u) (spec eq. 2.4).
    let n = s.texgen_normals.as_ref().map(|x| x.apply(normal));
    let refl = n.map(|n| {
        let u = normalized([eye[0], eye[1], eye[2]]);
        let d = 2.0 * dot3(&n, &u);
        [u[0] - n[0] * d, u[1] - n[1] * d, u[2] - n[2] * d]
    });
    for (unit, gens) in &s.texgen {
        let t = &mut tex[*unit];
        for (k, g) in gens.iter().enumerate() {
            let Some((mode, plane)) = g else { continue };
            t[k] = match *mode {
                GL_OBJECT_LINEAR => dot4(plane, obj),
                GL_EYE_LINEAR => dot4(plane, eye),
                GL_SPHERE_MAP if k < 2 => {
                    let r = refl.unwrap_or_default();
                    let m = 2.0 * (r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0)).sqrt();
                    if m > 0.0 {
                        r[k] / m + 0.5
                    } else {
                        0.5
                    }
                }
                GL_REFLECTION_MAP if k < 3 => refl.unwrap_or_default()[k],
                GL_NORMAL_MAP if k < 3 => n.unwrap_or_default()[k],
                _ => t[k],
            };
        }
    }
}

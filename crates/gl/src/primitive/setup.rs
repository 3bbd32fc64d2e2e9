//! The snapshot of GL state the primitive pipeline reads (spec 2.11-2.13, 3.3-3.5), gathered
//! once per state change instead of being looked up per vertex.

use crate::enums::*;
use crate::limits::MAX_TEXTURE_UNITS;

/// Polygon offset (spec 3.5.5): factor, units and the per-mode enables.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Offset {
    pub factor: f32,
    pub units: f32,
    pub fill: bool,
    pub line: bool,
    pub point: bool,
}

/// Point-size derivation (spec 3.3: glPointSize and the point parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PointParams {
    pub size: f32,
    pub min: f32,
    pub max: f32,
    /// Distance attenuation a, b, c; `None` when it is (1, 0, 0).
    pub atten: Option<[f32; 3]>,
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            size: 1.0,
            min: 0.0,
            max: f32::MAX,
            atten: None,
        }
    }
}

impl PointParams {
    /// The parameters for glPointSize `size`, POINT_SIZE_MIN/MAX and the attenuation. Without
    /// attenuation the derived size is the same for every vertex: `size` clamped to
    /// [min, max] (the clamp of spec 3.3 applies whatever the coefficients).
    pub fn new(size: f32, min: f32, max: f32, atten: [f32; 3]) -> PointParams {
        let mut p = PointParams {
            size,
            min,
            max,
            atten: (atten != [1.0, 0.0, 0.0]).then_some(atten),
        };
        if p.atten.is_none() {
            p.size = p.clamp(size);
        }
        p
    }

    fn clamp(&self, s: f32) -> f32 {
        s.clamp(self.min, self.max.max(self.min))
    }

    /// The derived size for a vertex at eye-space distance `d` (spec 3.3 eq. 3.1; the caller
    /// passes |z_e| as Mesa does).
    pub fn derived(&self, d: f32) -> f32 {
        match self.atten {
            None => self.size,
            Some([a, b, c]) => {
                let den = a + b * d + c * d * d;
                let s = if den > 0.0 {
                    self.size * (1.0 / den).sqrt()
                } else {
                    self.size
                };
                self.clamp(s)
            }
        }
    }
}

/// Everything the pipeline needs from the GL state. Matrices are column-major.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Setup {
    pub modelview: [f32; 16],
    pub projection: [f32; 16],
    /// projection × modelview.
    pub mvp: [f32; 16],
    /// Texture matrix per unit; `None` when it is the identity.
    pub tex_matrix: [Option<[f32; 16]>; MAX_TEXTURE_UNITS],
    /// Enabled user clip planes in eye coordinates: (plane index, equation).
    pub planes: Vec<(usize, [f32; 4])>,
    /// Viewport x, y, width, height.
    pub viewport: [f32; 4],
    /// Depth range near, far.
    pub depth_range: [f32; 2],
    pub flat: bool,
    /// glFrontFace(GL_CCW).
    pub front_ccw: bool,
    /// GL_CULL_FACE enabled: the face culled (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK).
    pub cull: Option<u32>,
    /// Polygon mode of front and back faces (GL_FILL, GL_LINE, GL_POINT).
    pub poly_mode: [u32; 2],
    pub offset: Offset,
    pub point: PointParams,
    /// GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE (else the eye distance is used).
    pub fog_coord_source: bool,
    /// GL_FOG is enabled (the eye distance is only computed then).
    pub fog: bool,
    /// Texture units with coordinate generation.
    pub texgen: Vec<super::texgen::TexGenUnit>,
    /// The normal transformation, when a texgen mode needs eye normals.
    pub texgen_normals: Option<super::lighting::NormalXform>,
    /// GL_LIGHTING enabled: the lighting snapshot.
    pub lighting: Option<Box<super::lighting::Lighting>>,
    /// Resolution of the depth buffer for polygon offset units (spec 3.5.5: r).
    pub depth_r: f32,
}

pub(crate) const IDENTITY: [f32; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

impl Default for Setup {
    fn default() -> Self {
        Setup {
            modelview: IDENTITY,
            projection: IDENTITY,
            mvp: IDENTITY,
            tex_matrix: [None; MAX_TEXTURE_UNITS],
            planes: Vec::new(),
            viewport: [0.0, 0.0, 1.0, 1.0],
            depth_range: [0.0, 1.0],
            flat: false,
            front_ccw: true,
            cull: None,
            poly_mode: [GL_FILL, GL_FILL],
            offset: Offset::default(),
            point: PointParams::default(),
            fog_coord_source: false,
            fog: false,
            depth_r: 3.0 / 16_777_216.0,
            lighting: None,
            texgen: Vec::new(),
            texgen_normals: None,
        }
    }
}

impl Setup {
    /// Two-sided lighting: back faces take the back colours.
    pub fn two_sided(&self) -> bool {
        self.lighting.as_ref().is_some_and(|l| l.two_side)
    }

    /// Eye coordinates are needed: user clip planes, fog from the eye distance, point
    /// attenuation, texgen, or lighting with a positional light or a local viewer (with only
    /// infinite lights and an infinite viewer the lit colour does not depend on the vertex's
    /// position). Without them the clip coordinates are the modelview-projection product's,
    /// as Mesa computes them, so lit and unlit passes over the same geometry agree.
    pub fn need_eye(&self) -> bool {
        !self.planes.is_empty()
            || (self.fog && !self.fog_coord_source)
            || self.point.atten.is_some()
            || self.lighting.as_ref().is_some_and(|l| l.needs_eye())
            || !self.texgen.is_empty()
    }

    /// True when both faces are filled without offset: triangles take the fast path.
    pub fn plain_fill(&self) -> bool {
        self.poly_mode == [GL_FILL, GL_FILL] && !self.offset.fill
    }
}

//! FBConfigs and visuals (GLX 1.4 sections 3.3.2, 3.3.3), glXGetConfig (3.4). Owner: glx helper.
//!
//! softgl's GLX is client-side, so the FBConfigs are made here from the screen's X visuals
//! rather than read from the server: every TrueColor or DirectColor visual (any channel masks)
//! is crossed with single/double buffering, depth 0/16/24, stencil 0/8, accumulation 0/16 and
//! alpha 0/8 (softgl's colour buffers are RGBA8 whatever the visual, so destination alpha is
//! always possible, as in Mesa's Xlib driver), except that a visual with more planes than
//! colour bits (a 32-bit ARGB visual) only gets alpha 8: GLX_BUFFER_SIZE, the sum of the
//! channel sizes, is never below the visual's depth (section 3.3.3). Visuals that differ only
//! in their id get their configs listed once (see [`all_configs`]). Every config supports windows, pixmaps and
//! pbuffers, RGBA rendering only (softgl has no colour-index mode), no caveat, no
//! multisampling, no transparency, no aux buffers, no stereo.
//!
//! FBConfig handles and IDs are one number, `visual id * 64 + variant`: stable for a given X
//! server, unique over its screens (visual ids are XIDs), and decodable without any table, so
//! a handle from C is validated by decoding it and finding its visual on the display, never
//! dereferenced.
//!
//! Selection and sorting follow table 3.4 and the eleven sort rules of section 3.3.3;
//! glXChooseVisual follows table 3.8 (booleans without values, GLX_DOUBLEBUFFER exact with a
//! default of False, GLX_RGBA required since there are no colour-index visuals). Everything
//! here is plain data so it is unit-tested with made-up visual lists (`tests`). Matching and
//! sorting are `choose`.

use std::os::raw::c_int;

pub use x11_dl::glx::*;

/// X visual classes (X.h).
pub const STATIC_GRAY: c_int = 0;
pub const GRAY_SCALE: c_int = 1;
pub const STATIC_COLOR: c_int = 2;
pub const PSEUDO_COLOR: c_int = 3;
pub const TRUE_COLOR: c_int = 4;
pub const DIRECT_COLOR: c_int = 5;

/// Largest pbuffer side and size (what the drawable module allocates).
pub const MAX_PBUFFER_SIDE: c_int = crate::drawable::MAX_PBUFFER_SIZE as c_int;
pub const MAX_PBUFFER_PIXELS: c_int = crate::drawable::MAX_PBUFFER_PIXELS as c_int;

/// What a config needs to know of an X visual (the fields of XVisualInfo).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VisualDesc {
    pub visualid: u64,
    pub screen: c_int,
    pub depth: c_int,
    pub class: c_int,
    pub red_mask: u64,
    pub green_mask: u64,
    pub blue_mask: u64,
}

/// Number of variants per visual (the low bits of an FBConfig id).
const VARIANTS: u64 = 64;
const DEPTHS: [u8; 3] = [0, 16, 24];

/// One FBConfig: a visual and the buffers softgl adds to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FbConfig {
    pub visual: VisualDesc,
    pub double_buffered: bool,
    pub depth_bits: u8,
    pub stencil_bits: u8,
    pub accum_bits: u8,
    pub alpha_bits: u8,
}

/// Whether softgl renders RGBA to this visual (table 3.3: RGBA needs TrueColor/DirectColor
/// when there are no FBConfig-only modes).
pub fn usable(v: &VisualDesc) -> bool {
    matches!(v.class, TRUE_COLOR | DIRECT_COLOR)
        && v.red_mask != 0
        && v.green_mask != 0
        && v.blue_mask != 0
        && v.depth >= 8
}

/// Bits in a channel mask, at most 8 (softgl stores 8 bits a channel).
fn mask_bits(m: u64) -> c_int {
    (m.count_ones() as c_int).min(8)
}

/// Red + green + blue bits of a visual.
fn colour_bits(v: &VisualDesc) -> c_int {
    mask_bits(v.red_mask) + mask_bits(v.green_mask) + mask_bits(v.blue_mask)
}

impl FbConfig {
    /// The config with id `id` on a visual, None if `id` does not name one.
    pub fn decode(visual: VisualDesc, id: c_int) -> Option<FbConfig> {
        if id <= 0 || (id as u64) / VARIANTS != visual.visualid || !usable(&visual) {
            return None;
        }
        let v = id as u64 % VARIANTS;
        let depth = *DEPTHS.get(((v >> 1) & 3) as usize)?;
        if v & 32 == 0 && visual.depth > colour_bits(&visual) {
            return None;
        }
        Some(FbConfig {
            visual,
            double_buffered: v & 1 != 0,
            depth_bits: depth,
            stencil_bits: if v & 8 != 0 { 8 } else { 0 },
            accum_bits: if v & 16 != 0 { 16 } else { 0 },
            alpha_bits: if v & 32 != 0 { 8 } else { 0 },
        })
    }

    /// The visual id an FBConfig id belongs to.
    pub fn visual_of(id: c_int) -> u64 {
        (id.max(0) as u64) / VARIANTS
    }

    pub fn id(&self) -> c_int {
        let d = DEPTHS
            .iter()
            .position(|d| *d == self.depth_bits)
            .unwrap_or(0) as u64;
        let v = self.double_buffered as u64
            | d << 1
            | ((self.stencil_bits > 0) as u64) << 3
            | ((self.accum_bits > 0) as u64) << 4
            | ((self.alpha_bits > 0) as u64) << 5;
        (self.visual.visualid * VARIANTS + v) as c_int
    }

    /// The config glXCreateContext / glXGetConfig use for a visual nobody chose a config for:
    /// double-buffered with depth 24, stencil 8 and accumulation (the richest config, what
    /// Mesa's Xlib driver gives a plain visual), alpha when the visual has alpha planes.
    pub fn default_for(visual: VisualDesc) -> FbConfig {
        let colour = colour_bits(&visual);
        FbConfig {
            visual,
            double_buffered: true,
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 16,
            alpha_bits: if visual.depth > colour { 8 } else { 0 },
        }
    }

    /// The value of a table 3.1 attribute (or the GLX_SCREEN of glXQueryContext), None for
    /// an attribute that is not one (GLX_BAD_ATTRIBUTE).
    pub fn attrib(&self, attribute: c_int) -> Option<c_int> {
        let v = &self.visual;
        let (r, g, b) = (
            mask_bits(v.red_mask),
            mask_bits(v.green_mask),
            mask_bits(v.blue_mask),
        );
        let a = self.alpha_bits as c_int;
        let accum = self.accum_bits as c_int;
        Some(match attribute {
            GLX_FBCONFIG_ID => self.id(),
            GLX_BUFFER_SIZE => r + g + b + a,
            GLX_LEVEL | GLX_STEREO | GLX_AUX_BUFFERS | GLX_SAMPLE_BUFFERS | GLX_SAMPLES => 0,
            GLX_DOUBLEBUFFER => self.double_buffered as c_int,
            GLX_RED_SIZE => r,
            GLX_GREEN_SIZE => g,
            GLX_BLUE_SIZE => b,
            GLX_ALPHA_SIZE => a,
            GLX_DEPTH_SIZE => self.depth_bits as c_int,
            GLX_STENCIL_SIZE => self.stencil_bits as c_int,
            GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE => accum,
            GLX_ACCUM_ALPHA_SIZE => accum,
            GLX_RENDER_TYPE => GLX_RGBA_BIT,
            GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT,
            GLX_X_RENDERABLE => 1,
            GLX_X_VISUAL_TYPE => match v.class {
                DIRECT_COLOR => GLX_DIRECT_COLOR,
                _ => GLX_TRUE_COLOR,
            },
            GLX_CONFIG_CAVEAT | GLX_TRANSPARENT_TYPE => GLX_NONE,
            GLX_TRANSPARENT_INDEX_VALUE
            | GLX_TRANSPARENT_RED_VALUE
            | GLX_TRANSPARENT_GREEN_VALUE
            | GLX_TRANSPARENT_BLUE_VALUE
            | GLX_TRANSPARENT_ALPHA_VALUE => 0,
            GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT => MAX_PBUFFER_SIDE,
            GLX_MAX_PBUFFER_PIXELS => MAX_PBUFFER_PIXELS,
            GLX_VISUAL_ID => v.visualid as c_int,
            GLX_SCREEN => v.screen,
            _ => return None,
        })
    }

    /// glXGetConfig's attributes (table 3.7), None for an unknown one (GLX_BAD_ATTRIBUTE).
    pub fn visual_attrib(&self, attribute: c_int) -> Option<c_int> {
        match attribute {
            GLX_USE_GL | GLX_RGBA => Some(1),
            GLX_X_VISUAL_TYPE | GLX_CONFIG_CAVEAT | GLX_DRAWABLE_TYPE | GLX_RENDER_TYPE
            | GLX_X_RENDERABLE | GLX_SCREEN => None,
            _ => self.attrib(attribute).filter(|_| attribute != GLX_SCREEN),
        }
    }
}

/// Every config of the usable visuals, in visual order. Visuals that differ only in their id
/// (same screen, depth, class and masks) give the same configs, so only the first of them
/// gets configs listed: a server whose GLX adds one visual per server-side config (Xvfb has
/// 390 such visuals) would otherwise list 48 configs for each, and programs that try every
/// config (piglit's glx-visuals-*) would try the same 18,000 configs. The others' configs
/// still decode (`FbConfig::decode`), for glXChooseVisual's and glXCreateContext's plain
/// visuals.
pub fn all_configs(visuals: &[VisualDesc]) -> Vec<FbConfig> {
    let mut out = Vec::new();
    let mut seen: Vec<VisualDesc> = Vec::new();
    let same = |a: &VisualDesc, b: &VisualDesc| {
        VisualDesc { visualid: 0, ..*a } == VisualDesc { visualid: 0, ..*b }
    };
    for v in visuals.iter().filter(|v| usable(v)) {
        if seen.iter().any(|s| same(s, v)) {
            continue;
        }
        seen.push(*v);
        for variant in 0..VARIANTS {
            let id = (v.visualid * VARIANTS + variant) as c_int;
            if let Some(c) = FbConfig::decode(*v, id) {
                out.push(c);
            }
        }
    }
    out
}

mod choose;
pub use choose::Request;

#[cfg(test)]
mod tests;

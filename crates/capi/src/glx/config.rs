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
//! here is plain data so it is unit-tested with made-up visual lists.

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
pub const MAX_PBUFFER_SIDE: c_int = super::drawable::MAX_PBUFFER_SIZE as c_int;
pub const MAX_PBUFFER_PIXELS: c_int = super::drawable::MAX_PBUFFER_PIXELS as c_int;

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

/// A glXChooseFBConfig request: the value asked for each attribute (after defaults).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Request {
    values: Vec<(c_int, c_int)>,
}

/// How an attribute is matched (table 3.4).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Criterion {
    /// At least the requested value ("Smaller" and "Larger" select the same way).
    AtLeast,
    Exact,
    Mask,
    /// Accepted and ignored (section 3.3.3: GLX_MAX_PBUFFER_*, GLX_VISUAL_ID).
    Ignored,
}

/// Table 3.4: criterion and default value of each attribute glXChooseFBConfig accepts.
fn criterion(attribute: c_int) -> Option<(Criterion, c_int)> {
    use Criterion::*;
    Some(match attribute {
        GLX_FBCONFIG_ID => (Exact, GLX_DONT_CARE),
        GLX_BUFFER_SIZE | GLX_AUX_BUFFERS => (AtLeast, 0),
        GLX_LEVEL => (Exact, 0),
        GLX_DOUBLEBUFFER => (Exact, GLX_DONT_CARE),
        GLX_STEREO => (Exact, 0),
        GLX_RED_SIZE | GLX_GREEN_SIZE | GLX_BLUE_SIZE | GLX_ALPHA_SIZE => (AtLeast, 0),
        GLX_DEPTH_SIZE | GLX_STENCIL_SIZE => (AtLeast, 0),
        GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE => (AtLeast, 0),
        GLX_ACCUM_ALPHA_SIZE | GLX_SAMPLE_BUFFERS | GLX_SAMPLES => (AtLeast, 0),
        GLX_RENDER_TYPE => (Mask, GLX_RGBA_BIT),
        GLX_DRAWABLE_TYPE => (Mask, GLX_WINDOW_BIT),
        GLX_X_RENDERABLE | GLX_X_VISUAL_TYPE | GLX_CONFIG_CAVEAT => (Exact, GLX_DONT_CARE),
        GLX_TRANSPARENT_TYPE => (Exact, GLX_NONE),
        GLX_TRANSPARENT_INDEX_VALUE
        | GLX_TRANSPARENT_RED_VALUE
        | GLX_TRANSPARENT_GREEN_VALUE
        | GLX_TRANSPARENT_BLUE_VALUE
        | GLX_TRANSPARENT_ALPHA_VALUE => (Exact, GLX_DONT_CARE),
        GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT | GLX_MAX_PBUFFER_PIXELS => {
            (Ignored, GLX_DONT_CARE)
        }
        GLX_VISUAL_ID => (Ignored, GLX_DONT_CARE),
        _ => return None,
    })
}

/// The attributes a request holds values for (every attribute of table 3.4).
const REQUEST_ATTRIBS: [c_int; 33] = [
    GLX_FBCONFIG_ID,
    GLX_BUFFER_SIZE,
    GLX_LEVEL,
    GLX_DOUBLEBUFFER,
    GLX_STEREO,
    GLX_AUX_BUFFERS,
    GLX_RED_SIZE,
    GLX_GREEN_SIZE,
    GLX_BLUE_SIZE,
    GLX_ALPHA_SIZE,
    GLX_DEPTH_SIZE,
    GLX_STENCIL_SIZE,
    GLX_ACCUM_RED_SIZE,
    GLX_ACCUM_GREEN_SIZE,
    GLX_ACCUM_BLUE_SIZE,
    GLX_ACCUM_ALPHA_SIZE,
    GLX_SAMPLE_BUFFERS,
    GLX_SAMPLES,
    GLX_RENDER_TYPE,
    GLX_DRAWABLE_TYPE,
    GLX_X_RENDERABLE,
    GLX_X_VISUAL_TYPE,
    GLX_CONFIG_CAVEAT,
    GLX_TRANSPARENT_TYPE,
    GLX_TRANSPARENT_INDEX_VALUE,
    GLX_TRANSPARENT_RED_VALUE,
    GLX_TRANSPARENT_GREEN_VALUE,
    GLX_TRANSPARENT_BLUE_VALUE,
    GLX_TRANSPARENT_ALPHA_VALUE,
    GLX_MAX_PBUFFER_WIDTH,
    GLX_MAX_PBUFFER_HEIGHT,
    GLX_MAX_PBUFFER_PIXELS,
    GLX_VISUAL_ID,
];

impl Request {
    /// The defaults of table 3.4.
    fn defaults() -> Request {
        Request {
            values: REQUEST_ATTRIBS
                .iter()
                .filter_map(|a| criterion(*a).map(|(_, d)| (*a, d)))
                .collect(),
        }
    }

    fn set(&mut self, attribute: c_int, value: c_int) {
        if let Some(slot) = self.values.iter_mut().find(|(a, _)| *a == attribute) {
            slot.1 = value;
        }
    }

    pub fn get(&self, attribute: c_int) -> c_int {
        self.values
            .iter()
            .find(|(a, _)| *a == attribute)
            .map_or(GLX_DONT_CARE, |(_, v)| *v)
    }

    /// A glXChooseFBConfig attribute list as (name, value) pairs, None when it holds an
    /// attribute that is not in table 3.4, or GLX_DONT_CARE for GLX_LEVEL (section 3.3.3).
    pub fn from_pairs(pairs: &[(c_int, c_int)]) -> Option<Request> {
        let mut r = Request::defaults();
        for &(a, v) in pairs {
            criterion(a)?;
            if a == GLX_LEVEL && v == GLX_DONT_CARE {
                return None;
            }
            r.set(a, v);
        }
        Some(r)
    }

    /// A glXChooseVisual attribute list (table 3.8): booleans have no value. None for an
    /// unknown attribute, or one that cannot be met by an RGBA-only implementation
    /// (no GLX_RGBA: a colour-index visual was asked for).
    pub fn from_visual_list(list: &[c_int]) -> Option<Request> {
        let mut r = Request::defaults();
        r.set(GLX_DOUBLEBUFFER, 0);
        r.set(GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT);
        let mut i = 0;
        while i < list.len() {
            let a = list[i];
            match a {
                GLX_USE_GL => {}
                GLX_RGBA => r.set(GLX_RENDER_TYPE, GLX_RGBA_BIT),
                GLX_DOUBLEBUFFER | GLX_STEREO => r.set(a, 1),
                GLX_BUFFER_SIZE | GLX_LEVEL | GLX_AUX_BUFFERS | GLX_RED_SIZE | GLX_GREEN_SIZE
                | GLX_BLUE_SIZE | GLX_ALPHA_SIZE | GLX_DEPTH_SIZE | GLX_STENCIL_SIZE
                | GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE
                | GLX_ACCUM_ALPHA_SIZE | GLX_SAMPLE_BUFFERS | GLX_SAMPLES | GLX_FBCONFIG_ID => {
                    let v = *list.get(i + 1)?;
                    if a != GLX_FBCONFIG_ID {
                        r.set(a, v);
                    }
                    i += 1;
                }
                _ => return None,
            }
            i += 1;
        }
        Some(r)
    }

    fn matches(&self, c: &FbConfig) -> bool {
        let id = self.get(GLX_FBCONFIG_ID);
        if id != GLX_DONT_CARE {
            return c.id() == id;
        }
        let window = self.get(GLX_DRAWABLE_TYPE);
        let none_transparent = self.get(GLX_TRANSPARENT_TYPE) == GLX_NONE;
        self.values.iter().all(|&(a, want)| {
            let Some((crit, _)) = criterion(a) else {
                return true;
            };
            let ignored = want == GLX_DONT_CARE
                || crit == Criterion::Ignored
                || (a == GLX_X_VISUAL_TYPE
                    && window != GLX_DONT_CARE
                    && window & GLX_WINDOW_BIT == 0)
                || (none_transparent
                    && a != GLX_TRANSPARENT_TYPE
                    && (GLX_TRANSPARENT_INDEX_VALUE..=GLX_TRANSPARENT_ALPHA_VALUE).contains(&a));
            if ignored {
                return true;
            }
            let have = c.attrib(a).unwrap_or(0);
            match crit {
                Criterion::AtLeast => have >= want,
                Criterion::Exact => have == want,
                Criterion::Mask => have & want == want,
                Criterion::Ignored => true,
            }
        })
    }

    /// Sum of the given channels' sizes, counting only the channels the request asked bits
    /// of (sort rules 2 and 10).
    fn requested_bits(&self, c: &FbConfig, channels: &[c_int]) -> c_int {
        channels
            .iter()
            .filter(|a| !matches!(self.get(**a), 0 | GLX_DONT_CARE))
            .map(|a| c.attrib(*a).unwrap_or(0))
            .sum()
    }

    /// The sort key of section 3.3.3's rules 1 to 11 (smaller sorts first); ties keep the
    /// configs' order.
    fn sort_key(&self, c: &FbConfig) -> [c_int; 11] {
        let colour = [GLX_RED_SIZE, GLX_GREEN_SIZE, GLX_BLUE_SIZE, GLX_ALPHA_SIZE];
        let accum = [
            GLX_ACCUM_RED_SIZE,
            GLX_ACCUM_GREEN_SIZE,
            GLX_ACCUM_BLUE_SIZE,
            GLX_ACCUM_ALPHA_SIZE,
        ];
        let at = |a| c.attrib(a).unwrap_or(0);
        let caveat = match at(GLX_CONFIG_CAVEAT) {
            GLX_NONE => 0,
            GLX_SLOW_CONFIG => 1,
            _ => 2,
        };
        let visual_rank = match at(GLX_X_VISUAL_TYPE) {
            GLX_TRUE_COLOR => 0,
            GLX_DIRECT_COLOR => 1,
            GLX_PSEUDO_COLOR => 2,
            GLX_STATIC_COLOR => 3,
            GLX_GRAY_SCALE => 4,
            _ => 5,
        };
        [
            caveat,
            -self.requested_bits(c, &colour),
            at(GLX_BUFFER_SIZE),
            at(GLX_DOUBLEBUFFER),
            at(GLX_AUX_BUFFERS),
            at(GLX_SAMPLE_BUFFERS),
            at(GLX_SAMPLES),
            -at(GLX_DEPTH_SIZE),
            at(GLX_STENCIL_SIZE),
            -self.requested_bits(c, &accum),
            visual_rank,
        ]
    }

    /// The matching configs, best first (section 3.3.3 "Selection" and "Sorting").
    pub fn choose(&self, configs: &[FbConfig]) -> Vec<FbConfig> {
        let mut out: Vec<FbConfig> = configs
            .iter()
            .filter(|c| self.matches(c))
            .copied()
            .collect();
        out.sort_by_key(|c| self.sort_key(c));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truecolor(id: u64, depth: c_int) -> VisualDesc {
        VisualDesc {
            visualid: id,
            screen: 0,
            depth,
            class: TRUE_COLOR,
            red_mask: 0xff0000,
            green_mask: 0xff00,
            blue_mask: 0xff,
        }
    }

    fn xvfb() -> Vec<VisualDesc> {
        vec![
            truecolor(0x21, 24),
            VisualDesc {
                class: DIRECT_COLOR,
                ..truecolor(0x22, 24)
            },
            VisualDesc {
                class: PSEUDO_COLOR,
                red_mask: 0,
                green_mask: 0,
                blue_mask: 0,
                ..truecolor(0x23, 8)
            },
            truecolor(0x24, 32),
        ]
    }

    fn pairs(p: &[(c_int, c_int)]) -> Request {
        Request::from_pairs(p).expect("valid list")
    }

    #[test]
    fn visuals_differing_only_in_id_get_configs_once() {
        let mut visuals = xvfb();
        visuals.push(truecolor(0x389, 24));
        visuals.push(VisualDesc {
            class: DIRECT_COLOR,
            ..truecolor(0x38a, 24)
        });
        visuals.push(truecolor(0x38b, 32));
        visuals.push(truecolor(0x38c, 16));
        visuals[7].red_mask = 0xf800;
        visuals[7].green_mask = 0x7e0;
        visuals[7].blue_mask = 0x1f;
        let configs = all_configs(&visuals);
        // The three duplicates add nothing; the 16-bit visual differs (depth and masks).
        assert_eq!(configs.len(), 3 * 48 + 24);
        assert!(configs
            .iter()
            .all(|c| ![0x389, 0x38a, 0x38b].contains(&c.visual.visualid)));
        // A duplicate's configs still decode (for its XVisualInfo in glXCreateContext).
        let dup = FbConfig::decode(visuals[4], (0x389 * 64 + 1) as c_int).unwrap();
        assert_eq!(dup.visual.visualid, 0x389);
    }

    #[test]
    fn every_usable_visual_gets_its_configs_with_unique_decodable_ids() {
        let configs = all_configs(&xvfb());
        // 48 for each 24-bit visual; the 32-bit visual only with alpha.
        assert_eq!(configs.len(), 2 * 48 + 24);
        let mut ids: Vec<c_int> = configs.iter().map(|c| c.id()).collect();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), configs.len());
        for c in &configs {
            assert_eq!(FbConfig::decode(c.visual, c.id()), Some(*c));
            assert_eq!(FbConfig::visual_of(c.id()), c.visual.visualid);
            assert_eq!(c.attrib(GLX_FBCONFIG_ID), Some(c.id()));
            assert_eq!(
                c.attrib(GLX_DRAWABLE_TYPE),
                Some(GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT)
            );
            assert_eq!(c.attrib(GLX_CONFIG_CAVEAT), Some(GLX_NONE));
            assert_eq!(c.attrib(GLX_RENDER_TYPE), Some(GLX_RGBA_BIT));
        }
        assert!(configs.iter().all(|c| c.visual.class != PSEUDO_COLOR));
        // GLX_BUFFER_SIZE is never below the visual's depth.
        assert!(configs
            .iter()
            .all(|c| c.attrib(GLX_BUFFER_SIZE).unwrap() >= c.visual.depth));
        assert_eq!(
            FbConfig::decode(xvfb()[3], (0x24 * 64 + 1) as c_int),
            None,
            "a 32-bit visual without alpha"
        );
        // Another visual's id, an unused variant, garbage: not configs of this visual.
        let v = xvfb()[0];
        assert_eq!(FbConfig::decode(v, (0x22 * 64) as c_int), None);
        assert_eq!(FbConfig::decode(v, (0x21 * 64 + 6) as c_int), None);
        assert_eq!(FbConfig::decode(v, -5), None);
    }

    #[test]
    fn attributes_come_from_masks_and_variant() {
        let v = VisualDesc {
            depth: 16,
            red_mask: 0xf800,
            green_mask: 0x07e0,
            blue_mask: 0x001f,
            ..truecolor(0x40, 16)
        };
        let c = FbConfig {
            visual: v,
            double_buffered: true,
            depth_bits: 16,
            stencil_bits: 8,
            accum_bits: 16,
            alpha_bits: 8,
        };
        let get = |a| c.attrib(a).unwrap();
        assert_eq!(
            [GLX_RED_SIZE, GLX_GREEN_SIZE, GLX_BLUE_SIZE, GLX_ALPHA_SIZE].map(get),
            [5, 6, 5, 8]
        );
        assert_eq!(get(GLX_BUFFER_SIZE), 24);
        assert_eq!(get(GLX_DEPTH_SIZE), 16);
        assert_eq!(get(GLX_STENCIL_SIZE), 8);
        assert_eq!(get(GLX_ACCUM_ALPHA_SIZE), 16);
        assert_eq!(get(GLX_DOUBLEBUFFER), 1);
        assert_eq!(get(GLX_VISUAL_ID), 0x40);
        assert_eq!(get(GLX_X_VISUAL_TYPE), GLX_TRUE_COLOR);
        assert_eq!(c.attrib(0x7777), None);
        assert_eq!(c.visual_attrib(GLX_RGBA), Some(1));
        assert_eq!(c.visual_attrib(GLX_DRAWABLE_TYPE), None);
    }

    #[test]
    fn empty_request_sorts_by_the_spec_rules() {
        let configs = all_configs(&xvfb());
        let out = pairs(&[]).choose(&configs);
        assert_eq!(out.len(), configs.len());
        let first = out[0];
        // Rule 3 (smaller buffer size: no alpha), 4 (single first), 8 (larger depth),
        // 9 (smaller stencil), 11 (TrueColor first).
        assert_eq!(first.alpha_bits, 0);
        assert!(!first.double_buffered);
        assert_eq!(first.depth_bits, 24);
        assert_eq!(first.stencil_bits, 0);
        assert_eq!(first.visual.class, TRUE_COLOR);
        // Accumulation bits were not asked for: rule 10 does not separate these two.
        assert_eq!(out[1].accum_bits, 16 - first.accum_bits);
        let buffer: Vec<c_int> = out
            .iter()
            .map(|c| c.attrib(GLX_BUFFER_SIZE).unwrap())
            .collect();
        assert!(buffer.windows(2).all(|w| w[0] <= w[1]));
    }

    #[test]
    fn waffle_request_gets_a_double_buffered_rgba8_window_config() {
        let configs = all_configs(&xvfb());
        let req = pairs(&[
            (GLX_BUFFER_SIZE, 32),
            (GLX_RED_SIZE, 8),
            (GLX_GREEN_SIZE, 8),
            (GLX_BLUE_SIZE, 8),
            (GLX_ALPHA_SIZE, 8),
            (GLX_DEPTH_SIZE, 0),
            (GLX_STENCIL_SIZE, 0),
            (GLX_SAMPLE_BUFFERS, 0),
            (GLX_DOUBLEBUFFER, 1),
            (GLX_ACCUM_RED_SIZE, 0),
            (GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT),
            (GLX_RENDER_TYPE, GLX_RGBA_BIT),
        ]);
        let out = req.choose(&configs);
        assert!(!out.is_empty());
        assert!(out.iter().all(|c| c.double_buffered && c.alpha_bits == 8));
        assert_eq!(out[0].depth_bits, 24);
        assert_eq!(out[0].stencil_bits, 0);
        assert_eq!(out[0].visual.visualid, 0x21);
    }

    #[test]
    fn exact_mask_dont_care_and_fbconfig_id() {
        let configs = all_configs(&xvfb());
        let single = pairs(&[(GLX_DOUBLEBUFFER, 0)]).choose(&configs);
        assert!(single.iter().all(|c| !c.double_buffered));
        assert_eq!(single.len(), configs.len() / 2);
        let any = pairs(&[
            (GLX_DOUBLEBUFFER, GLX_DONT_CARE),
            (GLX_RED_SIZE, GLX_DONT_CARE),
        ]);
        assert_eq!(any.choose(&configs).len(), configs.len());
        let direct = pairs(&[(GLX_X_VISUAL_TYPE, GLX_DIRECT_COLOR)]).choose(&configs);
        assert!(direct.iter().all(|c| c.visual.class == DIRECT_COLOR));
        // Without GLX_WINDOW_BIT in the drawable type the visual type is ignored.
        let pbuf = pairs(&[
            (GLX_X_VISUAL_TYPE, GLX_DIRECT_COLOR),
            (GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT),
        ]);
        assert_eq!(pbuf.choose(&configs).len(), configs.len());
        assert!(pairs(&[(GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT)])
            .choose(&configs)
            .is_empty());
        assert!(pairs(&[(GLX_STEREO, 1)]).choose(&configs).is_empty());
        assert!(pairs(&[(GLX_LEVEL, 1)]).choose(&configs).is_empty());
        assert!(pairs(&[(GLX_SAMPLES, 4)]).choose(&configs).is_empty());
        let target = configs[77];
        let by_id = pairs(&[(GLX_FBCONFIG_ID, target.id()), (GLX_DOUBLEBUFFER, 5)]);
        assert_eq!(by_id.choose(&configs), vec![target]);
        assert!(pairs(&[(GLX_FBCONFIG_ID, 3)]).choose(&configs).is_empty());
        // Ignored attributes still take a value; unknown attributes fail the whole list.
        assert_eq!(
            pairs(&[(GLX_MAX_PBUFFER_WIDTH, 99999)])
                .choose(&configs)
                .len(),
            configs.len()
        );
        assert_eq!(Request::from_pairs(&[(0x7777, 1)]), None);
        assert_eq!(Request::from_pairs(&[(GLX_LEVEL, GLX_DONT_CARE)]), None);
    }

    #[test]
    fn larger_and_smaller_sorting() {
        let configs = all_configs(&xvfb());
        // Depth 1 is met by 16 and 24; larger depth sorts first (rule 8).
        let d = pairs(&[(GLX_DEPTH_SIZE, 1)]).choose(&configs);
        assert!(d.iter().all(|c| c.depth_bits >= 16));
        assert_eq!(d[0].depth_bits, 24);
        // Stencil: smaller first (rule 9), 8 required.
        let s = pairs(&[(GLX_STENCIL_SIZE, 1)]).choose(&configs);
        assert!(s.iter().all(|c| c.stencil_bits == 8));
        // Asked-for accumulation bits: larger first (rule 10).
        let a = pairs(&[(GLX_ACCUM_RED_SIZE, 1)]).choose(&configs);
        assert!(a.iter().all(|c| c.accum_bits == 16));
        // Asked-for alpha: more colour bits first (rule 2) beats the smaller buffer (rule 3).
        let al = pairs(&[(GLX_ALPHA_SIZE, GLX_DONT_CARE), (GLX_RED_SIZE, 1)]).choose(&configs);
        assert_eq!(al[0].alpha_bits, 0);
    }

    #[test]
    fn choose_visual_lists() {
        let configs = all_configs(&xvfb());
        // glxgears: RGBA, DOUBLEBUFFER, DEPTH 1.
        let gears = Request::from_visual_list(&[GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1])
            .unwrap()
            .choose(&configs);
        assert!(gears[0].double_buffered);
        assert_eq!(gears[0].depth_bits, 24);
        assert_eq!(gears[0].visual.class, TRUE_COLOR);
        // No GLX_DOUBLEBUFFER: single-buffered only (table 3.8, exact, default False).
        let single = Request::from_visual_list(&[GLX_RGBA, GLX_RED_SIZE, 1]).unwrap();
        assert!(single.choose(&configs).iter().all(|c| !c.double_buffered));
        // No GLX_RGBA: colour index, which softgl does not have.
        let ci = Request::from_visual_list(&[GLX_DOUBLEBUFFER]).unwrap();
        assert!(ci.choose(&configs).is_empty());
        // GLX_FBCONFIG_ID is ignored but takes a value; a missing value or unknown
        // attribute fails.
        let fb = Request::from_visual_list(&[GLX_RGBA, GLX_FBCONFIG_ID, 1]).unwrap();
        assert!(!fb.choose(&configs).is_empty());
        assert_eq!(Request::from_visual_list(&[GLX_RGBA, GLX_DEPTH_SIZE]), None);
        assert_eq!(Request::from_visual_list(&[GLX_RGBA, 0x7777]), None);
    }

    #[test]
    fn default_config_of_a_visual() {
        let c = FbConfig::default_for(truecolor(0x21, 24));
        assert!(c.double_buffered);
        assert_eq!(
            (c.depth_bits, c.stencil_bits, c.accum_bits, c.alpha_bits),
            (24, 8, 16, 0)
        );
        assert_eq!(FbConfig::default_for(truecolor(0x24, 32)).alpha_bits, 8);
        assert_eq!(FbConfig::decode(c.visual, c.id()), Some(c));
    }
}

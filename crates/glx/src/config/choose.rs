//! glXChooseFBConfig and glXChooseVisual: matching a request against the configs (GLX 1.4
//! table 3.4, table 3.8) and sorting the matches (the eleven rules of section 3.3.3).

use std::os::raw::c_int;

use super::*;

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

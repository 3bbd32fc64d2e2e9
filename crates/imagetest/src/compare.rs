//! Comparing a rendered image with its reference.
//!
//! Two implementations that both follow the spec may still differ slightly: colour
//! interpolation rounds differently (spec 2.14.9 and 3.5.1 allow it), and where the spec leaves
//! rasterization freedom (wide lines, polygon offset's implementation-dependent r, ...) edge
//! pixels may move. A scene therefore passes when at most `max_fraction` of its pixels have a
//! channel that differs by more than `channel` levels.

use crate::image::Image;

/// How far an image may be from its reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Largest difference, in 0..255 levels, that a channel may have without the pixel counting
    /// as different.
    pub channel: u8,
    /// Largest fraction (0..1) of pixels that may differ.
    pub max_fraction: f64,
}

impl Tolerance {
    /// The default: 2 levels per channel, 0.5% of the pixels.
    pub const DEFAULT: Tolerance = Tolerance {
        channel: 2,
        max_fraction: 0.005,
    };
}

impl Default for Tolerance {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// The outcome of comparing an image with its reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The sizes differ (then nothing else is meaningful).
    pub size_mismatch: bool,
    pub total: usize,
    /// Pixels with a channel off by more than the tolerance.
    pub differing: usize,
    /// The largest channel difference over the whole image.
    pub max_delta: u8,
    /// The first differing pixel (x, y from the top).
    pub first: Option<(u32, u32)>,
}

impl Comparison {
    pub fn passes(&self, tol: Tolerance) -> bool {
        !self.size_mismatch && self.differing as f64 <= tol.max_fraction * self.total as f64
    }

    /// One line for people: counts, fraction, largest difference, first differing pixel.
    pub fn summary(&self, expected: &Image, actual: &Image) -> String {
        if self.size_mismatch {
            return format!(
                "size {}x{} but reference is {}x{}",
                actual.width, actual.height, expected.width, expected.height
            );
        }
        let mut s = format!(
            "{} of {} pixels differ ({:.3}%), largest channel difference {}",
            self.differing,
            self.total,
            100.0 * self.differing as f64 / self.total.max(1) as f64,
            self.max_delta
        );
        if let Some((x, y)) = self.first {
            s += &format!(
                ", first at ({x},{y}) from top-left: expected {:?} got {:?}",
                expected.pixel(x, y),
                actual.pixel(x, y)
            );
        }
        s
    }
}

fn delta(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..4).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0)
}

/// How close Mesa's output must be to a reference Mesa made: nearly bit for bit, since
/// llvmpipe's generated code depends on the CPU's vector width, so a machine other than the one
/// that made the references may round a few values differently.
pub const NEAR_EXACT: Tolerance = Tolerance {
    channel: 1,
    max_fraction: 0.001,
};

/// `Ok` when `actual` reproduces the reference `expected` within [`NEAR_EXACT`], else the
/// comparison's summary.
pub fn reproduces(expected: &Image, actual: &Image) -> Result<(), String> {
    let c = compare(expected, actual, NEAR_EXACT.channel);
    if c.passes(NEAR_EXACT) {
        Ok(())
    } else {
        Err(c.summary(expected, actual))
    }
}

/// Compares `actual` with `expected`, counting pixels off by more than `channel` levels.
pub fn compare(expected: &Image, actual: &Image, channel: u8) -> Comparison {
    if (expected.width, expected.height) != (actual.width, actual.height) {
        return Comparison {
            size_mismatch: true,
            total: 0,
            differing: 0,
            max_delta: 0,
            first: None,
        };
    }
    let mut c = Comparison {
        size_mismatch: false,
        total: expected.width as usize * expected.height as usize,
        differing: 0,
        max_delta: 0,
        first: None,
    };
    for y in 0..expected.height {
        for x in 0..expected.width {
            let d = delta(expected.pixel(x, y), actual.pixel(x, y));
            c.max_delta = c.max_delta.max(d);
            if d > channel {
                c.differing += 1;
                c.first.get_or_insert((x, y));
            }
        }
    }
    c
}

/// The picture written on failure: expected | diff | actual, side by side, opaque. In the diff
/// panel pixels within tolerance show the reference dimmed to a quarter of its brightness, pixels
/// off by more are magenta, brighter the larger the difference.
pub fn diff_image(expected: &Image, actual: &Image, channel: u8) -> Image {
    let w = expected.width.max(actual.width);
    let h = expected.height.max(actual.height);
    let mut out = Image::new(w * 3, h);
    for y in 0..h {
        for x in 0..w {
            let e = (x < expected.width && y < expected.height).then(|| expected.pixel(x, y));
            let a = (x < actual.width && y < actual.height).then(|| actual.pixel(x, y));
            let opaque = |p: [u8; 4]| [p[0], p[1], p[2], 255];
            let mid = match (e, a) {
                (Some(e), Some(a)) if delta(e, a) <= channel => [e[0] / 4, e[1] / 4, e[2] / 4, 255],
                (Some(e), Some(a)) => {
                    let v = 128 + delta(e, a) / 2;
                    [v, 0, v, 255]
                }
                _ => [255, 0, 255, 255],
            };
            out.set_pixel(x, y, e.map_or([0, 0, 0, 255], opaque));
            out.set_pixel(w + x, y, mid);
            out.set_pixel(2 * w + x, y, a.map_or([0, 0, 0, 255], opaque));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solid(w: u32, h: u32, p: [u8; 4]) -> Image {
        Image::from_rgba(w, h, p.repeat((w * h) as usize)).unwrap()
    }

    #[test]
    fn identical_images_pass_with_zero_tolerance() {
        let a = solid(4, 4, [1, 2, 3, 4]);
        let c = compare(&a, &a, 0);
        assert_eq!((c.differing, c.max_delta, c.first), (0, 0, None));
        assert!(c.passes(Tolerance {
            channel: 0,
            max_fraction: 0.0
        }));
    }

    #[test]
    fn channel_tolerance_and_pixel_cap() {
        let a = solid(10, 10, [100, 100, 100, 255]);
        let mut b = a.clone();
        b.set_pixel(3, 2, [103, 100, 100, 255]); // off by 3
        b.set_pixel(5, 5, [100, 98, 100, 255]); // off by 2: within tolerance
        let c = compare(&a, &b, 2);
        assert_eq!((c.differing, c.max_delta, c.first), (1, 3, Some((3, 2))));
        assert!(c.passes(Tolerance {
            channel: 2,
            max_fraction: 0.01
        }));
        assert!(!c.passes(Tolerance {
            channel: 2,
            max_fraction: 0.005
        }));
    }

    #[test]
    fn size_mismatch_fails() {
        let c = compare(&solid(2, 2, [0; 4]), &solid(2, 3, [0; 4]), 255);
        assert!(c.size_mismatch && !c.passes(Tolerance::DEFAULT));
    }

    #[test]
    fn diff_image_layout() {
        let a = solid(2, 1, [200, 0, 0, 255]);
        let mut b = a.clone();
        b.set_pixel(1, 0, [0, 0, 0, 255]);
        let d = diff_image(&a, &b, 2);
        assert_eq!((d.width, d.height), (6, 1));
        assert_eq!(d.pixel(0, 0), [200, 0, 0, 255]);
        assert_eq!(d.pixel(2, 0), [50, 0, 0, 255]);
        assert_eq!(d.pixel(3, 0), [228, 0, 228, 255]);
        assert_eq!(d.pixel(5, 0), [0, 0, 0, 255]);
    }
}

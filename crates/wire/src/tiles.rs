//! Frames as changed tiles: the server keeps, per context, the last image it sent and sends
//! only the 64x64 tiles whose pixels differ, each LZ4-compressed (lz4_flex: pure safe Rust,
//! the LZ4 block format other languages have libraries for, fast enough to compress a frame
//! in well under its render time). The client keeps the image the tiles apply to.

use crate::error::{Result, WireError};
use crate::message::{Tile, TileEncoding, FRAME_TILE, MAX_SIZE};

/// An RGBA8 image, rows bottom to top (GL window order).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// `width * height * 4` bytes.
    pub pixels: Vec<u8>,
}

impl Image {
    /// The rows top to bottom, as image files store them.
    pub fn top_down(&self) -> Vec<u8> {
        let stride = self.width as usize * 4;
        if stride == 0 {
            return Vec::new();
        }
        self.pixels
            .chunks_exact(stride)
            .rev()
            .flatten()
            .copied()
            .collect()
    }

    /// The pixel at window coordinates (x, y) (y from the bottom).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        self.pixels[i..i + 4].try_into().unwrap_or([0; 4])
    }
}

/// The tile rectangles of a `width` x `height` frame, bottom row of tiles first.
pub(crate) fn rects(width: u32, height: u32) -> impl Iterator<Item = (u32, u32, u32, u32)> {
    (0..height.div_ceil(FRAME_TILE)).flat_map(move |ty| {
        (0..width.div_ceil(FRAME_TILE)).map(move |tx| {
            let (x, y) = (tx * FRAME_TILE, ty * FRAME_TILE);
            (
                x,
                y,
                (width - x).min(FRAME_TILE),
                (height - y).min(FRAME_TILE),
            )
        })
    })
}

/// The rows of tile (x, y, w, h) of `img`, as byte slices.
pub(crate) fn tile_rows(
    img: &Image,
    x: u32,
    y: u32,
    w: u32,
    h: u32,
) -> impl Iterator<Item = &[u8]> {
    let stride = img.width as usize * 4;
    let (x, w) = (x as usize * 4, w as usize * 4);
    (y..y + h).map(move |row| {
        let start = row as usize * stride + x;
        &img.pixels[start..start + w]
    })
}

/// The tiles of `new` that differ from `last` (all of them without a `last` of the same size),
/// compared in place; LZ4-compressed, or as they are when `raw` (`features::RAW_TILES`).
pub fn changed_tiles(last: Option<&Image>, new: &Image, raw: bool) -> Vec<Tile> {
    let last = last.filter(|l| l.width == new.width && l.height == new.height);
    let mut bytes = Vec::with_capacity((FRAME_TILE * FRAME_TILE * 4) as usize);
    rects(new.width, new.height)
        .filter_map(|(x, y, w, h)| {
            let same =
                last.is_some_and(|l| tile_rows(l, x, y, w, h).eq(tile_rows(new, x, y, w, h)));
            if same {
                return None;
            }
            let (encoding, data) = if raw {
                let mut data = Vec::with_capacity((w * h * 4) as usize);
                tile_rows(new, x, y, w, h).for_each(|r| data.extend_from_slice(r));
                (TileEncoding::Raw, data)
            } else {
                bytes.clear();
                tile_rows(new, x, y, w, h).for_each(|r| bytes.extend_from_slice(r));
                (TileEncoding::Lz4, lz4_flex::block::compress(&bytes))
            };
            Some(Tile {
                x,
                y,
                w,
                h,
                encoding,
                data,
            })
        })
        .collect()
}

/// Writes `tiles` into `img`, first made `width` x `height` (zeroed when its size changes).
/// Every tile is checked: inside the frame, 1..=64 on each side, exactly `w * h * 4` bytes.
pub fn apply(img: &mut Image, width: u32, height: u32, tiles: &[Tile]) -> Result<()> {
    prepare(img, width, height)?;
    let mut scratch = Vec::new();
    for t in tiles {
        apply_tile(img, (t.x, t.y, t.w, t.h), t.encoding, &t.data, &mut scratch)?;
    }
    Ok(())
}

/// Makes `img` a `width` x `height` frame (zeroed when its size changes); an error for a size
/// outside 1..=MAX_SIZE.
pub(crate) fn prepare(img: &mut Image, width: u32, height: u32) -> Result<()> {
    if !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
        return Err(WireError::Protocol(format!("frame size {width}x{height}")));
    }
    if img.width != width || img.height != height {
        *img = Image {
            width,
            height,
            pixels: vec![0; width as usize * height as usize * 4],
        };
    }
    Ok(())
}

/// Writes one tile, (x, y, w, h) and its `data` as `encoding` says, into `img` (`prepare`d),
/// checked as `apply` says; `scratch` holds a decompressed tile.
pub(crate) fn apply_tile(
    img: &mut Image,
    (x, y, w, h): (u32, u32, u32, u32),
    encoding: TileEncoding,
    data: &[u8],
    scratch: &mut Vec<u8>,
) -> Result<()> {
    let (width, height) = (img.width, img.height);
    let inside = (1..=FRAME_TILE).contains(&w)
        && (1..=FRAME_TILE).contains(&h)
        && x.checked_add(w).is_some_and(|e| e <= width)
        && y.checked_add(h).is_some_and(|e| e <= height);
    if !inside {
        return Err(WireError::Protocol(format!(
            "tile {w}x{h} at ({x}, {y}) outside the {width}x{height} frame"
        )));
    }
    let n = (w * h * 4) as usize;
    let bytes: &[u8] = match encoding {
        TileEncoding::Raw => data,
        TileEncoding::Lz4 => {
            scratch.resize(n, 0);
            let got = lz4_flex::block::decompress_into(data, scratch)
                .map_err(|e| WireError::Protocol(format!("tile at ({x}, {y}): {e}")))?;
            &scratch[..got]
        }
    };
    if bytes.len() != n {
        return Err(WireError::Protocol(format!(
            "tile at ({x}, {y}) holds {} bytes, not {n}",
            bytes.len()
        )));
    }
    let stride = width as usize * 4;
    for (r, row) in bytes.chunks_exact(w as usize * 4).enumerate() {
        let start = (y as usize + r) * stride + x as usize * 4;
        img.pixels[start..start + row.len()].copy_from_slice(row);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> Image {
        let mut pixels = Vec::new();
        for y in 0..h {
            for x in 0..w {
                pixels.extend_from_slice(&f(x, y));
            }
        }
        Image {
            width: w,
            height: h,
            pixels,
        }
    }

    #[test]
    fn first_frame_sends_every_tile_and_applies_exactly() {
        let img = image(130, 70, |x, y| [x as u8, y as u8, (x ^ y) as u8, 255]);
        for raw in [false, true] {
            let tiles = changed_tiles(None, &img, raw);
            assert_eq!(tiles.len(), 3 * 2);
            let mut got = Image::default();
            apply(&mut got, 130, 70, &tiles).unwrap();
            assert_eq!(got, img);
        }
    }

    #[test]
    fn only_changed_tiles_are_sent() {
        let a = image(130, 70, |_, _| [1, 2, 3, 4]);
        let b = image(130, 70, |x, y| {
            if (x, y) == (100, 65) {
                [9; 4]
            } else {
                [1, 2, 3, 4]
            }
        });
        let tiles = changed_tiles(Some(&a), &b, false);
        assert_eq!(tiles.len(), 1);
        assert_eq!(
            (tiles[0].x, tiles[0].y, tiles[0].w, tiles[0].h),
            (64, 64, 64, 6)
        );
        let mut got = a.clone();
        apply(&mut got, 130, 70, &tiles).unwrap();
        assert_eq!(got, b);
        assert!(changed_tiles(Some(&b), &b, true).is_empty());
    }

    #[test]
    fn a_resize_sends_everything() {
        let a = image(64, 64, |_, _| [0; 4]);
        let b = image(65, 64, |_, _| [0; 4]);
        assert_eq!(changed_tiles(Some(&a), &b, false).len(), 2);
    }

    #[test]
    fn bad_tiles_are_errors() {
        let mut img = Image::default();
        let good = lz4_flex::block::compress(&[7u8; 16]);
        let tile = |x, y, w, h, lz4: &[u8]| Tile {
            x,
            y,
            w,
            h,
            encoding: TileEncoding::Lz4,
            data: lz4.to_vec(),
        };
        let raw = |len: usize| Tile {
            x: 0,
            y: 0,
            w: 2,
            h: 2,
            encoding: TileEncoding::Raw,
            data: vec![5; len],
        };
        assert!(apply(&mut img, 4, 4, &[raw(16)]).is_ok());
        assert_eq!(img.pixel(1, 1), [5; 4]);
        assert!(apply(&mut img, 4, 4, &[raw(15)]).is_err());
        assert!(apply(&mut img, 4, 4, &[raw(17)]).is_err());
        assert!(apply(&mut img, 4, 4, &[tile(0, 0, 2, 2, &good)]).is_ok());
        assert!(apply(&mut img, 4, 4, &[tile(3, 0, 2, 2, &good)]).is_err());
        assert!(apply(&mut img, 4, 4, &[tile(u32::MAX, 0, 2, 2, &good)]).is_err());
        assert!(apply(&mut img, 4, 4, &[tile(0, 0, 1, 2, &good)]).is_err());
        assert!(apply(&mut img, 4, 4, &[tile(0, 0, 2, 2, &good[..good.len() - 1])]).is_err());
        assert!(apply(&mut img, 4, 4, &[tile(0, 0, 0, 2, &[])]).is_err());
        assert!(apply(&mut img, 0, 4, &[]).is_err());
    }
}

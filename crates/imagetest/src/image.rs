//! RGBA8 images with rows stored top to bottom, read from and written to PAM and PNG files.
//!
//! Scenes write PAM (`P7`, `TUPLTYPE RGB_ALPHA`, MAXVAL 255) because C needs no library for
//! it; references are PNG so they are small and viewable.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// `width * height * 4` bytes, RGBA, top row first.
    pub rgba: Vec<u8>,
}

impl Image {
    /// A transparent black image.
    pub fn new(width: u32, height: u32) -> Self {
        Image {
            width,
            height,
            rgba: vec![0; width as usize * height as usize * 4],
        }
    }

    /// An image from RGBA8 bytes, rows top to bottom; None when the length does not match.
    pub fn from_rgba(width: u32, height: u32, rgba: Vec<u8>) -> Option<Self> {
        (rgba.len() == width as usize * height as usize * 4).then_some(Image {
            width,
            height,
            rgba,
        })
    }

    fn offset(&self, x: u32, y: u32) -> usize {
        (y as usize * self.width as usize + x as usize) * 4
    }

    /// The pixel at column x, row y (from the top).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let o = self.offset(x, y);
        [
            self.rgba[o],
            self.rgba[o + 1],
            self.rgba[o + 2],
            self.rgba[o + 3],
        ]
    }

    pub fn set_pixel(&mut self, x: u32, y: u32, p: [u8; 4]) {
        let o = self.offset(x, y);
        self.rgba[o..o + 4].copy_from_slice(&p);
    }

    /// Parses a PAM file with DEPTH 4 (RGB_ALPHA) or 3 (RGB, given alpha 255) and MAXVAL 255.
    pub fn parse_pam(data: &[u8]) -> Result<Image, String> {
        const END: &[u8] = b"ENDHDR\n";
        let end = data
            .windows(END.len())
            .position(|w| w == END)
            .ok_or("PAM: no ENDHDR")?;
        let header = std::str::from_utf8(&data[..end]).map_err(|_| "PAM: header is not text")?;
        let mut lines = header.lines();
        if lines.next() != Some("P7") {
            return Err("PAM: not a P7 file".into());
        }
        let (mut w, mut h, mut depth, mut maxval) = (None, None, None, None);
        for line in lines {
            let mut words = line.split_whitespace();
            let key = words.next().unwrap_or("");
            let value = words.next().and_then(|v| v.parse::<u32>().ok());
            match key {
                "WIDTH" => w = value,
                "HEIGHT" => h = value,
                "DEPTH" => depth = value,
                "MAXVAL" => maxval = value,
                _ => {}
            }
        }
        let (w, h) = (w.ok_or("PAM: no WIDTH")?, h.ok_or("PAM: no HEIGHT")?);
        let depth = depth.ok_or("PAM: no DEPTH")? as usize;
        if maxval != Some(255) || !(depth == 3 || depth == 4) {
            return Err(format!(
                "PAM: unsupported DEPTH {depth} / MAXVAL {maxval:?}"
            ));
        }
        let body = &data[end + END.len()..];
        let n = w as usize * h as usize;
        if body.len() < n * depth {
            return Err(format!(
                "PAM: {} bytes of pixels, {} expected",
                body.len(),
                n * depth
            ));
        }
        let mut rgba = Vec::with_capacity(n * 4);
        for px in body[..n * depth].chunks_exact(depth) {
            rgba.extend_from_slice(&px[..3]);
            rgba.push(if depth == 4 { px[3] } else { 255 });
        }
        Ok(Image {
            width: w,
            height: h,
            rgba,
        })
    }

    pub fn read_pam(path: &Path) -> Result<Image, String> {
        let data = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::parse_pam(&data).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Reads an 8-bit RGBA or RGB PNG.
    pub fn read_png(path: &Path) -> Result<Image, String> {
        let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        let file = File::open(path).map_err(|e| err(&e))?;
        let mut decoder = png::Decoder::new(file);
        decoder.set_transformations(png::Transformations::EXPAND);
        let mut reader = decoder.read_info().map_err(|e| err(&e))?;
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).map_err(|e| err(&e))?;
        if info.bit_depth != png::BitDepth::Eight {
            return Err(err(&"only 8-bit PNGs are supported"));
        }
        let data = &buf[..info.buffer_size()];
        let rgba = match info.color_type {
            png::ColorType::Rgba => data.to_vec(),
            png::ColorType::Rgb => data
                .chunks_exact(3)
                .flat_map(|p| [p[0], p[1], p[2], 255])
                .collect(),
            png::ColorType::Grayscale => data.iter().flat_map(|&g| [g, g, g, 255]).collect(),
            png::ColorType::GrayscaleAlpha => data
                .chunks_exact(2)
                .flat_map(|p| [p[0], p[0], p[0], p[1]])
                .collect(),
            png::ColorType::Indexed => return Err(err(&"indexed PNG not expanded")),
        };
        Ok(Image {
            width: info.width,
            height: info.height,
            rgba,
        })
    }

    pub fn write_png(&self, path: &Path) -> Result<(), String> {
        let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| err(&e))?;
        }
        let file = File::create(path).map_err(|e| err(&e))?;
        let mut encoder = png::Encoder::new(BufWriter::new(file), self.width, self.height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| err(&e))?;
        writer.write_image_data(&self.rgba).map_err(|e| err(&e))?;
        writer.finish().map_err(|e| err(&e))
    }

    /// Reads a `.pam` or `.png` file, by extension.
    pub fn read(path: &Path) -> Result<Image, String> {
        match path.extension().and_then(|e| e.to_str()) {
            Some("pam") => Self::read_pam(path),
            Some("png") => Self::read_png(path),
            _ => Err(format!("{}: not a .pam or .png file", path.display())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pam_rgba_parses_top_row_first() {
        let mut data =
            b"P7\nWIDTH 2\nHEIGHT 1\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n".to_vec();
        data.extend_from_slice(&[1, 2, 3, 4, 5, 6, 7, 8]);
        let img = Image::parse_pam(&data).unwrap();
        assert_eq!((img.width, img.height), (2, 1));
        assert_eq!(img.pixel(1, 0), [5, 6, 7, 8]);
    }

    #[test]
    fn pam_rgb_gets_opaque_alpha() {
        let mut data = b"P7\nWIDTH 1\nHEIGHT 1\nDEPTH 3\nMAXVAL 255\nENDHDR\n".to_vec();
        data.extend_from_slice(&[9, 8, 7]);
        assert_eq!(Image::parse_pam(&data).unwrap().pixel(0, 0), [9, 8, 7, 255]);
    }

    #[test]
    fn pam_errors_are_reported() {
        assert!(Image::parse_pam(b"P6\n1 1\n255\n").is_err());
        let short = b"P7\nWIDTH 2\nHEIGHT 2\nDEPTH 4\nMAXVAL 255\nENDHDR\n\x00\x00";
        assert!(Image::parse_pam(short).unwrap_err().contains("expected"));
    }

    #[test]
    fn png_round_trip() {
        let mut img = Image::new(3, 2);
        img.set_pixel(2, 1, [10, 20, 30, 40]);
        let path = std::env::temp_dir().join(format!("imagetest-rt-{}.png", std::process::id()));
        img.write_png(&path).unwrap();
        let back = Image::read(&path).unwrap();
        std::fs::remove_file(&path).ok();
        assert_eq!(back, img);
    }
}

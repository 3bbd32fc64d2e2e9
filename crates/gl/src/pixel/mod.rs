//! Pixel rectangles: pixel store, transfer and maps, DrawPixels, ReadPixels, CopyPixels,
//! Bitmap (spec 3.6-3.7, 4.3). Owner: pixel.

mod cmds;

//! glPolygonOffsetEXT (GL_EXT_polygon_offset, which softgl advertises): the offset is
//! factor * DZ + bias with `bias` in window-z units ([0,1]), where GL 1.1's glPolygonOffset
//! takes `units` of the minimum resolvable depth difference r = 1 / (2^depth_bits - 1)
//! (spec 3.5.5). So units = bias * (2^depth_bits - 1).
#![allow(non_snake_case)]

use gl::enums::GL_DEPTH_BITS;
use gl::Command;

use crate::current::with_current;

#[no_mangle]
pub extern "C" fn glPolygonOffsetEXT(factor: f32, bias: f32) {
    with_current((), |cx| {
        let bits = cx.get_int(GL_DEPTH_BITS).clamp(0, 32) as u32;
        let steps = ((1u64 << bits) - 1).max(1) as f64;
        let units = (bias as f64 * steps) as f32;
        cx.execute(Command::PolygonOffset { factor, units });
    })
}

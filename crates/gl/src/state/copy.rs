//! State copy between contexts, for glXCopyContext (GLX 1.4 section 3.3.7): "the state that
//! can be copied is exactly the state that is manipulated by glPushAttrib", copied "in the
//! same order as ... popped off of the stack when glPopAttrib is called". So the copy is the
//! attribute stack's code: the source saves a frame as glPushAttrib(mask) would, and the
//! destination applies it as glPopAttrib would; neither stack changes.
//!
//! With GL_TEXTURE_BIT the texture bindings are copied by name, and the saved parameters of
//! the source's bound textures are written into the objects of those names in the
//! destination's share group (the same objects when the contexts share; otherwise the
//! destination's objects of those names, if it has any). Texture objects themselves, display
//! lists, client state and the attribute and matrix stacks are not copied (GLX 1.4).

use crate::context::Context;

impl Context {
    /// Copies the attribute groups of `mask` (glPushAttrib bits; GL_ALL_ATTRIB_BITS: all,
    /// undefined bits are ignored) from `src` into this context, as glPushAttrib(mask) on
    /// `src` followed by glPopAttrib on `self` would.
    pub fn copy_state_from(&mut self, src: &Context, mask: u32) {
        let saved = Box::new(src.state.clone());
        let frame = src.attrib_frame(mask, saved);
        self.apply_attrib_frame(frame);
        self.render_state_dirty = true;
        self.vertex.setup_dirty = true;
    }
}

#[cfg(test)]
mod tests {
    use crate::command::Command as C;
    use crate::context::Context;
    use crate::enums::*;
    use crate::types::{Params, Reply};

    fn floats(c: &mut Context, pname: u32) -> Vec<f32> {
        match c.execute(C::GetFloatv { pname }) {
            Reply::Floats(v) => v,
            r => panic!("{r:?}"),
        }
    }

    fn int(c: &mut Context, pname: u32) -> i32 {
        floats(c, pname)[0] as i32
    }

    fn enabled(c: &mut Context, cap: u32) -> bool {
        c.execute(C::IsEnabled { cap }) == Reply::Bool(true)
    }

    /// A source context with non-default state in several groups.
    fn source() -> Context {
        let mut a = Context::new();
        a.execute(C::ClearColor {
            c: [0.25, 0.5, 0.75, 1.0],
        });
        a.execute(C::Enable { cap: GL_BLEND });
        a.execute(C::LineWidth { width: 3.0 });
        a.execute(C::Enable { cap: GL_DEPTH_TEST });
        a.execute(C::ListBase { base: 7 });
        a.execute(C::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: 1.0,
        });
        a.execute(C::PushAttrib {
            mask: GL_ALL_ATTRIB_BITS,
        });
        a
    }

    #[test]
    fn copies_the_groups_of_the_mask_only() {
        let a = source();
        let mut b = Context::new();
        b.execute(C::PushAttrib { mask: GL_LINE_BIT });
        b.copy_state_from(&a, GL_COLOR_BUFFER_BIT);
        assert_eq!(
            floats(&mut b, GL_COLOR_CLEAR_VALUE),
            vec![0.25, 0.5, 0.75, 1.0]
        );
        assert!(
            enabled(&mut b, GL_BLEND),
            "BLEND is in the colour-buffer group"
        );
        assert_eq!(
            floats(&mut b, GL_LINE_WIDTH),
            vec![1.0],
            "line group untouched"
        );
        assert!(!enabled(&mut b, GL_DEPTH_TEST), "depth group untouched");
        assert_eq!(int(&mut b, GL_LIST_BASE), 0);
        b.copy_state_from(&a, GL_LINE_BIT | GL_DEPTH_BUFFER_BIT);
        assert_eq!(floats(&mut b, GL_LINE_WIDTH), vec![3.0]);
        assert!(enabled(&mut b, GL_DEPTH_TEST));
        // Neither attribute stack changes.
        assert_eq!(int(&mut b, GL_ATTRIB_STACK_DEPTH), 1);
        let mut a = a;
        assert_eq!(int(&mut a, GL_ATTRIB_STACK_DEPTH), 1);
        assert_eq!(b.error.take(), None);
    }

    #[test]
    fn all_attrib_bits_copy_server_state_but_not_client_state() {
        let a = source();
        let mut b = Context::new();
        b.copy_state_from(&a, GL_ALL_ATTRIB_BITS);
        assert_eq!(floats(&mut b, GL_LINE_WIDTH), vec![3.0]);
        assert_eq!(int(&mut b, GL_LIST_BASE), 7);
        assert!(enabled(&mut b, GL_BLEND) && enabled(&mut b, GL_DEPTH_TEST));
        assert_eq!(
            int(&mut b, GL_UNPACK_ALIGNMENT),
            4,
            "client state is not copied"
        );
        assert_eq!(int(&mut b, GL_ATTRIB_STACK_DEPTH), 0);
    }

    #[test]
    fn texture_bit_copies_bindings_and_bound_object_parameters() {
        let mut a = Context::new();
        let mut b = Context::with_share_group(a.share_group());
        a.execute(C::BindTexture {
            target: GL_TEXTURE_2D,
            texture: 3,
        });
        a.execute(C::TexParameter {
            target: GL_TEXTURE_2D,
            pname: GL_TEXTURE_MIN_FILTER,
            params: Params::I([GL_NEAREST as i32, 0, 0, 0]),
        });
        b.copy_state_from(&a, GL_TEXTURE_BIT);
        assert_eq!(int(&mut b, GL_TEXTURE_BINDING_2D), 3);
        let min = b.execute(C::GetTexParameter {
            target: GL_TEXTURE_2D,
            pname: GL_TEXTURE_MIN_FILTER,
        });
        assert_eq!(min, Reply::Floats(vec![GL_NEAREST as f32]));
        assert_eq!(b.error.take(), None);
    }
}

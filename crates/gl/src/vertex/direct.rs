//! Direct entry points for the per-vertex commands (glVertex, glColor, glNormal, glTexCoord,
//! glMultiTexCoord; spec 2.6-2.7), the hot path of immediate mode.
//!
//! Why: immediate mode makes one GL call per attribute, so building a `Command`, matching it
//! in `Context::execute` and returning a `Reply` costs as much as the vertex itself. These
//! methods have exactly the effect of `execute(Command::...)`: when a display list is being
//! compiled they go through `execute` (which records the command); otherwise they set the
//! current value or append the vertex directly. These commands are allowed between glBegin and
//! glEnd and leave the render state alone, so `execute_now`'s checks never apply to them.

use crate::command::Command;
use crate::context::Context;

impl Context {
    /// A per-vertex command while a list is compiled: through `execute`, out of line so
    /// that the direct paths stay small.
    #[cold]
    #[inline(never)]
    fn compile_attrib(&mut self, cmd: Command) {
        self.execute(cmd);
    }

    /// glVertex: as `execute(Command::Vertex { v })`.
    #[inline]
    pub fn vertex(&mut self, v: [f32; 4]) {
        if self.lists.is_compiling() {
            self.compile_attrib(Command::Vertex { v });
        } else {
            self.cmd_vertex(v);
        }
    }

    /// glColor: as `execute(Command::Color { c })`.
    #[inline]
    pub fn color(&mut self, c: [f32; 4]) {
        if self.lists.is_compiling() {
            self.compile_attrib(Command::Color { c });
        } else {
            self.cmd_color(c);
        }
    }

    /// glNormal: as `execute(Command::Normal { n })`.
    #[inline]
    pub fn normal(&mut self, n: [f32; 3]) {
        if self.lists.is_compiling() {
            self.compile_attrib(Command::Normal { n });
        } else {
            self.cmd_normal(n);
        }
    }

    /// glTexCoord (texture unit `unit`): as `execute(Command::TexCoord { unit, t })`.
    #[inline]
    pub fn tex_coord(&mut self, unit: u32, t: [f32; 4]) {
        if self.lists.is_compiling() {
            self.compile_attrib(Command::TexCoord { unit, t });
        } else {
            self.cmd_tex_coord(unit, t);
        }
    }

    /// glMultiTexCoord: as `execute(Command::MultiTexCoord { target, t })`.
    #[inline]
    pub fn multi_tex_coord(&mut self, target: u32, t: [f32; 4]) {
        if self.lists.is_compiling() {
            self.compile_attrib(Command::MultiTexCoord { target, t });
        } else {
            self.cmd_multi_tex_coord(target, t);
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::command::Command;
    use crate::context::Context;
    use crate::enums::*;

    /// The direct methods set the same current values as the commands, and are recorded
    /// (not executed) while a list is compiled.
    #[test]
    fn direct_attributes_match_commands_and_compile() {
        let mut cx = Context::new();
        cx.color([0.25, 0.5, 0.75, 1.0]);
        cx.normal([0.0, 1.0, 0.0]);
        cx.tex_coord(0, [1.0, 2.0, 3.0, 4.0]);
        cx.multi_tex_coord(GL_TEXTURE1, [5.0, 6.0, 7.0, 8.0]);
        assert_eq!(cx.state.current.color, [0.25, 0.5, 0.75, 1.0]);
        assert_eq!(cx.state.current.normal, [0.0, 1.0, 0.0]);
        assert_eq!(cx.state.current.tex_coords[0], [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(cx.state.current.tex_coords[1], [5.0, 6.0, 7.0, 8.0]);
        cx.multi_tex_coord(0x1234, [0.0; 4]);
        assert_eq!(
            cx.execute(Command::GetError).as_int() as u32,
            GL_INVALID_ENUM
        );

        cx.execute(Command::NewList {
            list: 1,
            mode: GL_COMPILE,
        });
        cx.color([1.0, 0.0, 0.0, 1.0]);
        cx.normal([1.0, 0.0, 0.0]);
        cx.vertex([1.0, 2.0, 3.0, 1.0]);
        cx.execute(Command::EndList);
        assert_eq!(cx.state.current.color, [0.25, 0.5, 0.75, 1.0]);
        assert_eq!(cx.state.current.normal, [0.0, 1.0, 0.0]);
        cx.execute(Command::CallList { list: 1 });
        assert_eq!(cx.state.current.color, [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(cx.state.current.normal, [1.0, 0.0, 0.0]);
    }
}

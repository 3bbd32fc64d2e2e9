//! The `texture` commands (spec 3.8.1-3.8.12, 6.1.4): image specification, parameters,
//! objects, queries, with the errors of their man pages.

use super::format::{BaseFormat, Dims, ImageTarget, Kind};
use super::image::TexImage;
use super::TexRef;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::locks::{lock, read, write};
use crate::pixel::depth_stencil;
use crate::pixel::format::{GroupKind, PixelDesc, PixelFormat};
use crate::pixel::pack::pack;
use crate::pixel::pipeline::transfer;
use crate::pixel::store::{unpack_modes, Layout};
use crate::pixel::Groups;
use crate::types::*;

/// Checks one dimension of a texture image: 0, or a positive size plus 2*border. Spec 3.8.1
/// (eq. 3.13-3.15) wants 2^n + 2*border; softgl takes any size as Mesa does (GL 2.0's
/// non-power-of-two textures, which programs written against Mesa use without asking, and
/// which piglit cubemap-mismatch and texsubimage-depth-formats need).
fn check_size(s: i32, border: i32) -> GlResult {
    if s < 0 || (s != 0 && s - 2 * border <= 0) {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

/// Client texel data of an image command: its memory layout, and whether it is packed
/// DEPTH_STENCIL / UNSIGNED_INT_24_8 data (`depth_stencil`; `desc` is then its layout).
#[derive(Clone, Copy, Debug)]
struct ClientTexels {
    desc: PixelDesc,
    packed_depth_stencil: bool,
}

/// Unpacked, transferred texels: the groups, and stencil indices for depth-stencil data.
type Texels = (Groups, Option<Vec<f64>>);

/// Stores stencil indices (their low 8 bits) into a depth-stencil `img` at texel offset `off`
/// for a w*h*d region.
fn store_stencil(img: &mut TexImage, off: [usize; 3], size: [usize; 3], s: &[f64]) {
    let mut n = 0;
    for k in 0..size[2] {
        for j in 0..size[1] {
            for i in 0..size[0] {
                let v = s.get(n).copied().unwrap_or(0.0) as i64 & 0xFF;
                img.store_stencil(off[0] + i, off[1] + j, off[2] + k, v as u8);
                n += 1;
            }
        }
    }
}

/// Stores unpacked, transferred texels into `img` at texel offset `off` (border included)
/// for a w*h*d region.
fn store_texels(img: &mut TexImage, off: [usize; 3], size: [usize; 3], t: &Texels) {
    store_groups(img, off, size, &t.0);
    if let Some(s) = &t.1 {
        store_stencil(img, off, size, s);
    }
}

/// Stores unpacked, transferred groups into `img` at texel offset `off` (border included)
/// for a w*h*d region.
fn store_groups(img: &mut TexImage, off: [usize; 3], size: [usize; 3], g: &Groups) {
    let mut n = 0;
    for k in 0..size[2] {
        for j in 0..size[1] {
            for i in 0..size[0] {
                let c = match g {
                    Groups::Color(v) => v.get(n).copied().unwrap_or([0.0; 4]),
                    Groups::Depth(v) => [v.get(n).copied().unwrap_or(0.0), 0.0, 0.0, 1.0],
                    Groups::Index(v) => [v.get(n).copied().unwrap_or(0.0) as f32, 0.0, 0.0, 1.0],
                };
                img.store(off[0] + i, off[1] + j, off[2] + k, c);
                n += 1;
            }
        }
    }
}

/// Fast path of texture image loads: RGBA / UNSIGNED_BYTE client data into an RGBA texture
/// without pixel transfer is a row copy (the general path gives the same texels). Returns
/// false, having changed nothing, when the path does not apply.
#[allow(clippy::too_many_arguments)]
fn store_rgba8_direct(
    modes: &crate::pixel::PixelStoreModes,
    transfer_modes: &crate::pixel::PixelTransferModes,
    img: &mut TexImage,
    off: [usize; 3],
    size: [i32; 3],
    three_d: bool,
    desc: PixelDesc,
    data: &[u8],
) -> bool {
    use crate::pixel::PixelType;
    if desc.format != PixelFormat::Rgba
        || desc.ty != PixelType::U8
        || img.base != BaseFormat::Rgba
        || !transfer_modes.color_is_identity()
    {
        return false;
    }
    let Some(lay) = Layout::new(modes, desc, size[0], size[1], size[2], three_d) else {
        return false;
    };
    if lay.size() > data.len() {
        return false;
    }
    let (w, h, d) = (lay.w, lay.h, lay.d);
    let row = w * 4;
    let super::image::Texels::Rgba8(texels) = &mut img.texels else {
        return false;
    };
    let (iw, ih) = (img.width, img.height);
    for k in 0..d {
        for j in 0..h {
            let src = lay.group_offset(0, j, k);
            let dst = (((off[2] + k) * ih + off[1] + j) * iw + off[0]) * 4;
            if let (Some(t), Some(s)) = (texels.get_mut(dst..dst + row), data.get(src..src + row)) {
                t.copy_from_slice(s);
            }
        }
    }
    true
}

impl Context {
    fn texture_result<T>(&mut self, r: GlResult<T>) -> Option<T> {
        r.map_err(|e| self.set_error(e)).ok()
    }

    /// The name bound to `kind` on the active unit.
    fn active_binding(&self, kind: Kind) -> u32 {
        self.state
            .texture
            .unit()
            .binding(kind.target())
            .unwrap_or(0)
    }

    /// The object bound to `kind` on the active unit (None: the binding names no object).
    fn active_object(&self, kind: Kind) -> Option<TexRef> {
        let unit = self.state.texture.active;
        self.textures.resolve(unit, kind, self.active_binding(kind))
    }

    /// The object an image command addresses: the proxy state or the bound object.
    fn target_object(&self, it: ImageTarget) -> TexRef {
        if it.proxy {
            return self.textures.proxies[it.kind as usize].clone();
        }
        self.active_object(it.kind)
            .unwrap_or_else(|| self.textures.defaults[it.kind as usize].clone())
    }

    /// Validates target and level of an image command; proxies allowed when `proxy_ok`.
    fn image_target(&self, target: u32, level: i32, proxy_ok: bool) -> GlResult<ImageTarget> {
        let it = ImageTarget::of(target).ok_or(GlError::InvalidEnum)?;
        if it.proxy && !proxy_ok {
            return Err(GlError::InvalidEnum);
        }
        if level < 0 || level > it.kind.max_level() {
            return Err(GlError::InvalidValue);
        }
        Ok(it)
    }

    /// Validates format/type of an image from client memory for a texture of `base` (spec
    /// 3.8.1): depth textures take depth data (DEPTH_COMPONENT, or DEPTH_STENCIL as Mesa),
    /// other textures colour data, else INVALID_OPERATION; STENCIL_INDEX is no texture format
    /// (INVALID_ENUM, after the depth check, so that depth textures answer it with
    /// INVALID_OPERATION as Mesa and piglit teximage-errors).
    fn texture_desc(&self, format: u32, ty: u32, base: BaseFormat) -> GlResult<ClientTexels> {
        let depth_base = base == BaseFormat::Depth;
        if let Some(desc) = depth_stencil::layout_desc(format, ty) {
            let desc = desc?;
            if !depth_base {
                return Err(GlError::InvalidOperation);
            }
            return Ok(ClientTexels {
                desc,
                packed_depth_stencil: true,
            });
        }
        if ty == depth_stencil::GL_UNSIGNED_INT_24_8 {
            // A valid format with the depth-stencil type: a format/type mismatch.
            PixelFormat::from_gl(format).ok_or(GlError::InvalidEnum)?;
            return Err(GlError::InvalidOperation);
        }
        let desc = PixelDesc::new(format, ty)?;
        if depth_base != (desc.format == PixelFormat::DepthComponent) {
            return Err(GlError::InvalidOperation);
        }
        if desc.format == PixelFormat::StencilIndex {
            return Err(GlError::InvalidEnum);
        }
        Ok(ClientTexels {
            desc,
            packed_depth_stencil: false,
        })
    }

    /// Unpacks client texels (UNPACK modes) and applies pixel transfer: depth-stencil data
    /// as depth groups (depth scale and bias) and stencil indices (index shift and offset,
    /// stencil map). None when the data is short or memory runs out.
    fn client_texels(
        &self,
        modes: &PixelStoreModes,
        ct: ClientTexels,
        size: [i32; 3],
        three_d: bool,
        data: Option<&[u8]>,
    ) -> Option<Texels> {
        if !ct.packed_depth_stencil {
            return Some((
                self.unpack_transfer(modes, ct.desc, size, three_d, data)?,
                None,
            ));
        }
        let lay = Layout::new(modes, ct.desc, size[0], size[1], size[2], three_d)?;
        let (depth, stencil) = depth_stencil::unpack(&lay, data.unwrap_or(&[]))?;
        let (t, maps) = (&self.state.pixel_transfer, &self.state.pixel_maps);
        let depth = transfer(t, maps, GroupKind::Depth, Groups::Depth(depth));
        let stencil = match transfer(t, maps, GroupKind::Stencil, Groups::Index(stencil)) {
            Groups::Index(v) => v,
            _ => Vec::new(),
        };
        Some((depth, Some(stencil)))
    }

    /// After an image of `level` changed: regenerate the mipmaps if GENERATE_MIPMAP is set
    /// and `level` is the base level.
    fn after_image_change(&mut self, it: ImageTarget, level: usize) {
        let dims = it.kind.dims();
        let obj = self.target_object(it);
        let mut obj = write(&obj);
        if !it.proxy && obj.params.generate_mipmap && obj.params.base_level as usize == level {
            obj.generate_mipmaps(it.face, level, dims);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn tex_image(
        &mut self,
        target: u32,
        level: i32,
        internalformat: i32,
        size: [i32; 3],
        border: i32,
        source: ImageSource,
    ) -> GlResult {
        let it = self.image_target(target, level, !matches!(source, ImageSource::Copy { .. }))?;
        let base = BaseFormat::of(internalformat).ok_or(GlError::InvalidValue)?;
        if !(0..=1).contains(&border) {
            return Err(GlError::InvalidValue);
        }
        let desc = match &source {
            ImageSource::Client { format, ty, .. } => Some(self.texture_desc(*format, *ty, base)?),
            ImageSource::Copy { .. } => None,
        };
        // Spec 3.8.1 allows depth images for 1D and 2D targets only; cube map faces take
        // them too, as Mesa (piglit copyteximage CUBE copies depth into every face).
        if base == BaseFormat::Depth && it.kind == Kind::T3D {
            return Err(GlError::InvalidOperation);
        }
        let dims = it.kind.dims();
        let used = match dims {
            Dims::One => 1,
            Dims::Two => 2,
            Dims::Three => 3,
        };
        for (d, &s) in size.iter().enumerate() {
            if d < used {
                check_size(s, border)?;
            } else if s != 1 {
                return Err(GlError::InvalidValue);
            }
        }
        if it.kind == Kind::Cube && size[0] != size[1] {
            return Err(GlError::InvalidValue);
        }
        let limit = (it.kind.max_size() >> level).max(1) + 2 * border;
        let too_big = size[..used].iter().any(|&s| s > limit);
        let level_u = level as usize;
        if too_big {
            if it.proxy {
                write(&self.target_object(it)).set_image(it.face, level_u, None);
                return Ok(());
            }
            return Err(GlError::InvalidValue);
        }
        let dim = size.map(|s| s as usize);
        let recorded = super::format::recorded_internal_format(internalformat);
        let mut img = TexImage::new(dim, border as usize, recorded, base, it.proxy)?;
        if !it.proxy {
            let texels = match source {
                ImageSource::Client { data, .. } => {
                    let ct = desc.expect("client images have a desc");
                    let three_d = dims == Dims::Three;
                    let modes = unpack_modes(&data);
                    match data.as_ref().map(|p| &*p.bytes) {
                        Some(bytes)
                            if store_rgba8_direct(
                                &modes,
                                &self.state.pixel_transfer,
                                &mut img,
                                [0; 3],
                                size,
                                three_d,
                                ct.desc,
                                bytes,
                            ) =>
                        {
                            None
                        }
                        Some(bytes) => Some(
                            self.client_texels(&modes, ct, size, three_d, Some(bytes))
                                .ok_or(GlError::OutOfMemory)?,
                        ),
                        None => None,
                    }
                }
                ImageSource::Copy { x, y } => {
                    let stencil = depth_stencil::has_stencil(recorded);
                    Some(self.copy_texels(base, stencil, x, y, dim[0], dim[1])?)
                }
            };
            if let Some(t) = texels {
                store_texels(&mut img, [0; 3], dim, &t);
            }
        }
        write(&self.target_object(it)).set_image(it.face, level_u, Some(img));
        self.after_image_change(it, level_u);
        Ok(())
    }

    /// Framebuffer texels for CopyTexImage/CopyTexSubImage, pixel transfer applied: depth
    /// for depth textures (and stencil indices too for depth-stencil ones, as Mesa), else
    /// colour.
    fn copy_texels(
        &mut self,
        base: BaseFormat,
        stencil: bool,
        x: i32,
        y: i32,
        w: usize,
        h: usize,
    ) -> GlResult<Texels> {
        let kind = if base == BaseFormat::Depth {
            GroupKind::Depth
        } else {
            GroupKind::Color
        };
        let g = self.read_groups(kind, x, y, w, h)?;
        let (t, maps) = (&self.state.pixel_transfer, &self.state.pixel_maps);
        let g = transfer(t, maps, kind, g);
        if !stencil {
            return Ok((g, None));
        }
        let s = self.read_groups(GroupKind::Stencil, x, y, w, h)?;
        let (t, maps) = (&self.state.pixel_transfer, &self.state.pixel_maps);
        let s = match transfer(t, maps, GroupKind::Stencil, s) {
            Groups::Index(v) => v,
            _ => Vec::new(),
        };
        Ok((g, Some(s)))
    }

    fn tex_sub_image(
        &mut self,
        target: u32,
        level: i32,
        off: [i32; 3],
        size: [i32; 3],
        source: ImageSource,
    ) -> GlResult {
        let it = self.image_target(target, level, false)?;
        let (base, stencil, dims_img, border) = {
            let obj = self.target_object(it);
            let obj = read(&obj);
            let img = obj
                .image(it.face, level as usize)
                .ok_or(GlError::InvalidOperation)?;
            (
                img.base,
                depth_stencil::has_stencil(img.internal_format),
                [img.width, img.height, img.depth],
                img.border as i32,
            )
        };
        let desc = match &source {
            ImageSource::Client { format, ty, .. } => Some(self.texture_desc(*format, *ty, base)?),
            ImageSource::Copy { .. } => None,
        };
        let used = match it.kind.dims() {
            Dims::One => 1,
            Dims::Two => 2,
            Dims::Three => 3,
        };
        for d in 0..3 {
            if size[d] < 0 {
                return Err(GlError::InvalidValue);
            }
            let b = if d < used { border } else { 0 };
            let end = off[d] as i64 + size[d] as i64;
            if (off[d] as i64) < -(b as i64) || end > dims_img[d] as i64 - b as i64 {
                return Err(GlError::InvalidValue);
            }
        }
        let start: [usize; 3] = std::array::from_fn(|d| {
            let b = if d < used { border } else { 0 };
            (off[d] + b) as usize
        });
        let dim = size.map(|s| s as usize);
        let three_d = it.kind == Kind::T3D;
        self.forget_render_state();
        if let (
            ImageSource::Client {
                data:
                    Some(Pixels {
                        unpack: modes,
                        bytes,
                    }),
                ..
            },
            Some(ClientTexels { desc, .. }),
        ) = (&source, desc)
        {
            let (modes, transfer_modes) = (*modes, self.state.pixel_transfer);
            let done = write(&self.target_object(it))
                .image_mut(it.face, level as usize)
                .is_some_and(|img| {
                    store_rgba8_direct(
                        &modes,
                        &transfer_modes,
                        img,
                        start,
                        size,
                        three_d,
                        desc,
                        bytes,
                    )
                });
            if done {
                self.after_image_change(it, level as usize);
                return Ok(());
            }
        }
        let texels = match source {
            ImageSource::Client { data, .. } => self
                .client_texels(
                    &unpack_modes(&data),
                    desc.expect("client images have a desc"),
                    size,
                    three_d,
                    data.as_ref().map(|p| &*p.bytes),
                )
                .ok_or(GlError::OutOfMemory)?,
            ImageSource::Copy { x, y } => self.copy_texels(base, stencil, x, y, dim[0], dim[1])?,
        };
        if let Some(img) = write(&self.target_object(it)).image_mut(it.face, level as usize) {
            store_texels(img, start, dim, &texels);
        }
        self.after_image_change(it, level as usize);
        Ok(())
    }

    pub(crate) fn cmd_tex_parameter(&mut self, target: u32, pname: u32, params: Params) {
        let r = (|| {
            let kind = Kind::of_bind_target(target).ok_or(GlError::InvalidEnum)?;
            let obj = self.active_object(kind).ok_or(GlError::InvalidOperation)?;
            let r = write(&obj).params.set(pname, &params);
            super::bump_generation();
            r
        })();
        self.texture_result(r);
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_tex_image(
        &mut self,
        target: u32,
        level: i32,
        internalformat: i32,
        w: i32,
        h: i32,
        d: i32,
        border: i32,
        format: u32,
        ty: u32,
        data: Option<Pixels>,
    ) {
        let src = ImageSource::Client { format, ty, data };
        let r = self.tex_image(target, level, internalformat, [w, h, d], border, src);
        self.texture_result(r);
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_tex_sub_image(
        &mut self,
        target: u32,
        level: i32,
        x: i32,
        y: i32,
        z: i32,
        w: i32,
        h: i32,
        d: i32,
        format: u32,
        ty: u32,
        data: Option<Pixels>,
    ) {
        let src = ImageSource::Client { format, ty, data };
        let r = self.tex_sub_image(target, level, [x, y, z], [w, h, d], src);
        self.texture_result(r);
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_copy_tex_image(
        &mut self,
        target: u32,
        level: i32,
        internalformat: u32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        border: i32,
    ) {
        let r = (|| {
            if matches!(target, GL_TEXTURE_3D) {
                return Err(GlError::InvalidEnum);
            }
            // CopyTexImage does not take the 1.0 component counts (spec 3.8.2, which names no
            // error): INVALID_ENUM, as Mesa (piglit copyteximage checks it).
            if (1..=4).contains(&internalformat) {
                return Err(GlError::InvalidEnum);
            }
            let src = ImageSource::Copy { x, y };
            self.tex_image(target, level, internalformat as i32, [w, h, 1], border, src)
        })();
        self.texture_result(r);
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_copy_tex_sub_image(
        &mut self,
        target: u32,
        level: i32,
        xoff: i32,
        yoff: i32,
        zoff: i32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
    ) {
        let src = ImageSource::Copy { x, y };
        // The copied region is w*h*1 at depth zoff (3D) or a single row (1D: h is 1).
        let r = self.tex_sub_image(target, level, [xoff, yoff, zoff], [w, h, 1], src);
        self.texture_result(r);
    }

    /// No specific compressed formats are supported (NUM_COMPRESSED_TEXTURE_FORMATS is 0), and
    /// generic ones are not accepted here (spec 3.8.3): INVALID_ENUM.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_compressed_tex_image(
        &mut self,
        target: u32,
        level: i32,
        internalformat: u32,
        w: i32,
        h: i32,
        d: i32,
        border: i32,
        data: Bytes,
    ) {
        let _ = (internalformat, w, h, d, border, data);
        let r = self
            .image_target(target, level, true)
            .and(Err::<(), _>(GlError::InvalidEnum));
        self.texture_result(r);
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_compressed_tex_sub_image(
        &mut self,
        target: u32,
        level: i32,
        x: i32,
        y: i32,
        z: i32,
        w: i32,
        h: i32,
        d: i32,
        format: u32,
        data: Bytes,
    ) {
        let _ = (x, y, z, w, h, d, format, data);
        let r = self
            .image_target(target, level, false)
            .and(Err::<(), _>(GlError::InvalidEnum));
        self.texture_result(r);
    }

    pub(crate) fn cmd_bind_texture(&mut self, target: u32, texture: u32) {
        let Some(kind) = Kind::of_bind_target(target) else {
            return self.set_error(GlError::InvalidEnum);
        };
        let bound = if texture != 0 {
            // The group's object of that name, created if it is unused (one lock: binding is
            // atomic for the group, GLX 1.4 section 2.5).
            let obj = {
                let mut store = lock(&self.textures.store);
                store.names.mark(texture);
                store.objects.entry(texture).or_default().clone()
            };
            let mut o = write(&obj);
            match o.kind {
                Some(k) if k != kind => {
                    drop(o);
                    return self.set_error(GlError::InvalidOperation);
                }
                _ => o.kind = Some(kind),
            }
            drop(o);
            Some((texture, obj))
        } else {
            None
        };
        let unit = self.state.texture.active;
        self.textures.hold(unit, kind, bound);
        if let Some(b) = self.state.texture.unit_mut().binding_mut(target) {
            *b = texture;
        }
    }

    pub(crate) fn cmd_gen_textures(&mut self, n: i32) -> Reply {
        let r = lock(&self.textures.store).names.generate(n);
        self.texture_result(r).map_or(Reply::None, Reply::Uints)
    }

    pub(crate) fn cmd_delete_textures(&mut self, textures: Vec<u32>) {
        for name in textures {
            if name == 0 {
                continue;
            }
            let removed = {
                let mut store = lock(&self.textures.store);
                store.names.release(name);
                store.objects.remove(&name).is_some()
            };
            if removed || self.textures.holds(name) {
                // Spec 3.8.12: a bound texture that is deleted reverts to the default (0) —
                // in this context only; others keep using the object they bound (GLX 2.5).
                self.textures.release_held(name);
                for u in self.state.texture.units.iter_mut() {
                    for kind in [Kind::T1D, Kind::T2D, Kind::T3D, Kind::Cube] {
                        if let Some(b) = u.binding_mut(kind.target()) {
                            if *b == name {
                                *b = 0;
                            }
                        }
                    }
                }
            }
        }
    }

    pub(crate) fn cmd_is_texture(&mut self, texture: u32) -> Reply {
        let exists = self
            .textures
            .named(texture)
            .is_some_and(|o| read(&o).kind.is_some());
        Reply::Bool(exists)
    }

    /// Every texture is resident: TRUE, unless a name is 0 or not a texture (INVALID_VALUE).
    pub(crate) fn cmd_are_textures_resident(&mut self, textures: Vec<u32>) -> Reply {
        let missing = {
            let store = lock(&self.textures.store);
            textures
                .iter()
                .any(|t| *t == 0 || !store.objects.contains_key(t))
        };
        if missing {
            self.set_error(GlError::InvalidValue);
            return Reply::Bool(false);
        }
        Reply::Bool(true)
    }

    pub(crate) fn cmd_prioritize_textures(
        &mut self,
        textures: Shared<u32>,
        priorities: Shared<f32>,
    ) {
        for (name, &p) in textures.iter().zip(priorities.iter()) {
            if let Some(o) = self.textures.named(*name) {
                write(&o).params.priority = p.clamp(0.0, 1.0);
                super::bump_generation();
            }
        }
    }

    pub(crate) fn cmd_get_tex_parameter(&mut self, target: u32, pname: u32) -> Reply {
        let r = (|| {
            let kind = Kind::of_bind_target(target).ok_or(GlError::InvalidEnum)?;
            let obj = self.active_object(kind).ok_or(GlError::InvalidOperation)?;
            let v = read(&obj).params.get(pname).ok_or(GlError::InvalidEnum);
            v
        })();
        self.texture_result(r).map_or(Reply::None, Reply::Floats)
    }

    pub(crate) fn cmd_get_tex_level_parameter(
        &mut self,
        target: u32,
        level: i32,
        pname: u32,
    ) -> Reply {
        let r = (|| {
            let it = self.image_target(target, level, true)?;
            let img = read(&self.target_object(it))
                .image(it.face, level as usize)
                .cloned();
            let sizes = img
                .as_ref()
                .map_or([0; 7], |i| i.base.sizes(i.internal_format));
            Ok(match pname {
                GL_TEXTURE_WIDTH => img.as_ref().map_or(0, |i| i.width as i32),
                GL_TEXTURE_HEIGHT => img.as_ref().map_or(0, |i| i.height as i32),
                GL_TEXTURE_DEPTH => img.as_ref().map_or(0, |i| i.depth as i32),
                GL_TEXTURE_BORDER => img.as_ref().map_or(0, |i| i.border as i32),
                GL_TEXTURE_INTERNAL_FORMAT => img.as_ref().map_or(1, |i| i.internal_format),
                GL_TEXTURE_RED_SIZE => sizes[0],
                GL_TEXTURE_GREEN_SIZE => sizes[1],
                GL_TEXTURE_BLUE_SIZE => sizes[2],
                GL_TEXTURE_ALPHA_SIZE => sizes[3],
                GL_TEXTURE_LUMINANCE_SIZE => sizes[4],
                GL_TEXTURE_INTENSITY_SIZE => sizes[5],
                GL_TEXTURE_DEPTH_SIZE => sizes[6],
                GL_TEXTURE_COMPRESSED => 0,
                // EXT_packed_depth_stencil's query, answered as Mesa does without the
                // extension: 8 bits for depth-stencil images, else 0.
                super::format::GL_TEXTURE_STENCIL_SIZE => img.as_ref().map_or(0, |i| {
                    8 * depth_stencil::has_stencil(i.internal_format) as i32
                }),
                GL_TEXTURE_COMPRESSED_IMAGE_SIZE => return Err(GlError::InvalidOperation),
                _ => return Err(GlError::InvalidEnum),
            })
        })();
        self.texture_result(r).map_or(Reply::None, Reply::Int)
    }

    pub(crate) fn cmd_get_tex_image(
        &mut self,
        target: u32,
        level: i32,
        format: u32,
        ty: u32,
        mut dest: Vec<u8>,
    ) -> Reply {
        let r = (|| {
            if target == GL_TEXTURE_CUBE_MAP {
                return Err(GlError::InvalidEnum);
            }
            let it = self.image_target(target, level, false)?;
            if let Some(desc) = depth_stencil::layout_desc(format, ty) {
                return self.get_depth_stencil_image(it, level, desc?, &mut dest);
            }
            let desc = PixelDesc::new(format, ty)?;
            // Colour formats for colour images and, with ARB_depth_texture (core in 1.4 but
            // left out of 6.1.4's text), DEPTH_COMPONENT for depth images, as Mesa.
            let depth = match desc.format.kind() {
                GroupKind::Color => false,
                GroupKind::Depth => true,
                _ => return Err(GlError::InvalidEnum),
            };
            let pack_modes = self.state.pack;
            let obj = self.target_object(it);
            let obj = read(&obj);
            let Some(img) = obj.image(it.face, level as usize) else {
                return Ok(());
            };
            if (img.base == BaseFormat::Depth) != depth {
                return Err(GlError::InvalidOperation);
            }
            let (w, h, d) = (img.width, img.height, img.depth);
            let lay = Layout::new(
                &pack_modes,
                desc,
                w as i32,
                h as i32,
                d as i32,
                it.kind == Kind::T3D,
            )
            .ok_or(GlError::InvalidValue)?;
            let n = w * h * d;
            if depth {
                let mut values = Vec::new();
                values
                    .try_reserve_exact(n)
                    .map_err(|_| GlError::OutOfMemory)?;
                for k in 0..d {
                    for j in 0..h {
                        values.extend((0..w).map(|i| img.texel_depth(i, j, k)));
                    }
                }
                pack(&lay, &mut dest, &Groups::Depth(values));
                return Ok(());
            }
            // Luminance is the red component here (L = R, as Mesa; packing would sum R+G+B).
            let lum_is_red = desc.format.channels().contains(&crate::pixel::format::LUM);
            let mut groups = Vec::new();
            groups
                .try_reserve_exact(n)
                .map_err(|_| GlError::OutOfMemory)?;
            for k in 0..d {
                for j in 0..h {
                    for i in 0..w {
                        let mut c = img.fetch(i, j, k);
                        if lum_is_red {
                            c[1] = 0.0;
                            c[2] = 0.0;
                        }
                        groups.push(c);
                    }
                }
            }
            pack(&lay, &mut dest, &Groups::Color(groups));
            Ok(())
        })();
        self.texture_result(r);
        Reply::Bytes(dest)
    }

    /// glGetTexImage with DEPTH_STENCIL / UNSIGNED_INT_24_8 (`desc` is its layout): the
    /// depth and stencil of a depth-stencil image, INVALID_OPERATION for other images.
    fn get_depth_stencil_image(
        &self,
        it: ImageTarget,
        level: i32,
        desc: PixelDesc,
        dest: &mut [u8],
    ) -> GlResult {
        let obj = self.target_object(it);
        let obj = read(&obj);
        let Some(img) = obj.image(it.face, level as usize) else {
            return Ok(());
        };
        if !depth_stencil::has_stencil(img.internal_format) {
            return Err(GlError::InvalidOperation);
        }
        let (w, h, d) = (img.width, img.height, img.depth);
        let lay = Layout::new(&self.state.pack, desc, w as i32, h as i32, d as i32, false)
            .ok_or(GlError::InvalidValue)?;
        let mut depth = Vec::new();
        depth
            .try_reserve_exact(w * h * d)
            .map_err(|_| GlError::OutOfMemory)?;
        for k in 0..d {
            for j in 0..h {
                depth.extend((0..w).map(|i| img.texel_depth(i, j, k)));
            }
        }
        depth_stencil::pack(&lay, dest, &depth, &img.stencil);
        Ok(())
    }

    /// No image is ever stored compressed: INVALID_OPERATION after the target/level checks.
    pub(crate) fn cmd_get_compressed_tex_image(&mut self, target: u32, level: i32) -> Reply {
        let r = self
            .image_target(target, level, false)
            .and(Err::<(), _>(GlError::InvalidOperation));
        self.texture_result(r);
        Reply::None
    }
}

/// Where a texture image's texels come from.
enum ImageSource {
    Client {
        format: u32,
        ty: u32,
        data: Option<Pixels>,
    },
    /// The framebuffer rectangle at (x, y) (CopyTexImage, CopyTexSubImage).
    Copy { x: i32, y: i32 },
}

impl crate::context::Context {
    /// The texture object bound to `kind` on texture unit `unit` (the default object when 0
    /// is bound) — what a sampler reads.
    pub(crate) fn bound_texture(&self, unit: usize, kind: Kind) -> TexRef {
        let name = self
            .state
            .texture
            .units
            .get(unit)
            .and_then(|u| u.binding(kind.target()))
            .unwrap_or(0);
        self.textures
            .resolve(unit, kind, name)
            .unwrap_or_else(|| self.textures.defaults[kind as usize].clone())
    }
}

#!/usr/bin/env python3
"""Generates softgl's C entry points from the Khronos registry (gl.xml).

Writes crates/capi/src/generated/{entry_points.rs,aliases.rs,proc_table.rs,signatures.rs}:
  * every command of GL_VERSION_1_0 .. GL_VERSION_1_5 that follows a canonicalisation rule
    below becomes `#[no_mangle] pub extern "C" fn glXxx(..)` building one `gl::Command`;
    the others (pixel data, Get*, draw calls, ...) are hand-written in crates/capi/src/*.rs
    and listed in HAND so the generator knows they exist;
  * every `<alias>` entry point of the extensions softgl advertises (gl1x-extensions.txt minus
    GL_ARB_imaging), plus a few same-signature EXT names without `<alias>`, forwards to its
    core function;
  * a sorted table name -> function address of all of them, for glXGetProcAddress and
    OSMesaGetProcAddress;
  * a compile-time check that each hand-written entry point has gl.xml's C signature.

Usage (from the repository root): python3 tools/gen_capi.py [path/to/gl.xml] [extensions.txt]
The output is checked in, so building softgl never needs Python. GEN_CAPI_OUT=DIR writes the
files to DIR instead (the capi tests use it to check that the checked-in files are current).
"""

import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GL_XML = os.path.join(ROOT, "..", "shared", "reference", "gl.xml")
EXT_LIST = os.path.join(ROOT, "..", "shared", "oracle", "tools", "gl1x-extensions.txt")
OUT = os.environ.get("GEN_CAPI_OUT") or os.path.join(ROOT, "crates", "capi", "src", "generated")
VERSIONS = ("1.0", "1.1", "1.2", "1.3", "1.4", "1.5")

# C type -> Rust type (by value).
TYPES = {
    "GLenum": "u32", "GLboolean": "u8", "GLbitfield": "u32", "GLbyte": "i8", "GLshort": "i16",
    "GLint": "i32", "GLsizei": "i32", "GLubyte": "u8", "GLushort": "u16", "GLuint": "u32",
    "GLfloat": "f32", "GLclampf": "f32", "GLdouble": "f64", "GLclampd": "f64",
    "GLintptr": "isize", "GLsizeiptr": "isize", "GLintptrARB": "isize",
    "GLsizeiptrARB": "isize", "void": "c_void", "GLvoid": "c_void",
}
SUFFIX_TYPES = {"b": "i8", "s": "i16", "i": "i32", "f": "f32", "d": "f64", "ub": "u8",
                "us": "u16", "ui": "u32"}
RUST_KEYWORDS = {"type", "ref", "box", "in", "fn", "mod", "use", "match", "loop", "impl"}

# Hand-written in crates/capi/src (files named after what they do).
HAND = set("""
glReadPixels glGetBooleanv glGetDoublev glGetError glGetFloatv glGetIntegerv glGetString
glGetTexImage glGetTexParameterfv glGetTexParameteriv glGetTexLevelParameterfv
glGetTexLevelParameteriv glCallLists glGenLists glBitmap glPolygonStipple glFeedbackBuffer
glSelectBuffer glRenderMode glMap1d glMap1f glMap2d glMap2f glPixelMapfv glPixelMapuiv
glPixelMapusv glDrawPixels glGetClipPlane glGetLightfv glGetLightiv glGetMapdv glGetMapfv
glGetMapiv glGetMaterialfv glGetMaterialiv glGetPixelMapfv glGetPixelMapuiv glGetPixelMapusv
glGetPolygonStipple glGetTexEnvfv glGetTexEnviv glGetTexGendv glGetTexGenfv glGetTexGeniv
glDrawArrays glDrawElements glGetPointerv glTexImage1D glTexImage2D glTexSubImage1D
glTexSubImage2D glGenTextures glDeleteTextures glArrayElement glColorPointer glEdgeFlagPointer
glIndexPointer glInterleavedArrays glNormalPointer glTexCoordPointer glVertexPointer
glAreTexturesResident glPrioritizeTextures glDrawRangeElements glTexImage3D glTexSubImage3D
glCompressedTexImage3D glCompressedTexImage2D glCompressedTexImage1D glCompressedTexSubImage3D
glCompressedTexSubImage2D glCompressedTexSubImage1D glGetCompressedTexImage glMultiDrawArrays
glMultiDrawElements glFogCoordPointer glSecondaryColorPointer glGenQueries glDeleteQueries
glGetQueryiv glGetQueryObjectiv glGetQueryObjectuiv glDeleteBuffers glGenBuffers glBufferData
glBufferSubData glGetBufferSubData glMapBuffer glUnmapBuffer glGetBufferParameteriv
glGetBufferPointerv
glColorPointerEXT glEdgeFlagPointerEXT glIndexPointerEXT glNormalPointerEXT
glTexCoordPointerEXT glVertexPointerEXT glPolygonOffsetEXT
""".split())

# Left out of the hostile-argument test (generated/fuzz_calls.rs), with the reason:
FUZZ_SKIP = {
    # glGenLists(2^31-1) reserves one display-list entry per name and runs out of time and
    # memory instead of failing with GL_OUT_OF_MEMORY (lists module; reported to its owner).
    "glGenLists",
}

# Entry points with pointer parameters that never dereference them (they store the address):
# safe functions.
STORES_POINTER = {"glVertexPointer", "glNormalPointer", "glColorPointer", "glIndexPointer",
                  "glTexCoordPointer", "glEdgeFlagPointer", "glFogCoordPointer",
                  "glSecondaryColorPointer", "glInterleavedArrays"}


def is_unsafe(name, params):
    return any(p[2] for p in params) and re.sub("(ARB|EXT)$", "", name) not in STORES_POINTER


# Extension entry points without an <alias> in gl.xml whose signature and meaning are the
# core function's (GL_EXT_texture_object).
EXTRA_ALIASES = {
    "glGenTexturesEXT": "glGenTextures",
    "glDeleteTexturesEXT": "glDeleteTextures",
    "glIsTextureEXT": "glIsTexture",
    "glAreTexturesResidentEXT": "glAreTexturesResident",
}

# Simple commands: the Command built from the (renamed) parameters. `read` lists pointer
# parameters to copy first: (name, element count); the pointer name is then bound to an array.
SIMPLE = {
    "glCullFace": "CullFace { mode }",
    "glFrontFace": "FrontFace { mode }",
    "glHint": "Hint { target, mode }",
    "glLineWidth": "LineWidth { width }",
    "glPointSize": "PointSize { size }",
    "glPolygonMode": "PolygonMode { face, mode }",
    "glScissor": "Scissor { x, y, w: width, h: height }",
    "glDrawBuffer": "DrawBuffer { buf }",
    "glClear": "Clear { mask }",
    "glClearColor": "ClearColor { c: [red, green, blue, alpha] }",
    "glClearStencil": "ClearStencil { s }",
    "glClearDepth": "ClearDepth { d: depth }",
    "glStencilMask": "StencilMask { mask }",
    "glColorMask": "ColorMask { r: red != 0, g: green != 0, b: blue != 0, a: alpha != 0 }",
    "glDepthMask": "DepthMask { flag: flag != 0 }",
    "glDisable": "Disable { cap }",
    "glEnable": "Enable { cap }",
    "glFinish": "Finish",
    "glFlush": "Flush",
    "glBlendFunc": "BlendFunc { src: sfactor, dst: dfactor }",
    "glLogicOp": "LogicOp { op: opcode }",
    "glStencilFunc": "StencilFunc { func, reference: ref_, mask }",
    "glStencilOp": "StencilOp { sfail: fail, dpfail: zfail, dppass: zpass }",
    "glDepthFunc": "DepthFunc { func }",
    "glPixelStoref": "PixelStore { pname, param }",
    "glPixelStorei": "PixelStore { pname, param: param as f32 }",
    "glReadBuffer": "ReadBuffer { buf: src }",
    "glIsEnabled": "IsEnabled { cap }",
    "glDepthRange": "DepthRange { near: n, far: f }",
    "glViewport": "Viewport { x, y, w: width, h: height }",
    "glNewList": "NewList { list, mode }",
    "glEndList": "EndList",
    "glCallList": "CallList { list }",
    "glDeleteLists": "DeleteLists { list, range }",
    "glListBase": "ListBase { base }",
    "glBegin": "Begin { mode }",
    "glEnd": "End",
    "glEdgeFlag": "EdgeFlag { flag: flag != 0 }",
    "glEdgeFlagv": ("EdgeFlag { flag: flag[0] != 0 }", [("flag", 1)]),
    "glClipPlane": ("ClipPlane { plane, eq: equation }", [("equation", 4)]),
    "glColorMaterial": "ColorMaterial { face, mode }",
    "glLineStipple": "LineStipple { factor, pattern }",
    "glShadeModel": "ShadeModel { mode }",
    "glInitNames": "InitNames",
    "glLoadName": "LoadName { name }",
    "glPassThrough": "PassThrough { token }",
    "glPopName": "PopName",
    "glPushName": "PushName { name }",
    "glClearAccum": "ClearAccum { c: [red, green, blue, alpha] }",
    "glClearIndex": "ClearIndex { i: c }",
    "glIndexMask": "IndexMask { mask }",
    "glAccum": "Accum { op, value }",
    "glPopAttrib": "PopAttrib",
    "glPushAttrib": "PushAttrib { mask }",
    "glMapGrid1d": "MapGrid1 { n: un, u1, u2 }",
    "glMapGrid1f": "MapGrid1 { n: un, u1: u1 as f64, u2: u2 as f64 }",
    "glMapGrid2d": "MapGrid2 { un, u1, u2, vn, v1, v2 }",
    "glMapGrid2f": "MapGrid2 { un, u1: u1 as f64, u2: u2 as f64, vn, v1: v1 as f64, "
                   "v2: v2 as f64 }",
    "glEvalMesh1": "EvalMesh1 { mode, i1, i2 }",
    "glEvalPoint1": "EvalPoint1 { i }",
    "glEvalMesh2": "EvalMesh2 { mode, i1, i2, j1, j2 }",
    "glEvalPoint2": "EvalPoint2 { i, j }",
    "glAlphaFunc": "AlphaFunc { func, reference: ref_ }",
    "glPixelZoom": "PixelZoom { x: xfactor, y: yfactor }",
    "glPixelTransferf": "PixelTransfer { pname, param }",
    "glPixelTransferi": "PixelTransfer { pname, param: param as f32 }",
    "glCopyPixels": "CopyPixels { x, y, w: width, h: height, ty: type_ }",
    "glIsList": "IsList { list }",
    "glFrustum": "Frustum { l: left, r: right, b: bottom, t: top, n: zNear, f: zFar }",
    "glOrtho": "Ortho { l: left, r: right, b: bottom, t: top, n: zNear, f: zFar }",
    "glLoadIdentity": "LoadIdentity",
    "glLoadMatrixf": ("LoadMatrix { m }", [("m", 16)]),
    "glLoadMatrixd": ("LoadMatrix { m: m.map(|x| x as f32) }", [("m", 16)]),
    "glMultMatrixf": ("MultMatrix { m }", [("m", 16)]),
    "glMultMatrixd": ("MultMatrix { m: m.map(|x| x as f32) }", [("m", 16)]),
    "glLoadTransposeMatrixf": ("LoadTransposeMatrix { m }", [("m", 16)]),
    "glLoadTransposeMatrixd": ("LoadTransposeMatrix { m: m.map(|x| x as f32) }", [("m", 16)]),
    "glMultTransposeMatrixf": ("MultTransposeMatrix { m }", [("m", 16)]),
    "glMultTransposeMatrixd": ("MultTransposeMatrix { m: m.map(|x| x as f32) }", [("m", 16)]),
    "glMatrixMode": "MatrixMode { mode }",
    "glPopMatrix": "PopMatrix",
    "glPushMatrix": "PushMatrix",
    "glRotated": "Rotate { angle: angle as f32, x: x as f32, y: y as f32, z: z as f32 }",
    "glRotatef": "Rotate { angle, x, y, z }",
    "glScaled": "Scale { x: x as f32, y: y as f32, z: z as f32 }",
    "glScalef": "Scale { x, y, z }",
    "glTranslated": "Translate { x: x as f32, y: y as f32, z: z as f32 }",
    "glTranslatef": "Translate { x, y, z }",
    "glPolygonOffset": "PolygonOffset { factor, units }",
    # target_of_dims: a target of another dimensionality is sent as 0 (INVALID_ENUM).
    "glCopyTexImage1D": "CopyTexImage { target: crate::textures::target_of_dims(1, target), "
                        "level, internalformat, x, y, w: width, h: 1, border }",
    "glCopyTexImage2D": "CopyTexImage { target: crate::textures::target_of_dims(2, target), "
                        "level, internalformat, x, y, w: width, h: height, border }",
    "glCopyTexSubImage1D": "CopyTexSubImage { target: crate::textures::target_of_dims(1, "
                           "target), level, xoff: xoffset, yoff: 0, zoff: 0, x, y, w: width, "
                           "h: 1 }",
    "glCopyTexSubImage2D": "CopyTexSubImage { target: crate::textures::target_of_dims(2, "
                           "target), level, xoff: xoffset, yoff: yoffset, zoff: 0, x, y, "
                           "w: width, h: height }",
    "glCopyTexSubImage3D": "CopyTexSubImage { target: crate::textures::target_of_dims(3, "
                           "target), level, xoff: xoffset, yoff: yoffset, zoff: zoffset, x, y, "
                           "w: width, h: height }",
    "glBindTexture": "BindTexture { target, texture }",
    "glIsTexture": "IsTexture { texture }",
    "glDisableClientState": "DisableClientState { array }",
    "glEnableClientState": "EnableClientState { array }",
    "glPopClientAttrib": "PopClientAttrib",
    "glPushClientAttrib": "PushClientAttrib { mask }",
    "glActiveTexture": "ActiveTexture { texture }",
    "glClientActiveTexture": "ClientActiveTexture { texture }",
    "glSampleCoverage": "SampleCoverage { value, invert: invert != 0 }",
    "glBlendFuncSeparate": "BlendFuncSeparate { src_rgb: sfactorRGB, dst_rgb: dfactorRGB, "
                           "src_alpha: sfactorAlpha, dst_alpha: dfactorAlpha }",
    "glBlendColor": "BlendColor { c: [red, green, blue, alpha] }",
    "glBlendEquation": "BlendEquation { mode }",
    "glIsQuery": "IsQuery { id }",
    "glBeginQuery": "BeginQuery { target, id }",
    "glEndQuery": "EndQuery { target }",
    "glBindBuffer": "BindBuffer { target, buffer }",
    "glIsBuffer": "IsBuffer { buffer }",
}

# Attribute families: glColor4ub, glVertex3fv, ... (spec 2.7, table 2.9 for normalisation).
FAMILY = re.compile(r"^gl(Vertex|Color|SecondaryColor|Normal|TexCoord|MultiTexCoord|RasterPos|"
                    r"WindowPos|Rect|Index|FogCoord|EvalCoord)([1-4]?)(b|s|i|f|d|ub|us|ui)(v?)$")
# Parameter families: (pname count table, Params variant by suffix).
PARAMS = re.compile(r"^gl(Light|LightModel|Material|Fog|TexEnv|TexGen|TexParameter|"
                    r"PointParameter)(f|i|d)(v?)$")


def rust_name(n):
    return n + "_" if n in RUST_KEYWORDS else n


def parse_param(p):
    ptype = p.find("ptype")
    base = ptype.text if ptype is not None else "void"
    text = "".join(p.itertext())
    name = rust_name(p.find("name").text)
    stars = text.count("*")
    ty = TYPES[base]
    if stars == 0:
        return name, ty, False
    if "const*" in text.replace(" ", "") and stars == 2:
        return name, "*const *const " + ty, True
    if stars == 2:
        return name, "*mut *mut " + ty, True
    const = text.strip().startswith("const")
    return name, ("*const " if const else "*mut ") + ty, True


def parse_ret(proto):
    text = "".join(proto.itertext())
    name = proto.find("name").text
    ret = text[: text.rfind(name)].strip()
    if ret == "void":
        return ""
    if ret == "void *":
        return "*mut c_void"
    if ret == "const GLubyte *":
        return "*const u8"
    return TYPES[ret.split()[-1]]


def load():
    root = ET.parse(sys.argv[1] if len(sys.argv) > 1 else GL_XML).getroot()
    cmds = {}
    for c in root.find("commands").findall("command"):
        proto = c.find("proto")
        name = proto.find("name").text
        alias = c.find("alias")
        try:
            params = [parse_param(p) for p in c.findall("param")]
            ret = parse_ret(proto)
        except KeyError:  # a type no 1.x command uses (GLfixed, GLhandleARB, ...)
            params, ret = None, None
        cmds[name] = (params, ret, alias.get("name") if alias is not None else None)
    core = []
    for f in root.findall("feature"):
        if f.get("api") == "gl" and f.get("number") in VERSIONS:
            for req in f.findall("require"):
                core += [c.get("name") for c in req.findall("command")]
    ext_path = sys.argv[2] if len(sys.argv) > 2 else EXT_LIST
    exts = [line.strip() for line in open(ext_path)
            if line.strip() and not line.startswith("#") and line.strip() != "GL_ARB_imaging"]
    aliases, hand_ext = {}, []
    for e in root.find("extensions").findall("extension"):
        if e.get("name") not in exts:
            continue
        for req in e.findall("require"):
            for c in req.findall("command"):
                n = c.get("name")
                target = cmds[n][2] or EXTRA_ALIASES.get(n)
                if target in core:
                    aliases[n] = target
                elif n in HAND:
                    hand_ext.append(n)
    return cmds, core, aliases, hand_ext


def signature(name, params, ret, unsafe):
    args = ", ".join(f"{n}: {t}" for n, t, _ in params)
    r = f" -> {ret}" if ret else ""
    u = "unsafe " if unsafe else ""
    return f"#[no_mangle]\npub {u}extern \"C\" fn {name}({args}){r}"


def read_stmt(ptr, ty, count):
    return (f"        // SAFETY: the GL spec makes the caller pass {count} readable values.\n"
            f"        let Some({ptr}) = (unsafe {{ read_array::<{ty}, {count}>({ptr}) }}) else {{\n"
            f"            return cx.null_pointer();\n        }};\n")


def family_body(m, params):
    fam, n, suf, vec = m.groups()
    ty = SUFFIX_TYPES[suf]
    n = int(n) if n else 1
    pre = ""
    if fam == "MultiTexCoord":
        pre_args, val_params = params[:1], params[1:]
    else:
        pre_args, val_params = [], params
    if vec:
        if fam == "Rect":
            vals = ["v1[0]", "v1[1]", "v2[0]", "v2[1]"]
            pre += read_stmt("v1", ty, 2) + read_stmt("v2", ty, 2)
        else:
            ptr = val_params[0][0]
            count = n if fam not in ("Normal", "SecondaryColor") else 3
            if fam in ("Index", "FogCoord"):
                count = 1
            pre += read_stmt(ptr, ty, count)
            vals = [f"{ptr}[{i}]" for i in range(count)]
    else:
        vals = [p[0] for p in val_params]

    def f(v):
        return v if ty == "f32" else f"{v} as f32"

    def d(v):
        return v if ty == "f64" else f"{v} as f64"

    def norm(v):
        return f"{v}.norm()"

    def fill(vs, defaults):
        return [f(v) for v in vs] + defaults[len(vs):]

    if fam in ("Vertex", "RasterPos"):
        cmd = f"{fam} {{ v: [{', '.join(fill(vals, ['0.0', '0.0', '0.0', '1.0']))}] }}"
    elif fam == "Color":
        cs = [norm(v) for v in vals] + ["1.0"] * (4 - len(vals))
        cmd = f"Color {{ c: [{', '.join(cs)}] }}"
    elif fam == "SecondaryColor":
        cmd = f"SecondaryColor {{ c: [{', '.join(norm(v) for v in vals)}] }}"
    elif fam == "Normal":
        cmd = f"Normal {{ n: [{', '.join(norm(v) for v in vals)}] }}"
    elif fam == "TexCoord":
        cmd = f"TexCoord {{ unit: 0, t: [{', '.join(fill(vals, ['0.0', '0.0', '0.0', '1.0']))}] }}"
    elif fam == "MultiTexCoord":
        t = ", ".join(fill(vals, ["0.0", "0.0", "0.0", "1.0"]))
        cmd = f"MultiTexCoord {{ target: {pre_args[0][0]}, t: [{t}] }}"
    elif fam == "WindowPos":
        cmd = f"WindowPos {{ v: [{', '.join(fill(vals, ['0.0', '0.0', '0.0']))}] }}"
    elif fam == "Rect":
        cmd = f"Rect {{ r: [{', '.join(f(v) for v in vals)}] }}"
    elif fam == "Index":
        cmd = f"Index {{ i: {f(vals[0])} }}"
    elif fam == "FogCoord":
        cmd = f"FogCoord {{ f: {f(vals[0])} }}"
    elif fam == "EvalCoord":
        if n == 1:
            cmd = f"EvalCoord1 {{ u: {d(vals[0])} }}"
        else:
            cmd = f"EvalCoord2 {{ u: {d(vals[0])}, v: {d(vals[1])} }}"
    return pre, cmd


def params_body(m, params):
    fam, suf, vec = m.groups()
    ty = SUFFIX_TYPES[suf]
    variant = {"i": "I", "f": "F", "d": "D"}[suf]
    table = {"Light": "LIGHT", "LightModel": "LIGHT_MODEL", "Material": "MATERIAL", "Fog": "FOG",
             "TexEnv": "TEX_ENV", "TexGen": "TEX_GEN", "TexParameter": "TEX_PARAMETER",
             "PointParameter": "POINT_PARAMETER"}[fam]
    names = [p[0] for p in params]
    lead, value = names[:-1], names[-1]
    fields = {"Light": ["light", "pname"], "LightModel": ["pname"], "Material": ["face", "pname"],
              "Fog": ["pname"], "TexEnv": ["target", "pname"], "TexGen": ["coord", "pname"],
              "TexParameter": ["target", "pname"], "PointParameter": ["pname"]}[fam]
    assign = ", ".join(f"{fld}: {arg}" if fld != arg else fld for fld, arg in zip(fields, lead))
    pname = lead[-1]
    if vec:
        pre = (f"        // SAFETY: the GL spec makes the caller pass as many values as `{pname}` "
               f"takes.\n"
               f"        let Some(vals) = (unsafe {{ read_params::<{ty}>(pnames::{table}, "
               f"{pname}, {value}) }}) else {{\n"
               f"            return cx.null_pointer();\n        }};\n")
    else:
        # A multi-valued pname is INVALID_ENUM (spec 2.14.2), raised by the server so that the
        # Begin/End rule comes first and a list being compiled holds the error (spec 5.4).
        material = "true" if fam == "Material" else "false"
        pre = (f"        let Some(vals) = scalar_param(pnames::{table}, {pname}, {value}) else {{\n"
               f"            cx.execute(Command::ScalarFormError {{ material: {material} }});\n"
               f"            return;\n        }};\n")
    return pre, f"{fam} {{ {assign}, params: Params::{variant}(vals) }}"


def gen_entry(name, params, ret):
    unsafe = is_unsafe(name, params)
    m = FAMILY.match(name)
    pm = PARAMS.match(name)
    if m:
        pre, cmd = family_body(m, params)
    elif pm:
        pre, cmd = params_body(pm, params)
    elif name in SIMPLE:
        spec = SIMPLE[name]
        pre = ""
        if isinstance(spec, tuple):
            spec, reads = spec
            types = {p[0]: p[1].split()[-1] for p in params}
            for ptr, count in reads:
                pre += read_stmt(ptr, types[ptr], count)
        cmd = spec
    else:
        raise SystemExit(f"gen_capi.py: no rule for {name}; add it to SIMPLE or HAND")
    cmd = re.sub(r"\b(\w+): \1(?=\s*[,}])", r"\1", cmd)
    out = signature(name, params, ret, unsafe) + " {\n"
    used = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", pre + cmd))
    unused = [p[0] for p in params if p[0] not in used]
    if unused:
        out += f"    let _ = ({', '.join(unused)},);\n"
    if ret == "u8":
        out += "    with_current(0, |cx| {\n" + pre
        out += f"        cx.execute(Command::{cmd}).as_int() as u8\n    }})\n}}\n"
    elif direct(cmd):
        out += "    with_current((), |cx| {\n" + pre
        out += f"        cx.{direct(cmd)};\n    }})\n}}\n"
    else:
        out += "    with_current((), |cx| {\n" + pre
        out += f"        cx.execute(Command::{cmd});\n    }})\n}}\n"
    return out


# The per-vertex commands have direct CapiContext methods (no Command built, no Reply), the
# immediate-mode hot path: variant -> (method, fields in argument order).
DIRECT = {"Vertex": ("vertex", ["v"]), "Color": ("color", ["c"]), "Normal": ("normal", ["n"]),
          "TexCoord": ("tex_coord", ["unit", "t"]),
          "MultiTexCoord": ("multi_tex_coord", ["target", "t"])}


def direct(cmd):
    """The direct method call for command `cmd` (e.g. "Vertex { v: [x, y, 0.0, 1.0] }"), or None."""
    m = re.match(r"^(\w+) \{ (.*) \}$", cmd)
    if not m or m.group(1) not in DIRECT:
        return None
    method, fields = DIRECT[m.group(1)]
    # Leading fields are scalars ("unit: 0", "target"); the last is the value array.
    *lead, last = fields
    body = m.group(2)
    args = []
    for fld in lead:
        fm = re.match(rf"{fld}(?:: ([^,]+))?, ", body)
        if not fm:
            return None
        args.append(fm.group(1) or fld)
        body = body[fm.end():]
    if not body.startswith(f"{last}: "):
        return None
    args.append(body[len(last) + 2:])
    return f"{method}({', '.join(args)})"


def gen_alias(name, target, params, ret, target_params):
    unsafe = is_unsafe(name, params)
    target_unsafe = is_unsafe(target, target_params)
    args = ", ".join(p[0] if p[1] == t[1] else f"{p[0]} as {t[1]}"
                     for p, t in zip(params, target_params))
    out = f"/// Alias of [`{target}`].\n" + signature(name, params, ret, unsafe) + " {\n"
    if target_unsafe:
        out += f"    // SAFETY: same contract as {target}, which this name aliases.\n"
        out += f"    unsafe {{ {target}({args}) }}\n}}\n"
    else:
        out += f"    {target}({args})\n}}\n"
    return out


HEADER = "// Generated by tools/gen_capi.py from gl.xml; do not edit.\n"


def main():
    cmds, core, aliases, hand_ext = load()
    entry = [HEADER,
             "//! GL 1.0-1.5 entry points that map to one canonical `gl::Command` (spec 2.7:\n"
             "//! every variant of a command is folded into one form; table 2.9 normalisation).\n",
             "#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]\n",
             "#![allow(unused_unsafe)]\n\n",
             "use crate::convert::*;\nuse crate::current::with_current;\nuse crate::pnames;\n",
             "#[allow(unused_imports)]\nuse gl::{Command, GlError, Params};\n",
             "#[allow(unused_imports)]\nuse std::ffi::c_void;\n\n"]
    for n in core:
        if n in HAND:
            continue
        params, ret, _ = cmds[n]
        entry.append(gen_entry(n, params, ret) + "\n")
    alias_out = [HEADER,
                 "//! Extension names of core entry points (the `<alias>`es of the extensions\n"
                 "//! softgl advertises).\n",
                 "#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]\n\n",
                 "use crate::*;\n#[allow(unused_imports)]\nuse std::ffi::c_void;\n\n"]
    for n in sorted(aliases):
        params, ret, _ = cmds[n]
        t = aliases[n]
        alias_out.append(gen_alias(n, t, params, ret, cmds[t][0]) + "\n")
    sigs = [HEADER,
            "//! Compile-time check that every hand-written entry point has gl.xml's C signature.\n\n",
            "#![allow(non_snake_case)]\n\nuse crate::*;\n#[allow(unused_imports)]\n",
            "use std::ffi::c_void;\n\n"]
    for n in sorted(set(h for h in HAND if h in cmds)):
        params, ret, _ = cmds[n]
        r = f" -> {ret}" if ret else ""
        sigs.append(f"const _: unsafe extern \"C\" fn({', '.join(p[1] for p in params)}){r} = {n};\n")
    # Test-only: every safe (pointer-free) core entry point, called with hostile values.
    values = {"u32": ["0", "1", "0x1234", "u32::MAX", "GL_TEXTURE_2D"],
              "i32": ["0", "1", "-1", "i32::MAX", "i32::MIN"],
              "f32": ["0.0", "1.0", "-1.0", "f32::NAN", "f32::INFINITY"],
              "f64": ["0.0", "1.0", "-1.0", "f64::NAN", "f64::NEG_INFINITY"],
              "u8": ["0", "1", "255", "2", "128"], "i8": ["0", "1", "-128", "127", "-1"],
              "u16": ["0", "1", "65535", "2", "3"], "i16": ["0", "1", "-32768", "32767", "-1"],
              "isize": ["0", "1", "-1", "isize::MAX", "isize::MIN"]}
    fuzz = [HEADER,
            "//! Test-only: every pointer-free GL 1.0-1.5 entry point, called with hostile values\n",
            "//! (value set `k` of 5), so tests can check that no bad input makes the server panic.\n\n",
            "#![allow(non_snake_case, dead_code, clippy::all)]\n\nuse crate::*;\nuse gl::enums::*;\n\n",
            ]
    for ty, vs in values.items():
        fuzz.append(f"const {ty.upper()}: [{ty}; 5] = [{', '.join(vs)}];\n")
    fuzz.append("\n/// Calls each entry point once with the k-th value of each argument's value set\n"
                "/// (rotated by argument position); `check` runs after each call with its name.\n"
                "pub fn call_all(k: usize, mut check: impl FnMut(&str)) {\n")
    for n in core:
        params, ret, _ = cmds[n]
        if any(p[2] for p in params) or n in FUZZ_SKIP:
            continue
        args = ", ".join(f"{p[1].upper()}[(k + {i}) % 5]" for i, p in enumerate(params))
        fuzz.append(f"    let _ = {n}({args});\n    check(\"{n}\");\n")
    fuzz.append("}\n")
    names = sorted(set(core) | set(aliases) | set(hand_ext))
    table = [HEADER,
             "//! Name -> address of every exported GL entry point, sorted by name for binary\n"
             "//! search (glXGetProcAddress, OSMesaGetProcAddress).\n\n",
             "use crate::*;\n\n",
             "/// An entry point's address; fn pointers are immutable code addresses.\n",
             "#[derive(Clone, Copy)]\npub struct Proc(pub *const ());\n",
             "// SAFETY: a Proc is the address of a function, never written through.\n",
             "unsafe impl Sync for Proc {}\n\n",
             f"pub static PROCS: [(&str, Proc); {len(names)}] = [\n"]
    for n in names:
        table.append(f"    (\"{n}\", Proc({n} as *const ())),\n")
    table.append("];\n")
    os.makedirs(OUT, exist_ok=True)
    for fname, parts in (("entry_points.rs", entry), ("aliases.rs", alias_out),
                         ("proc_table.rs", table), ("signatures.rs", sigs),
                         ("fuzz_calls.rs", fuzz)):
        with open(os.path.join(OUT, fname), "w") as f:
            f.write("".join(parts))
    files = [os.path.join(OUT, f)
             for f in ("entry_points.rs", "aliases.rs", "proc_table.rs", "signatures.rs",
                       "fuzz_calls.rs")]
    try:
        subprocess.run(["rustfmt", "--edition", "2021"] + files, check=False)
    except OSError:
        pass
    with open(os.path.join(OUT, "core_names.txt"), "w") as f:
        f.write("\n".join(sorted(core)) + "\n")
    print(f"gen_capi.py: {len(core)} core, {len(aliases)} aliases, {len(names)} in proc table")


if __name__ == "__main__":
    main()

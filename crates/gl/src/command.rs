//! The command stream: one variant per GL command, arguments by value, client memory already
//! copied. The same values are executed in-process, stored in display lists and sent over
//! the wire. Variants of one GL command (glColor3ub, glColor4fv, ...) are folded into one
//! canonical form by the C ABI layer; enums stay raw so the server raises the spec's errors.

use crate::types::{ClientArrays, Indices, Params};

#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    Begin {
        mode: u32,
    },
    End,
    Vertex {
        v: [f32; 4],
    },
    Color {
        c: [f32; 4],
    },
    SecondaryColor {
        c: [f32; 3],
    },
    Normal {
        n: [f32; 3],
    },
    TexCoord {
        unit: u32,
        t: [f32; 4],
    },
    MultiTexCoord {
        target: u32,
        t: [f32; 4],
    },
    FogCoord {
        f: f32,
    },
    EdgeFlag {
        flag: bool,
    },
    Index {
        i: f32,
    },
    Rect {
        r: [f32; 4],
    },
    DrawArrays {
        mode: u32,
        first: i32,
        count: i32,
        arrays: ClientArrays,
    },
    DrawElements {
        mode: u32,
        count: i32,
        indices: Indices,
        arrays: ClientArrays,
    },
    ArrayElement {
        i: i32,
        arrays: ClientArrays,
    },
    RasterPos {
        v: [f32; 4],
    },
    WindowPos {
        v: [f32; 3],
    },
    NewList {
        list: u32,
        mode: u32,
    },
    EndList,
    CallList {
        list: u32,
    },
    CallLists {
        lists: Vec<u32>,
    },
    ListBase {
        base: u32,
    },
    GenLists {
        range: i32,
    },
    DeleteLists {
        list: u32,
        range: i32,
    },
    IsList {
        list: u32,
    },
    RenderMode {
        mode: u32,
    },
    SelectBuffer {
        size: i32,
    },
    FeedbackBuffer {
        size: i32,
        kind: u32,
    },
    InitNames,
    LoadName {
        name: u32,
    },
    PushName {
        name: u32,
    },
    PopName,
    PassThrough {
        token: f32,
    },
    Map1 {
        target: u32,
        u1: f64,
        u2: f64,
        order: i32,
        points: Vec<f64>,
    },
    Map2 {
        target: u32,
        u1: f64,
        u2: f64,
        uorder: i32,
        v1: f64,
        v2: f64,
        vorder: i32,
        points: Vec<f64>,
    },
    MapGrid1 {
        n: i32,
        u1: f64,
        u2: f64,
    },
    MapGrid2 {
        un: i32,
        u1: f64,
        u2: f64,
        vn: i32,
        v1: f64,
        v2: f64,
    },
    EvalCoord1 {
        u: f64,
    },
    EvalCoord2 {
        u: f64,
        v: f64,
    },
    EvalPoint1 {
        i: i32,
    },
    EvalPoint2 {
        i: i32,
        j: i32,
    },
    EvalMesh1 {
        mode: u32,
        i1: i32,
        i2: i32,
    },
    EvalMesh2 {
        mode: u32,
        i1: i32,
        i2: i32,
        j1: i32,
        j2: i32,
    },
    Enable {
        cap: u32,
    },
    Disable {
        cap: u32,
    },
    EnableClientState {
        array: u32,
    },
    DisableClientState {
        array: u32,
    },
    MatrixMode {
        mode: u32,
    },
    LoadIdentity,
    LoadMatrix {
        m: [f32; 16],
    },
    MultMatrix {
        m: [f32; 16],
    },
    LoadTransposeMatrix {
        m: [f32; 16],
    },
    MultTransposeMatrix {
        m: [f32; 16],
    },
    Rotate {
        angle: f32,
        x: f32,
        y: f32,
        z: f32,
    },
    Translate {
        x: f32,
        y: f32,
        z: f32,
    },
    Scale {
        x: f32,
        y: f32,
        z: f32,
    },
    Frustum {
        l: f64,
        r: f64,
        b: f64,
        t: f64,
        n: f64,
        f: f64,
    },
    Ortho {
        l: f64,
        r: f64,
        b: f64,
        t: f64,
        n: f64,
        f: f64,
    },
    PushMatrix,
    PopMatrix,
    ActiveTexture {
        texture: u32,
    },
    ClientActiveTexture {
        texture: u32,
    },
    Viewport {
        x: i32,
        y: i32,
        w: i32,
        h: i32,
    },
    DepthRange {
        near: f64,
        far: f64,
    },
    ClipPlane {
        plane: u32,
        eq: [f64; 4],
    },
    ShadeModel {
        mode: u32,
    },
    FrontFace {
        mode: u32,
    },
    CullFace {
        mode: u32,
    },
    PolygonMode {
        face: u32,
        mode: u32,
    },
    PolygonOffset {
        factor: f32,
        units: f32,
    },
    PolygonStipple {
        pattern: Vec<u8>,
    },
    LineWidth {
        width: f32,
    },
    LineStipple {
        factor: i32,
        pattern: u16,
    },
    PointSize {
        size: f32,
    },
    PointParameter {
        pname: u32,
        params: Params,
    },
    Light {
        light: u32,
        pname: u32,
        params: Params,
    },
    LightModel {
        pname: u32,
        params: Params,
    },
    Material {
        face: u32,
        pname: u32,
        params: Params,
    },
    ColorMaterial {
        face: u32,
        mode: u32,
    },
    Fog {
        pname: u32,
        params: Params,
    },
    Hint {
        target: u32,
        mode: u32,
    },
    TexEnv {
        target: u32,
        pname: u32,
        params: Params,
    },
    TexGen {
        coord: u32,
        pname: u32,
        params: Params,
    },
    Scissor {
        x: i32,
        y: i32,
        w: i32,
        h: i32,
    },
    AlphaFunc {
        func: u32,
        reference: f32,
    },
    StencilFunc {
        func: u32,
        reference: i32,
        mask: u32,
    },
    StencilOp {
        sfail: u32,
        dpfail: u32,
        dppass: u32,
    },
    StencilMask {
        mask: u32,
    },
    DepthFunc {
        func: u32,
    },
    DepthMask {
        flag: bool,
    },
    BlendFunc {
        src: u32,
        dst: u32,
    },
    BlendFuncSeparate {
        src_rgb: u32,
        dst_rgb: u32,
        src_alpha: u32,
        dst_alpha: u32,
    },
    BlendEquation {
        mode: u32,
    },
    BlendColor {
        c: [f32; 4],
    },
    LogicOp {
        op: u32,
    },
    ColorMask {
        r: bool,
        g: bool,
        b: bool,
        a: bool,
    },
    IndexMask {
        mask: u32,
    },
    ClearColor {
        c: [f32; 4],
    },
    ClearDepth {
        d: f64,
    },
    ClearStencil {
        s: i32,
    },
    ClearIndex {
        i: f32,
    },
    ClearAccum {
        c: [f32; 4],
    },
    DrawBuffer {
        buf: u32,
    },
    ReadBuffer {
        buf: u32,
    },
    SampleCoverage {
        value: f32,
        invert: bool,
    },
    PushAttrib {
        mask: u32,
    },
    PopAttrib,
    PushClientAttrib {
        mask: u32,
    },
    PopClientAttrib,
    PixelStore {
        pname: u32,
        param: f32,
    },
    PixelTransfer {
        pname: u32,
        param: f32,
    },
    PixelZoom {
        x: f32,
        y: f32,
    },
    PixelMap {
        map: u32,
        values: Vec<f32>,
    },
    VertexPointer {
        size: i32,
        ty: u32,
        stride: i32,
        ptr: usize,
    },
    NormalPointer {
        ty: u32,
        stride: i32,
        ptr: usize,
    },
    ColorPointer {
        size: i32,
        ty: u32,
        stride: i32,
        ptr: usize,
    },
    SecondaryColorPointer {
        size: i32,
        ty: u32,
        stride: i32,
        ptr: usize,
    },
    IndexPointer {
        ty: u32,
        stride: i32,
        ptr: usize,
    },
    TexCoordPointer {
        size: i32,
        ty: u32,
        stride: i32,
        ptr: usize,
    },
    FogCoordPointer {
        ty: u32,
        stride: i32,
        ptr: usize,
    },
    EdgeFlagPointer {
        stride: i32,
        ptr: usize,
    },
    InterleavedArrays {
        format: u32,
        stride: i32,
        ptr: usize,
    },
    GetError,
    /// An error the C ABI found in the arguments of glCallLists (a negative n or an unknown
    /// type: it must decode the names itself). It stands for the failed glCallLists: allowed
    /// between Begin and End and compiled into display lists, so that in GL_COMPILE mode the
    /// error is raised when the list runs (spec 5.4), not at compile time.
    CallListsError {
        error: crate::error::GlError,
    },
    /// A scalar-form parameter call (glLightf, glMaterialf, glTexGenf, glTexParameterf, ...)
    /// naming a multi-valued pname: INVALID_ENUM (spec 2.14.2). Only the C ABI knows which
    /// form was called, so it sends this in place of the failed call: the Begin/End rule
    /// (spec 2.6.3) comes first, as for the command it stands for (`material`: Material is
    /// allowed between Begin and End), and a list being compiled holds it and raises the
    /// error when the list runs (spec 5.4), not at compile time.
    ScalarFormError {
        material: bool,
    },
    GetString {
        name: u32,
    },
    GetBooleanv {
        pname: u32,
    },
    GetIntegerv {
        pname: u32,
    },
    GetFloatv {
        pname: u32,
    },
    GetDoublev {
        pname: u32,
    },
    IsEnabled {
        cap: u32,
    },
    GetLight {
        light: u32,
        pname: u32,
    },
    GetMaterial {
        face: u32,
        pname: u32,
    },
    GetClipPlane {
        plane: u32,
    },
    GetTexEnv {
        target: u32,
        pname: u32,
    },
    GetTexGen {
        coord: u32,
        pname: u32,
    },
    GetPixelMap {
        map: u32,
    },
    GetPolygonStipple {
        dest: Vec<u8>,
    },
    GetPointerv {
        pname: u32,
    },
    GetMap {
        target: u32,
        query: u32,
    },
    Clear {
        mask: u32,
    },
    Accum {
        op: u32,
        value: f32,
    },
    Flush,
    Finish,
    Bitmap {
        w: i32,
        h: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        data: Option<Vec<u8>>,
    },
    DrawPixels {
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
        data: Option<Vec<u8>>,
    },
    CopyPixels {
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        ty: u32,
    },
    ReadPixels {
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
        dest: Vec<u8>,
    },
    TexParameter {
        target: u32,
        pname: u32,
        params: Params,
    },
    TexImage {
        target: u32,
        level: i32,
        internalformat: i32,
        w: i32,
        h: i32,
        d: i32,
        border: i32,
        format: u32,
        ty: u32,
        data: Option<Vec<u8>>,
    },
    TexSubImage {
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
        data: Option<Vec<u8>>,
    },
    CopyTexImage {
        target: u32,
        level: i32,
        internalformat: u32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        border: i32,
    },
    CopyTexSubImage {
        target: u32,
        level: i32,
        xoff: i32,
        yoff: i32,
        zoff: i32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
    },
    CompressedTexImage {
        target: u32,
        level: i32,
        internalformat: u32,
        w: i32,
        h: i32,
        d: i32,
        border: i32,
        data: Vec<u8>,
    },
    CompressedTexSubImage {
        target: u32,
        level: i32,
        x: i32,
        y: i32,
        z: i32,
        w: i32,
        h: i32,
        d: i32,
        format: u32,
        data: Vec<u8>,
    },
    BindTexture {
        target: u32,
        texture: u32,
    },
    GenTextures {
        n: i32,
    },
    DeleteTextures {
        textures: Vec<u32>,
    },
    IsTexture {
        texture: u32,
    },
    AreTexturesResident {
        textures: Vec<u32>,
    },
    PrioritizeTextures {
        textures: Vec<u32>,
        priorities: Vec<f32>,
    },
    GetTexParameter {
        target: u32,
        pname: u32,
    },
    GetTexLevelParameter {
        target: u32,
        level: i32,
        pname: u32,
    },
    GetTexImage {
        target: u32,
        level: i32,
        format: u32,
        ty: u32,
        dest: Vec<u8>,
    },
    GetCompressedTexImage {
        target: u32,
        level: i32,
    },
    BindBuffer {
        target: u32,
        buffer: u32,
    },
    GenBuffers {
        n: i32,
    },
    DeleteBuffers {
        buffers: Vec<u32>,
    },
    IsBuffer {
        buffer: u32,
    },
    BufferData {
        target: u32,
        size: isize,
        data: Option<Vec<u8>>,
        usage: u32,
    },
    BufferSubData {
        target: u32,
        offset: isize,
        data: Vec<u8>,
    },
    GetBufferSubData {
        target: u32,
        offset: isize,
        size: isize,
    },
    MapBuffer {
        target: u32,
        access: u32,
    },
    UnmapBuffer {
        target: u32,
    },
    /// Not a GL command: the C ABI sends it just before UnmapBuffer with the contents of its
    /// mapped copy (when the map's access allowed writing); it replaces the contents of the
    /// buffer mapped on `target` (INVALID_OPERATION if none is mapped). Added by pixel.
    WriteMappedBuffer {
        target: u32,
        data: Vec<u8>,
    },
    GetBufferParameter {
        target: u32,
        pname: u32,
    },
    GetBufferPointer {
        target: u32,
        pname: u32,
    },
    GenQueries {
        n: i32,
    },
    DeleteQueries {
        ids: Vec<u32>,
    },
    IsQuery {
        id: u32,
    },
    BeginQuery {
        target: u32,
        id: u32,
    },
    EndQuery {
        target: u32,
    },
    GetQuery {
        target: u32,
        pname: u32,
    },
    GetQueryObject {
        id: u32,
        pname: u32,
    },
}

impl Command {
    /// Spec 2.6.3: the commands allowed between Begin and End.
    pub fn allowed_in_begin_end(&self) -> bool {
        matches!(
            self,
            Command::End
                | Command::Vertex { .. }
                | Command::Color { .. }
                | Command::SecondaryColor { .. }
                | Command::Normal { .. }
                | Command::TexCoord { .. }
                | Command::MultiTexCoord { .. }
                | Command::FogCoord { .. }
                | Command::EdgeFlag { .. }
                | Command::Index { .. }
                | Command::ArrayElement { .. }
                | Command::CallList { .. }
                | Command::CallLists { .. }
                | Command::CallListsError { .. }
                | Command::ScalarFormError { material: true }
                | Command::EvalCoord1 { .. }
                | Command::EvalCoord2 { .. }
                | Command::EvalPoint1 { .. }
                | Command::EvalPoint2 { .. }
                | Command::Material { .. }
        )
    }
    /// Spec 5.4: false for the commands executed immediately even while a list is compiled.
    pub fn is_compiled(&self) -> bool {
        !matches!(
            self,
            Command::NewList { .. }
                | Command::EndList
                | Command::GenLists { .. }
                | Command::DeleteLists { .. }
                | Command::IsList { .. }
                | Command::RenderMode { .. }
                | Command::SelectBuffer { .. }
                | Command::FeedbackBuffer { .. }
                | Command::EnableClientState { .. }
                | Command::DisableClientState { .. }
                | Command::ClientActiveTexture { .. }
                | Command::PushClientAttrib { .. }
                | Command::PopClientAttrib
                | Command::PixelStore { .. }
                | Command::VertexPointer { .. }
                | Command::NormalPointer { .. }
                | Command::ColorPointer { .. }
                | Command::SecondaryColorPointer { .. }
                | Command::IndexPointer { .. }
                | Command::TexCoordPointer { .. }
                | Command::FogCoordPointer { .. }
                | Command::EdgeFlagPointer { .. }
                | Command::InterleavedArrays { .. }
                | Command::GetError
                | Command::GetString { .. }
                | Command::GetBooleanv { .. }
                | Command::GetIntegerv { .. }
                | Command::GetFloatv { .. }
                | Command::GetDoublev { .. }
                | Command::IsEnabled { .. }
                | Command::GetLight { .. }
                | Command::GetMaterial { .. }
                | Command::GetClipPlane { .. }
                | Command::GetTexEnv { .. }
                | Command::GetTexGen { .. }
                | Command::GetPixelMap { .. }
                | Command::GetPolygonStipple { .. }
                | Command::GetPointerv { .. }
                | Command::GetMap { .. }
                | Command::Flush
                | Command::Finish
                | Command::ReadPixels { .. }
                | Command::GenTextures { .. }
                | Command::DeleteTextures { .. }
                | Command::IsTexture { .. }
                | Command::AreTexturesResident { .. }
                | Command::GetTexParameter { .. }
                | Command::GetTexLevelParameter { .. }
                | Command::GetTexImage { .. }
                | Command::GetCompressedTexImage { .. }
                | Command::BindBuffer { .. }
                | Command::GenBuffers { .. }
                | Command::DeleteBuffers { .. }
                | Command::IsBuffer { .. }
                | Command::BufferData { .. }
                | Command::BufferSubData { .. }
                | Command::GetBufferSubData { .. }
                | Command::MapBuffer { .. }
                | Command::UnmapBuffer { .. }
                | Command::WriteMappedBuffer { .. }
                | Command::GetBufferParameter { .. }
                | Command::GetBufferPointer { .. }
                | Command::GenQueries { .. }
                | Command::DeleteQueries { .. }
                | Command::IsQuery { .. }
                // BeginQuery/EndQuery are compiled (spec 5.4 does not list them).
                | Command::GetQuery { .. }
                | Command::GetQueryObject { .. }
        )
    }
    /// True for the commands that return a value to the caller (Get*, Is*, Gen*, ...).
    pub fn returns_value(&self) -> bool {
        matches!(
            self,
            Command::GenLists { .. }
                | Command::IsList { .. }
                | Command::RenderMode { .. }
                | Command::GetError
                | Command::GetString { .. }
                | Command::GetBooleanv { .. }
                | Command::GetIntegerv { .. }
                | Command::GetFloatv { .. }
                | Command::GetDoublev { .. }
                | Command::IsEnabled { .. }
                | Command::GetLight { .. }
                | Command::GetMaterial { .. }
                | Command::GetClipPlane { .. }
                | Command::GetTexEnv { .. }
                | Command::GetTexGen { .. }
                | Command::GetPixelMap { .. }
                | Command::GetPolygonStipple { .. }
                | Command::GetPointerv { .. }
                | Command::GetMap { .. }
                | Command::ReadPixels { .. }
                | Command::GenTextures { .. }
                | Command::IsTexture { .. }
                | Command::AreTexturesResident { .. }
                | Command::GetTexParameter { .. }
                | Command::GetTexLevelParameter { .. }
                | Command::GetTexImage { .. }
                | Command::GetCompressedTexImage { .. }
                | Command::GenBuffers { .. }
                | Command::IsBuffer { .. }
                | Command::GetBufferSubData { .. }
                | Command::MapBuffer { .. }
                | Command::UnmapBuffer { .. }
                | Command::GetBufferParameter { .. }
                | Command::GetBufferPointer { .. }
                | Command::GenQueries { .. }
                | Command::IsQuery { .. }
                | Command::GetQuery { .. }
                | Command::GetQueryObject { .. }
        )
    }
    /// The GL name of the command, without the `gl` prefix.
    pub fn name(&self) -> &'static str {
        match self {
            Command::Begin { .. } => "Begin",
            Command::End => "End",
            Command::Vertex { .. } => "Vertex",
            Command::Color { .. } => "Color",
            Command::SecondaryColor { .. } => "SecondaryColor",
            Command::Normal { .. } => "Normal",
            Command::TexCoord { .. } => "TexCoord",
            Command::MultiTexCoord { .. } => "MultiTexCoord",
            Command::FogCoord { .. } => "FogCoord",
            Command::EdgeFlag { .. } => "EdgeFlag",
            Command::Index { .. } => "Index",
            Command::Rect { .. } => "Rect",
            Command::DrawArrays { .. } => "DrawArrays",
            Command::DrawElements { .. } => "DrawElements",
            Command::ArrayElement { .. } => "ArrayElement",
            Command::RasterPos { .. } => "RasterPos",
            Command::WindowPos { .. } => "WindowPos",
            Command::NewList { .. } => "NewList",
            Command::EndList => "EndList",
            Command::CallList { .. } => "CallList",
            Command::CallLists { .. } => "CallLists",
            Command::ListBase { .. } => "ListBase",
            Command::GenLists { .. } => "GenLists",
            Command::DeleteLists { .. } => "DeleteLists",
            Command::IsList { .. } => "IsList",
            Command::RenderMode { .. } => "RenderMode",
            Command::SelectBuffer { .. } => "SelectBuffer",
            Command::FeedbackBuffer { .. } => "FeedbackBuffer",
            Command::InitNames => "InitNames",
            Command::LoadName { .. } => "LoadName",
            Command::PushName { .. } => "PushName",
            Command::PopName => "PopName",
            Command::PassThrough { .. } => "PassThrough",
            Command::Map1 { .. } => "Map1",
            Command::Map2 { .. } => "Map2",
            Command::MapGrid1 { .. } => "MapGrid1",
            Command::MapGrid2 { .. } => "MapGrid2",
            Command::EvalCoord1 { .. } => "EvalCoord1",
            Command::EvalCoord2 { .. } => "EvalCoord2",
            Command::EvalPoint1 { .. } => "EvalPoint1",
            Command::EvalPoint2 { .. } => "EvalPoint2",
            Command::EvalMesh1 { .. } => "EvalMesh1",
            Command::EvalMesh2 { .. } => "EvalMesh2",
            Command::Enable { .. } => "Enable",
            Command::Disable { .. } => "Disable",
            Command::EnableClientState { .. } => "EnableClientState",
            Command::DisableClientState { .. } => "DisableClientState",
            Command::MatrixMode { .. } => "MatrixMode",
            Command::LoadIdentity => "LoadIdentity",
            Command::LoadMatrix { .. } => "LoadMatrix",
            Command::MultMatrix { .. } => "MultMatrix",
            Command::LoadTransposeMatrix { .. } => "LoadTransposeMatrix",
            Command::MultTransposeMatrix { .. } => "MultTransposeMatrix",
            Command::Rotate { .. } => "Rotate",
            Command::Translate { .. } => "Translate",
            Command::Scale { .. } => "Scale",
            Command::Frustum { .. } => "Frustum",
            Command::Ortho { .. } => "Ortho",
            Command::PushMatrix => "PushMatrix",
            Command::PopMatrix => "PopMatrix",
            Command::ActiveTexture { .. } => "ActiveTexture",
            Command::ClientActiveTexture { .. } => "ClientActiveTexture",
            Command::Viewport { .. } => "Viewport",
            Command::DepthRange { .. } => "DepthRange",
            Command::ClipPlane { .. } => "ClipPlane",
            Command::ShadeModel { .. } => "ShadeModel",
            Command::FrontFace { .. } => "FrontFace",
            Command::CullFace { .. } => "CullFace",
            Command::PolygonMode { .. } => "PolygonMode",
            Command::PolygonOffset { .. } => "PolygonOffset",
            Command::PolygonStipple { .. } => "PolygonStipple",
            Command::LineWidth { .. } => "LineWidth",
            Command::LineStipple { .. } => "LineStipple",
            Command::PointSize { .. } => "PointSize",
            Command::PointParameter { .. } => "PointParameter",
            Command::Light { .. } => "Light",
            Command::LightModel { .. } => "LightModel",
            Command::Material { .. } => "Material",
            Command::ColorMaterial { .. } => "ColorMaterial",
            Command::Fog { .. } => "Fog",
            Command::Hint { .. } => "Hint",
            Command::TexEnv { .. } => "TexEnv",
            Command::TexGen { .. } => "TexGen",
            Command::Scissor { .. } => "Scissor",
            Command::AlphaFunc { .. } => "AlphaFunc",
            Command::StencilFunc { .. } => "StencilFunc",
            Command::StencilOp { .. } => "StencilOp",
            Command::StencilMask { .. } => "StencilMask",
            Command::DepthFunc { .. } => "DepthFunc",
            Command::DepthMask { .. } => "DepthMask",
            Command::BlendFunc { .. } => "BlendFunc",
            Command::BlendFuncSeparate { .. } => "BlendFuncSeparate",
            Command::BlendEquation { .. } => "BlendEquation",
            Command::BlendColor { .. } => "BlendColor",
            Command::LogicOp { .. } => "LogicOp",
            Command::ColorMask { .. } => "ColorMask",
            Command::IndexMask { .. } => "IndexMask",
            Command::ClearColor { .. } => "ClearColor",
            Command::ClearDepth { .. } => "ClearDepth",
            Command::ClearStencil { .. } => "ClearStencil",
            Command::ClearIndex { .. } => "ClearIndex",
            Command::ClearAccum { .. } => "ClearAccum",
            Command::DrawBuffer { .. } => "DrawBuffer",
            Command::ReadBuffer { .. } => "ReadBuffer",
            Command::SampleCoverage { .. } => "SampleCoverage",
            Command::PushAttrib { .. } => "PushAttrib",
            Command::PopAttrib => "PopAttrib",
            Command::PushClientAttrib { .. } => "PushClientAttrib",
            Command::PopClientAttrib => "PopClientAttrib",
            Command::PixelStore { .. } => "PixelStore",
            Command::PixelTransfer { .. } => "PixelTransfer",
            Command::PixelZoom { .. } => "PixelZoom",
            Command::PixelMap { .. } => "PixelMap",
            Command::VertexPointer { .. } => "VertexPointer",
            Command::NormalPointer { .. } => "NormalPointer",
            Command::ColorPointer { .. } => "ColorPointer",
            Command::SecondaryColorPointer { .. } => "SecondaryColorPointer",
            Command::IndexPointer { .. } => "IndexPointer",
            Command::TexCoordPointer { .. } => "TexCoordPointer",
            Command::FogCoordPointer { .. } => "FogCoordPointer",
            Command::EdgeFlagPointer { .. } => "EdgeFlagPointer",
            Command::InterleavedArrays { .. } => "InterleavedArrays",
            Command::GetError => "GetError",
            Command::CallListsError { .. } => "CallListsError",
            Command::ScalarFormError { .. } => "ScalarFormError",
            Command::GetString { .. } => "GetString",
            Command::GetBooleanv { .. } => "GetBooleanv",
            Command::GetIntegerv { .. } => "GetIntegerv",
            Command::GetFloatv { .. } => "GetFloatv",
            Command::GetDoublev { .. } => "GetDoublev",
            Command::IsEnabled { .. } => "IsEnabled",
            Command::GetLight { .. } => "GetLight",
            Command::GetMaterial { .. } => "GetMaterial",
            Command::GetClipPlane { .. } => "GetClipPlane",
            Command::GetTexEnv { .. } => "GetTexEnv",
            Command::GetTexGen { .. } => "GetTexGen",
            Command::GetPixelMap { .. } => "GetPixelMap",
            Command::GetPolygonStipple { .. } => "GetPolygonStipple",
            Command::GetPointerv { .. } => "GetPointerv",
            Command::GetMap { .. } => "GetMap",
            Command::Clear { .. } => "Clear",
            Command::Accum { .. } => "Accum",
            Command::Flush => "Flush",
            Command::Finish => "Finish",
            Command::Bitmap { .. } => "Bitmap",
            Command::DrawPixels { .. } => "DrawPixels",
            Command::CopyPixels { .. } => "CopyPixels",
            Command::ReadPixels { .. } => "ReadPixels",
            Command::TexParameter { .. } => "TexParameter",
            Command::TexImage { .. } => "TexImage",
            Command::TexSubImage { .. } => "TexSubImage",
            Command::CopyTexImage { .. } => "CopyTexImage",
            Command::CopyTexSubImage { .. } => "CopyTexSubImage",
            Command::CompressedTexImage { .. } => "CompressedTexImage",
            Command::CompressedTexSubImage { .. } => "CompressedTexSubImage",
            Command::BindTexture { .. } => "BindTexture",
            Command::GenTextures { .. } => "GenTextures",
            Command::DeleteTextures { .. } => "DeleteTextures",
            Command::IsTexture { .. } => "IsTexture",
            Command::AreTexturesResident { .. } => "AreTexturesResident",
            Command::PrioritizeTextures { .. } => "PrioritizeTextures",
            Command::GetTexParameter { .. } => "GetTexParameter",
            Command::GetTexLevelParameter { .. } => "GetTexLevelParameter",
            Command::GetTexImage { .. } => "GetTexImage",
            Command::GetCompressedTexImage { .. } => "GetCompressedTexImage",
            Command::BindBuffer { .. } => "BindBuffer",
            Command::GenBuffers { .. } => "GenBuffers",
            Command::DeleteBuffers { .. } => "DeleteBuffers",
            Command::IsBuffer { .. } => "IsBuffer",
            Command::BufferData { .. } => "BufferData",
            Command::BufferSubData { .. } => "BufferSubData",
            Command::GetBufferSubData { .. } => "GetBufferSubData",
            Command::MapBuffer { .. } => "MapBuffer",
            Command::UnmapBuffer { .. } => "UnmapBuffer",
            Command::WriteMappedBuffer { .. } => "WriteMappedBuffer",
            Command::GetBufferParameter { .. } => "GetBufferParameter",
            Command::GetBufferPointer { .. } => "GetBufferPointer",
            Command::GenQueries { .. } => "GenQueries",
            Command::DeleteQueries { .. } => "DeleteQueries",
            Command::IsQuery { .. } => "IsQuery",
            Command::BeginQuery { .. } => "BeginQuery",
            Command::EndQuery { .. } => "EndQuery",
            Command::GetQuery { .. } => "GetQuery",
            Command::GetQueryObject { .. } => "GetQueryObject",
        }
    }
}

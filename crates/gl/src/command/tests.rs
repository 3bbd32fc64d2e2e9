//! Commands are plain data: any command, built from the table with arbitrary field values,
//! survives a binary codec (postcard, the wire's) unchanged; truncated or corrupted encodings
//! are errors, never panics. Also the table's classification columns.

use std::sync::Arc;

use proptest::prelude::*;
use proptest::strategy::Union;

use super::*;
use crate::types::{ArrayBlock, ArrayKind, PixelStoreModes, Reply};

/// Arbitrary values of every field type a command holds (floats without NaN, so that equality
/// is meaningful; their bits still round-trip, see `float_bits_round_trip`).
trait Gen: Sized + std::fmt::Debug + Clone + 'static {
    fn gen() -> BoxedStrategy<Self>;
}

macro_rules! gen_any {
    ($($t:ty),*) => {$(
        impl Gen for $t {
            fn gen() -> BoxedStrategy<Self> {
                any::<$t>().boxed()
            }
        }
    )*};
}
gen_any!(bool, u8, u16, u32, i32, u64, i64);

impl Gen for f32 {
    fn gen() -> BoxedStrategy<Self> {
        use proptest::num::f32::*;
        (NORMAL | SUBNORMAL | ZERO | INFINITE | POSITIVE | NEGATIVE).boxed()
    }
}

impl Gen for f64 {
    fn gen() -> BoxedStrategy<Self> {
        use proptest::num::f64::*;
        (NORMAL | SUBNORMAL | ZERO | INFINITE | POSITIVE | NEGATIVE).boxed()
    }
}

impl<T: Gen, const N: usize> Gen for [T; N] {
    fn gen() -> BoxedStrategy<Self> {
        prop::collection::vec(T::gen(), N)
            .prop_map(|v| v.try_into().expect("N elements"))
            .boxed()
    }
}

impl<T: Gen> Gen for Vec<T> {
    fn gen() -> BoxedStrategy<Self> {
        prop::collection::vec(T::gen(), 0..12).boxed()
    }
}

impl<T: Gen> Gen for Arc<[T]> {
    fn gen() -> BoxedStrategy<Self> {
        Vec::<T>::gen().prop_map(Arc::from).boxed()
    }
}

impl<T: Gen> Gen for Option<T> {
    fn gen() -> BoxedStrategy<Self> {
        prop::option::of(T::gen()).boxed()
    }
}

impl Gen for Params {
    fn gen() -> BoxedStrategy<Self> {
        prop_oneof![
            <[i32; 4]>::gen().prop_map(Params::I),
            <[f32; 4]>::gen().prop_map(Params::F),
            <[f64; 4]>::gen().prop_map(Params::D),
        ]
        .boxed()
    }
}

impl Gen for GlError {
    fn gen() -> BoxedStrategy<Self> {
        prop_oneof![
            Just(GlError::InvalidEnum),
            Just(GlError::InvalidValue),
            Just(GlError::InvalidOperation),
            Just(GlError::StackOverflow),
            Just(GlError::StackUnderflow),
            Just(GlError::OutOfMemory),
            Just(GlError::TableTooLarge),
        ]
        .boxed()
    }
}

impl Gen for ArrayKind {
    fn gen() -> BoxedStrategy<Self> {
        prop_oneof![
            Just(ArrayKind::Vertex),
            Just(ArrayKind::Normal),
            Just(ArrayKind::Color),
            Just(ArrayKind::SecondaryColor),
            Just(ArrayKind::Index),
            Just(ArrayKind::FogCoord),
            Just(ArrayKind::EdgeFlag),
            (0u8..8).prop_map(ArrayKind::TexCoord),
        ]
        .boxed()
    }
}

impl Gen for ArrayBlock {
    fn gen() -> BoxedStrategy<Self> {
        (
            ArrayKind::gen(),
            i32::gen(),
            u32::gen(),
            u32::gen(),
            Bytes::gen(),
        )
            .prop_map(|(kind, size, ty, stride, bytes)| ArrayBlock {
                kind,
                size,
                ty,
                stride,
                bytes,
            })
            .boxed()
    }
}

impl Gen for ClientArrays {
    fn gen() -> BoxedStrategy<Self> {
        (
            i32::gen(),
            i32::gen(),
            prop::collection::vec(ArrayBlock::gen(), 0..4),
            bool::gen(),
        )
            .prop_map(|(first, count, blocks, complete)| ClientArrays {
                first,
                count,
                blocks: blocks.into(),
                complete,
            })
            .boxed()
    }
}

impl Gen for Indices {
    fn gen() -> BoxedStrategy<Self> {
        prop_oneof![
            Shared::<u32>::gen().prop_map(Indices::Client),
            (u32::gen(), u64::gen()).prop_map(|(ty, offset)| Indices::Buffer { ty, offset }),
        ]
        .boxed()
    }
}

impl Gen for PixelStoreModes {
    fn gen() -> BoxedStrategy<Self> {
        (bool::gen(), bool::gen(), <[i32; 6]>::gen())
            .prop_map(|(swap_bytes, lsb_first, v)| PixelStoreModes {
                swap_bytes,
                lsb_first,
                row_length: v[0],
                image_height: v[1],
                skip_rows: v[2],
                skip_pixels: v[3],
                skip_images: v[4],
                alignment: v[5],
            })
            .boxed()
    }
}

impl Gen for Pixels {
    fn gen() -> BoxedStrategy<Self> {
        (PixelStoreModes::gen(), Bytes::gen())
            .prop_map(|(unpack, bytes)| Pixels { unpack, bytes })
            .boxed()
    }
}

/// One strategy per row of the table, for any variant shape.
macro_rules! variant_strategy {
    ($name:ident) => {
        Just(Command::$name).boxed()
    };
    ($name:ident { $($field:ident : $ty:ty),* }) => {
        ( $(<$ty as Gen>::gen(),)* )
            .prop_map(|( $($field,)* )| Command::$name { $($field),* })
            .boxed()
    };
}

macro_rules! define_any_command {
    ($(
        $(#[$doc:meta])*
        $name:ident $({ $( $(#[$fdoc:meta])* $field:ident : $ty:ty ),* $(,)? })?
            => $handler:ident, $list:expr, inside: $inside:expr, reply: $reply:expr;
    )*) => {
        /// Any command of the table, every field arbitrary.
        fn any_command() -> impl Strategy<Value = Command> {
            Union::new(vec![ $( variant_strategy!($name $({ $($field: $ty),* })?), )* ])
        }
    };
}

for_each_command!(define_any_command);

fn encode(cmd: &Command) -> Vec<u8> {
    postcard::to_allocvec(cmd).expect("every command encodes")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    #[test]
    fn commands_round_trip(cmd in any_command()) {
        let bytes = encode(&cmd);
        let back: Command = postcard::from_bytes(&bytes).expect("decodes");
        prop_assert_eq!(&back, &cmd);
        prop_assert_eq!(encode(&back), bytes);
    }

    /// Every strict prefix of an encoding is an error (the encoding is prefix-free), and and every single-byte corruption decodes to an error or to
    /// some command, never a panic (the decoder validates what it reads).
    #[test]
    fn damaged_encodings_are_errors(cmd in any_command(), at in any::<prop::sample::Index>(), byte in any::<u8>()) {
        let bytes = encode(&cmd);
        for n in 0..bytes.len() {
            prop_assert!(postcard::from_bytes::<Command>(&bytes[..n]).is_err());
        }
        let mut bad = bytes.clone();
        let i = at.index(bad.len());
        bad[i] = byte;
        let _ = postcard::from_bytes::<Command>(&bad);
    }
}

/// NaN payloads and signed zeros survive the codec bit for bit (the derive encodes the bits).
#[test]
fn float_bits_round_trip() {
    let v = [
        f32::from_bits(0x7fc0_1234),
        -0.0,
        f32::from_bits(1),
        f32::NEG_INFINITY,
    ];
    let back: Command = postcard::from_bytes(&encode(&Command::Vertex { v })).unwrap();
    let Command::Vertex { v: w } = back else {
        panic!("{back:?}")
    };
    assert_eq!(v.map(f32::to_bits), w.map(f32::to_bits));
}

/// A huge length prefix is rejected, not allocated: the decoder never allocates more than
/// the message holds.
#[test]
fn huge_length_prefix_is_an_error() {
    let mut bytes = encode(&Command::CallLists {
        lists: vec![1, 2, 3].into(),
    });
    // Variant index, then the varint length: make the length 2^35.
    let len_at = bytes.len() - 4;
    bytes.truncate(len_at);
    bytes.extend_from_slice(&[0x80, 0x80, 0x80, 0x80, 0x80, 0x01]);
    assert!(postcard::from_bytes::<Command>(&bytes).is_err());
}

#[test]
fn names_are_the_table_rows() {
    assert_eq!(COMMAND_NAMES.len(), 184);
    let mut sorted = COMMAND_NAMES.to_vec();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), COMMAND_NAMES.len(), "duplicate row");
    assert_eq!(Command::End.name(), "End");
    assert_eq!(
        Command::Viewport {
            x: 0,
            y: 0,
            w: 1,
            h: 1
        }
        .name(),
        "Viewport"
    );
}

/// The classification columns of a few rows, against spec 5.4 and 2.6.3.
#[test]
fn table_columns_follow_the_spec() {
    let tex = |target| Command::TexImage {
        target,
        level: 0,
        internalformat: GL_RGBA as i32,
        w: 1,
        h: 1,
        d: 1,
        border: 0,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        data: None,
    };
    assert_eq!(tex(GL_TEXTURE_2D).list_mode(), ListMode::Compiled);
    assert_eq!(tex(GL_PROXY_TEXTURE_2D).list_mode(), ListMode::Immediate);
    assert_eq!(Command::Finish.list_mode(), ListMode::Immediate);
    assert_eq!(
        Command::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: 1.0
        }
        .list_mode(),
        ListMode::Immediate
    );
    assert!(Command::Material {
        face: GL_FRONT,
        pname: GL_AMBIENT,
        params: Params::F([0.0; 4])
    }
    .allowed_in_begin_end());
    assert!(Command::ScalarFormError { material: true }.allowed_in_begin_end());
    assert!(!Command::ScalarFormError { material: false }.allowed_in_begin_end());
    assert!(!Command::Enable { cap: GL_LIGHTING }.allowed_in_begin_end());
    assert!(Command::GetError.returns_value());
    assert!(!Command::Flush.returns_value());
    assert_eq!(
        crate::Context::new().execute(Command::GetError),
        Reply::Uint(0)
    );
}

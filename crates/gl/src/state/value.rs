//! State values as stored, and their conversion to the type of the glGet* command that asks
//! for them (spec 6.1.2).

/// One state value with the kind that decides its conversions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum V {
    B(bool),
    I(i64),
    /// A bit mask, kept as a GLint like Mesa does: its bits are returned unchanged by
    /// GetIntegerv (all ones is -1) and the floating-point queries return that integer.
    U(u32),
    /// An enumerant.
    E(u32),
    F(f64),
    /// A colour component, normal coordinate, depth range or depth clear value: integer
    /// queries scale [-1,1] to the full integer range (table 4.6 INT, spec 6.1.2).
    N(f64),
}

impl V {
    pub fn to_bool(self) -> bool {
        match self {
            V::B(b) => b,
            V::I(i) => i != 0,
            V::U(u) | V::E(u) => u != 0,
            V::F(f) | V::N(f) => f != 0.0,
        }
    }
    pub fn to_int(self) -> i32 {
        match self {
            V::B(b) => b as i32,
            V::I(i) => i.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            V::U(u) | V::E(u) => u as i32,
            // `as` saturates and maps NaN to 0.
            V::F(f) => f.round() as i32,
            V::N(f) => (f * 2_147_483_647.0) as i32,
        }
    }
    pub fn to_double(self) -> f64 {
        match self {
            V::B(b) => b as i32 as f64,
            V::I(i) => i as f64,
            V::U(u) => u as i32 as f64,
            V::E(u) => u as f64,
            V::F(f) | V::N(f) => f,
        }
    }
    pub fn to_float(self) -> f32 {
        self.to_double() as f32
    }
}

/// Floats as plain values.
pub fn fs<const N: usize>(v: [f32; N]) -> Vec<V> {
    v.iter().map(|&x| V::F(x as f64)).collect()
}
/// Floats as colours / normals.
pub fn ns<const N: usize>(v: [f32; N]) -> Vec<V> {
    v.iter().map(|&x| V::N(x as f64)).collect()
}
/// Integers.
pub fn is<const N: usize>(v: [i32; N]) -> Vec<V> {
    v.iter().map(|&x| V::I(x as i64)).collect()
}
/// A single value.
pub fn one(v: V) -> Vec<V> {
    vec![v]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_6_1_2() {
        assert_eq!(V::N(1.0).to_int(), i32::MAX);
        assert_eq!(V::N(-1.0).to_int(), -i32::MAX);
        assert_eq!(V::N(0.5).to_int(), 1_073_741_823);
        assert_eq!(V::F(2.5).to_int(), 3);
        assert_eq!(V::F(-2.4).to_int(), -2);
        assert_eq!(V::F(1e20).to_int(), i32::MAX);
        assert_eq!(V::U(u32::MAX).to_int(), -1);
        assert_eq!(V::U(u32::MAX).to_float(), -1.0);
        assert_eq!(V::U(0xFF).to_double(), 255.0);
        assert!(!V::F(0.0).to_bool());
        assert!(V::F(0.1).to_bool());
        assert_eq!(V::B(true).to_float(), 1.0);
        assert_eq!(V::E(0x1D01).to_int(), 0x1D01);
    }
}

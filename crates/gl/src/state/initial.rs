//! `with_initial_values!`: a state group's struct and its `Default` written as one list of
//! fields, each with its initial value (the "Initial Value" column of tables 6.5-6.32), so
//! that a field and its initial value stand on one line instead of in two lists that must
//! be kept in the same order.

/// Defines the struct `$name` with the fields listed (attributes, visibility, type) and
/// `Default` giving each field the value after its `=`.
macro_rules! with_initial_values {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $($(#[$fmeta:meta])* $fvis:vis $field:ident: $ty:ty = $init:expr,)*
        }
    ) => {
        $(#[$meta])*
        $vis struct $name {
            $($(#[$fmeta])* $fvis $field: $ty,)*
        }

        impl Default for $name {
            fn default() -> Self {
                $name {
                    $($field: $init,)*
                }
            }
        }
    };
}

pub(crate) use with_initial_values;

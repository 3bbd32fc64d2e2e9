//! glXCreateContextAttribsARB's attribute list (GLX_ARB_create_context and
//! GLX_ARB_create_context_profile): which versions, flags and profiles softgl's contexts
//! satisfy, and the error for the others.

use std::os::raw::c_int;

use crate::config::{GLX_RENDER_TYPE, GLX_RGBA_TYPE};

/// GLX_ARB_create_context(_profile) attributes.
pub const GLX_CONTEXT_MAJOR_VERSION_ARB: c_int = 0x2091;
pub const GLX_CONTEXT_MINOR_VERSION_ARB: c_int = 0x2092;
pub const GLX_CONTEXT_FLAGS_ARB: c_int = 0x2094;
pub const GLX_CONTEXT_PROFILE_MASK_ARB: c_int = 0x9126;
pub const GLX_CONTEXT_DEBUG_BIT_ARB: c_int = 1;
pub const GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB: c_int = 2;
pub const GLX_CONTEXT_CORE_PROFILE_BIT_ARB: c_int = 1;
pub const GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB: c_int = 2;

/// Why GLX_ARB_create_context refuses an attribute list (the errors its spec names).
#[derive(Debug, PartialEq, Eq)]
pub enum AttribsError {
    BadValue,
    BadMatch,
    BadProfile,
}

/// Checks a glXCreateContextAttribsARB list; Ok(render type). softgl creates OpenGL 1.0 to
/// 1.5 contexts: later versions are BadMatch ("the requested version cannot be supported"),
/// forward-compatible contexts below 3.0 BadMatch, a profile mask other than one of the two
/// profile bits GLXBadProfileARB (the mask is otherwise ignored below 3.2), unknown
/// attributes or flag bits BadValue.
pub fn check_attribs(pairs: &[(c_int, c_int)]) -> Result<c_int, AttribsError> {
    let (mut major, mut minor, mut flags, mut profile) =
        (1, 0, 0, GLX_CONTEXT_CORE_PROFILE_BIT_ARB);
    let mut render_type = GLX_RGBA_TYPE;
    for &(a, v) in pairs {
        match a {
            GLX_CONTEXT_MAJOR_VERSION_ARB => major = v,
            GLX_CONTEXT_MINOR_VERSION_ARB => minor = v,
            GLX_CONTEXT_FLAGS_ARB => flags = v,
            GLX_CONTEXT_PROFILE_MASK_ARB => profile = v,
            GLX_RENDER_TYPE => render_type = v,
            _ => return Err(AttribsError::BadValue),
        }
    }
    let valid_flags = GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB;
    if flags & !valid_flags != 0 || render_type != GLX_RGBA_TYPE {
        return Err(AttribsError::BadValue);
    }
    if profile != GLX_CONTEXT_CORE_PROFILE_BIT_ARB
        && profile != GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB
    {
        return Err(AttribsError::BadProfile);
    }
    if major < 1
        || minor < 0
        || (major, minor) > (1, 5)
        || flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB != 0
    {
        return Err(AttribsError::BadMatch);
    }
    Ok(render_type)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::GLX_COLOR_INDEX_TYPE;

    #[test]
    fn create_context_attribs_accepts_only_compatible_1x() {
        let ok = |p: &[(c_int, c_int)]| check_attribs(p);
        assert_eq!(ok(&[]), Ok(GLX_RGBA_TYPE));
        assert_eq!(
            ok(&[
                (GLX_CONTEXT_MAJOR_VERSION_ARB, 1),
                (GLX_CONTEXT_MINOR_VERSION_ARB, 5),
                (
                    GLX_CONTEXT_PROFILE_MASK_ARB,
                    GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB
                ),
                (GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_DEBUG_BIT_ARB),
            ]),
            Ok(GLX_RGBA_TYPE)
        );
        // Below 3.2 the profile mask is ignored, so a core bit with 1.x is fine.
        assert!(ok(&[(
            GLX_CONTEXT_PROFILE_MASK_ARB,
            GLX_CONTEXT_CORE_PROFILE_BIT_ARB
        )])
        .is_ok());
        let e = |p: &[(c_int, c_int)]| check_attribs(p).unwrap_err();
        assert_eq!(
            e(&[(GLX_CONTEXT_MAJOR_VERSION_ARB, 2)]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_MINOR_VERSION_ARB, 6)]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_MAJOR_VERSION_ARB, 0)]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(
                GLX_CONTEXT_FLAGS_ARB,
                GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB
            )]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_PROFILE_MASK_ARB, 0)]),
            AttribsError::BadProfile
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_PROFILE_MASK_ARB, 3)]),
            AttribsError::BadProfile
        );
        assert_eq!(e(&[(GLX_CONTEXT_FLAGS_ARB, 8)]), AttribsError::BadValue);
        assert_eq!(e(&[(0x7777, 1)]), AttribsError::BadValue);
        assert_eq!(
            e(&[(GLX_RENDER_TYPE, GLX_COLOR_INDEX_TYPE)]),
            AttribsError::BadValue
        );
    }
}

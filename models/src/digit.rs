//! Flags written as digits in serialized rows: `true` as 1, `false` as 0
//! (the CSV columns `stable`, `warm`).

/// Serialize `v` as 1 or 0 (`#[serde(serialize_with = "crate::digit::as_digit")]`).
///
/// # Errors
/// The serializer's.
pub fn as_digit<S: serde::Serializer>(v: &bool, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_u8(u8::from(*v))
}

//! Constant sizes for short kernels.
//!
//! The inner loops of the collocation block and of the banded LU run over a
//! handful of entries (the states per node, the bandwidth). With the length a
//! run-time value the compiler emits a generic loop whose bookkeeping costs
//! more than the arithmetic; with it a constant, it unrolls. [`with_constant!`]
//! expands its body once per listed size with the size bound as a constant,
//! and once more for any other size.

/// `with_constant!(n, [1, 2, 4] => |c| body)` evaluates `body` with `c` bound
/// to the literal equal to `n` when `n` is listed, else to `n` itself; the
/// body should call an `#[inline(always)]` kernel so that the constant
/// reaches its loops.
macro_rules! with_constant {
    ($value:expr, [$($size:literal),*] => |$name:ident| $body:expr) => {
        match $value {
            $($size => {
                let $name: usize = $size;
                $body
            })*
            other => {
                let $name: usize = other;
                $body
            }
        }
    };
}

pub(crate) use with_constant;

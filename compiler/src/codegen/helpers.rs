//! Literal helpers: the one place where numbers become tokens.
//!
//! Non-finite floats have no Rust literal; the importer rejects them, and [`f32_literal`] refuses
//! them again rather than emitting code that does not compile.

use proc_macro2::{Literal, TokenStream};
use quote::quote;
use sha2::{Digest, Sha256};

/// A `usize` literal without suffix (`1081`), typed by the context it lands in.
pub fn usize_literal(value: usize) -> Literal {
    Literal::usize_unsuffixed(value)
}

/// An `f32` value as an unsuffixed literal, with the sign as a separate token (`-0.25`).
///
/// Rust prints the shortest decimal that reads back as the same `f32`, so the generated weights are
/// bit-identical to the model's.
pub fn f32_literal(value: f32) -> TokenStream {
    assert!(value.is_finite(), "invariant: the importer rejects non-finite weights");
    let magnitude = Literal::f32_unsuffixed(value.abs());
    if value.is_sign_negative() && value != 0.0 {
        quote! { -#magnitude }
    } else {
        quote! { #magnitude }
    }
}

/// How weight arrays appear in the generated text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WeightText {
    /// Every value written out: the module compiles.
    #[default]
    Full,
    /// Each array replaced by its length and sha256, so a snapshot of a large model stays
    /// reviewable. Such a module is for reading, not for compiling.
    Summarised,
}

/// sha256 (lower-case hex) of the little-endian bytes of `values`.
pub fn f32_hash(values: &[f32]) -> String {
    let mut hasher = Sha256::new();
    for value in values {
        hasher.update(value.to_le_bytes());
    }
    hex(&hasher.finalize())
}

pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The initialiser of a weight array of `rows` rows of `row_len` values (`rows == 1` gives a flat
/// array).
pub fn f32_array(values: &[f32], row_len: usize, text: WeightText) -> TokenStream {
    if text == WeightText::Summarised {
        let summary = format!("{} values, sha256 {}", values.len(), f32_hash(values));
        return quote! { elided_weights!(#summary) };
    }
    let rows = values.chunks(row_len.max(1)).map(|row| {
        let items = row.iter().map(|&v| f32_literal(v));
        quote! { [#(#items),*] }
    });
    quote! { [#(#rows),*] }
}

/// A flat array initialiser (biases).
pub fn f32_vector(values: &[f32], text: WeightText) -> TokenStream {
    if text == WeightText::Summarised {
        let summary = format!("{} values, sha256 {}", values.len(), f32_hash(values));
        return quote! { elided_weights!(#summary) };
    }
    let items = values.iter().map(|&v| f32_literal(v));
    quote! { [#(#items),*] }
}

/// An integer as an unsuffixed literal, the sign a separate token (`-12`).
pub fn int_literal(value: i64) -> TokenStream {
    let magnitude = Literal::u64_unsuffixed(value.unsigned_abs());
    if value < 0 {
        quote! { -#magnitude }
    } else {
        quote! { #magnitude }
    }
}

/// sha256 (lower-case hex) of the little-endian bytes of integer `values` of `width` bytes each.
pub fn int_hash(values: &[i64], width: usize) -> String {
    let mut hasher = Sha256::new();
    for value in values {
        hasher.update(&value.to_le_bytes()[..width]);
    }
    hex(&hasher.finalize())
}

/// The initialiser of an int8 weight array of rows of `row_len` values (`rows == 1`: flat).
pub fn i8_array(values: &[i8], row_len: usize, text: WeightText) -> TokenStream {
    let wide: Vec<i64> = values.iter().map(|&v| v as i64).collect();
    if text == WeightText::Summarised {
        let summary = format!("{} values, sha256 {}", values.len(), int_hash(&wide, 1));
        return quote! { elided_weights!(#summary) };
    }
    let rows = wide.chunks(row_len.max(1)).map(|row| {
        let items = row.iter().map(|&v| int_literal(v));
        quote! { [#(#items),*] }
    });
    quote! { [#(#rows),*] }
}

/// A flat int32 array initialiser (biases, multipliers, shifts).
pub fn i32_vector(values: &[i32], text: WeightText) -> TokenStream {
    int_vector(&values.iter().map(|&v| v as i64).collect::<Vec<_>>(), 4, text)
}

/// A flat integer array initialiser of `width`-byte values (the width is only used by the
/// summary's hash).
pub fn int_vector(values: &[i64], width: usize, text: WeightText) -> TokenStream {
    if text == WeightText::Summarised {
        let summary = format!("{} values, sha256 {}", values.len(), int_hash(values, width));
        return quote! { elided_weights!(#summary) };
    }
    let items = values.iter().map(|&v| int_literal(v));
    quote! { [#(#items),*] }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_literals_round_trip_and_keep_the_sign() {
        for value in [0.0f32, -0.0, 1.0, -1.0, 0.1, -3.4028235e38, 1.0e-45, 123.456] {
            let text = f32_literal(value).to_string().replace(' ', "");
            let parsed: f32 = text.parse().expect("literal parses as f32");
            assert_eq!(parsed.to_bits() & 0x7fff_ffff, value.to_bits() & 0x7fff_ffff, "{value} -> {text}");
            assert_eq!(text.starts_with('-'), value < 0.0, "{value} -> {text}");
        }
    }

    #[test]
    fn hash_is_sha256_of_little_endian_bytes() {
        // 1.0f32 is the bytes 00 00 80 3f; `printf '\x00\x00\x80\x3f' | sha256sum` gives:
        assert_eq!(f32_hash(&[1.0]), "e00e5eb9444182f352323374ef4e08ebcb784725fdd4fd612d7730540b3e0c8c");
    }
}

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

/// sha256 (lower-case hex) of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// A flat f32 array initialiser (biases).
pub fn f32_vector(values: &[f32]) -> TokenStream {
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

/// A flat int32 array initialiser (biases, multipliers, shifts).
pub fn i32_vector(values: &[i32]) -> TokenStream {
    int_vector(&values.iter().map(|&v| v as i64).collect::<Vec<_>>())
}

/// A flat integer array initialiser.
pub fn int_vector(values: &[i64]) -> TokenStream {
    let items = values.iter().map(|&v| int_literal(v));
    quote! { [#(#items),*] }
}

/// Widest line [`pack_arrays`] makes.
const PACKED_WIDTH: usize = 100;

/// prettyplease prints a long array one element per line; this puts runs of numeric elements
/// (lines holding one literal and a comma, at the same indentation) on shared lines of at most
/// [`PACKED_WIDTH`] characters. Only whitespace changes, so the tokens are the same.
pub fn pack_arrays(text: &str) -> String {
    fn element(line: &str) -> Option<(usize, &str)> {
        let item = line.trim_start();
        let indent = line.len() - item.len();
        let literal = item.strip_suffix(',')?;
        let digits = literal.strip_prefix('-').unwrap_or(literal);
        let numeric = digits.starts_with(|c: char| c.is_ascii_digit()) && digits.chars().all(|c| c.is_ascii_alphanumeric() || c == '.' || c == '_' || c == '-' || c == '+');
        numeric.then_some((indent, item))
    }
    let mut out = String::with_capacity(text.len());
    let mut row = String::new();
    let mut row_indent = None;
    let flush = |out: &mut String, row: &mut String| {
        if !row.is_empty() {
            out.push_str(row);
            out.push('\n');
            row.clear();
        }
    };
    for line in text.lines() {
        match element(line) {
            Some((indent, item)) => {
                if row_indent != Some(indent) || row.len() + 1 + item.len() > PACKED_WIDTH {
                    flush(&mut out, &mut row);
                    row_indent = Some(indent);
                }
                if row.is_empty() {
                    row.push_str(&line[..indent]);
                } else {
                    row.push(' ');
                }
                row.push_str(item);
            }
            None => {
                flush(&mut out, &mut row);
                row_indent = None;
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    flush(&mut out, &mut row);
    out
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
    fn hash_is_sha256_of_the_bytes() {
        // 1.0f32 is the bytes 00 00 80 3f; `printf '\x00\x00\x80\x3f' | sha256sum` gives:
        assert_eq!(sha256_hex(&1.0f32.to_le_bytes()), "e00e5eb9444182f352323374ef4e08ebcb784725fdd4fd612d7730540b3e0c8c");
    }

    #[test]
    fn packing_joins_numeric_elements_only() {
        let text = "static A: [i32; 3] = [\n    1,\n    -2,\n    3.5e-3,\n];\nfn f() {\n    g(\n        x,\n    );\n}\n";
        let packed = pack_arrays(text);
        assert_eq!(packed, "static A: [i32; 3] = [\n    1, -2, 3.5e-3,\n];\nfn f() {\n    g(\n        x,\n    );\n}\n");
        let long: String = (0..100).map(|i| format!("    {i},\n")).collect();
        assert!(pack_arrays(&long).lines().all(|l| l.len() <= PACKED_WIDTH), "rows are wrapped");
        assert_eq!(pack_arrays(&long).split(',').count(), 101, "no element lost");
    }
}

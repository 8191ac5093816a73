//! [`TextLine`]: a line of text (words, decimal and hex numbers) built in a fixed buffer without
//! `core::fmt`, for firmware that reports over a serial port. `core::fmt`'s machinery keeps panic
//! paths alive that a panic-free firmware build rejects at link time (tinylidar-panic-never), and
//! costs kilobytes of flash; this is a few hundred bytes and cannot panic: a line that does not
//! fit is cut, never overrun.
//!
//! ```
//! use tinylidar_runtime::text::TextLine;
//!
//! let mut line = TextLine::<32>::new();
//! line.push(b"predict");
//! line.number(1_234_567);
//! line.hex(0x3f80_0000);
//! assert_eq!(line.as_bytes(), b"predict 1234567 3f800000");
//! ```

/// Up to `N` bytes of text.
#[derive(Debug, Clone)]
pub struct TextLine<const N: usize> {
    bytes: [u8; N],
    len: usize,
}

impl<const N: usize> Default for TextLine<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> TextLine<N> {
    /// An empty line.
    pub const fn new() -> Self {
        TextLine { bytes: [0; N], len: 0 }
    }

    /// Appends what fits of `text`.
    pub fn push(&mut self, text: &[u8]) {
        for &byte in text {
            let Some(slot) = self.bytes.get_mut(self.len) else { return };
            *slot = byte;
            // `len` < N here (the slot exists), so this cannot overflow.
            self.len = self.len.wrapping_add(1);
        }
    }

    /// Appends ` <value in decimal>`.
    pub fn number(&mut self, value: u64) {
        // u64::MAX has 20 decimal digits.
        let mut digits = [0u8; 20];
        let mut start = digits.len();
        let mut rest = value;
        for slot in digits.iter_mut().rev() {
            // A digit 0..=9: the cast cannot truncate.
            *slot = b'0'.wrapping_add((rest % 10) as u8);
            rest /= 10;
            start = start.wrapping_sub(1);
            if rest == 0 {
                break;
            }
        }
        self.push(b" ");
        self.push(digits.get(start..).unwrap_or(&[]));
    }

    /// Appends ` <value as 8 lowercase hex digits>` (an f32's bits, for example).
    pub fn hex(&mut self, value: u32) {
        const HEX: &[u8; 16] = b"0123456789abcdef";
        self.push(b" ");
        for nibble in (0..8u32).rev() {
            let digit = (value >> nibble.wrapping_mul(4)) & 0xf;
            self.push(HEX.get(digit as usize..=digit as usize).unwrap_or(&[]));
        }
    }

    /// The text so far.
    pub fn as_bytes(&self) -> &[u8] {
        self.bytes.get(..self.len).unwrap_or(&[])
    }
}

#[cfg(test)]
mod tests {
    use super::TextLine;

    #[test]
    fn numbers_at_the_edges_and_a_line_that_does_not_fit() {
        let mut line = TextLine::<64>::new();
        line.push(b"n");
        line.number(0);
        line.number(u64::MAX);
        line.hex(0);
        line.hex(u32::MAX);
        assert_eq!(line.as_bytes(), b"n 0 18446744073709551615 00000000 ffffffff");
        let mut short = TextLine::<5>::new();
        short.push(b"abc");
        short.number(12345);
        assert_eq!(short.as_bytes(), b"abc 1");
    }
}

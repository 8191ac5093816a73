//! UART0 of the AN385: an ARM CMSDK APB UART at 0x4000_4000 (QEMU: hw/char/cmsdk-apb-uart.c), which
//! QEMU connects to its first `-serial` / `-chardev` backend.
//!
//! The peripheral holds one received byte and one byte to send: no FIFO. QEMU offers the next
//! received byte only once the guest has read the previous one, so nothing is lost however slowly
//! the firmware reads; the host's bytes wait in QEMU's socket or pipe.
//!
//! Register access is the only `unsafe` in the firmware: volatile reads and writes of the UART's
//! memory-mapped registers, at addresses fixed by the board.

use core::convert::Infallible;
use core::ptr;

/// Base address of UART0 on the AN385.
const UART0_BASE: usize = 0x4000_4000;
/// Register offsets (CMSDK APB UART).
const DATA: usize = 0x00;
const STATE: usize = 0x04;
const CTRL: usize = 0x08;
const BAUDDIV: usize = 0x10;
/// STATE: a byte waits to be sent / a received byte waits to be read.
const STATE_TX_FULL: u32 = 1 << 0;
const STATE_RX_FULL: u32 = 1 << 1;
/// CTRL: transmitter and receiver enable.
const CTRL_TX_ENABLE: u32 = 1 << 0;
const CTRL_RX_ENABLE: u32 = 1 << 1;
/// The line rate the divider is set for. QEMU ignores the rate but refuses to move bytes while the
/// divider is below 16, as the hardware would.
pub const BAUD: u32 = 115_200;
const BAUD_DIVIDER: u32 = crate::CORE_CLOCK_HZ / BAUD;
const _: () = assert!(BAUD_DIVIDER >= 16, "the CMSDK UART needs a divider of at least 16");

/// UART0, enabled for both directions. Owning one is owning the peripheral: [`Uart0::take`] hands
/// it out once.
pub struct Uart0 {
    _owned: (),
}

/// Whether [`Uart0::take`] has handed out the UART (single core, no interrupts use it).
static TAKEN: core::sync::atomic::AtomicBool = core::sync::atomic::AtomicBool::new(false);

impl Uart0 {
    /// The UART, configured; `None` if it was taken before.
    pub fn take() -> Option<Self> {
        // Load then store (ARMv6-M has no atomic swap); nothing else runs while main starts.
        if TAKEN.load(core::sync::atomic::Ordering::Relaxed) {
            return None;
        }
        TAKEN.store(true, core::sync::atomic::Ordering::Relaxed);
        write_register(BAUDDIV, BAUD_DIVIDER);
        write_register(CTRL, CTRL_TX_ENABLE | CTRL_RX_ENABLE);
        Some(Uart0 { _owned: () })
    }

    /// The received byte, if one is waiting.
    pub fn try_read_byte(&mut self) -> Option<u8> {
        if read_register(STATE) & STATE_RX_FULL == 0 {
            return None;
        }
        // Reading DATA clears RX_FULL; the register's upper bits read as zero.
        Some(read_register(DATA) as u8)
    }

    /// Waits for the next received byte.
    pub fn read_byte(&mut self) -> u8 {
        loop {
            if let Some(byte) = self.try_read_byte() {
                return byte;
            }
        }
    }

    /// Fills `buf` with the next received bytes.
    pub fn read_bytes(&mut self, buf: &mut [u8]) {
        buf.iter_mut().for_each(|slot| *slot = self.read_byte());
    }

    /// Sends `bytes`.
    pub fn write_bytes(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&byte| self.write_byte(byte));
    }

    /// Sends one byte, waiting while the previous one is still in the transmitter.
    pub fn write_byte(&mut self, byte: u8) {
        while read_register(STATE) & STATE_TX_FULL != 0 {}
        write_register(DATA, u32::from(byte));
    }
}

fn read_register(offset: usize) -> u32 {
    // SAFETY: UART0_BASE + offset is one of the UART's 32-bit registers (offsets above), always
    // mapped on this board; a volatile read has no effect beyond the peripheral's documented one.
    unsafe { ptr::read_volatile((UART0_BASE + offset) as *const u32) }
}

fn write_register(offset: usize, value: u32) {
    // SAFETY: as in `read_register`; the values written are the documented ones for the register.
    unsafe { ptr::write_volatile((UART0_BASE + offset) as *mut u32, value) }
}

impl embedded_io::ErrorType for Uart0 {
    type Error = Infallible;
}

impl embedded_io::Read for Uart0 {
    /// Waits for at least one byte, then returns what has arrived without waiting again.
    fn read(&mut self, buf: &mut [u8]) -> Result<usize, Infallible> {
        let Some((first, rest)) = buf.split_first_mut() else { return Ok(0) };
        *first = self.read_byte();
        let mut count = 1;
        for slot in rest {
            match self.try_read_byte() {
                Some(byte) => *slot = byte,
                None => break,
            }
            count += 1;
        }
        Ok(count)
    }
}

impl embedded_io::ReadReady for Uart0 {
    fn read_ready(&mut self) -> Result<bool, Infallible> {
        Ok(read_register(STATE) & STATE_RX_FULL != 0)
    }
}

impl embedded_io::Write for Uart0 {
    fn write(&mut self, buf: &[u8]) -> Result<usize, Infallible> {
        self.write_bytes(buf);
        Ok(buf.len())
    }

    /// Overridden because the provided `write_all` panics if `write` returns `Ok(0)` (which this
    /// one never does), and that panic path would fail the release link (tinylidar-panic-never).
    fn write_all(&mut self, buf: &[u8]) -> Result<(), Infallible> {
        self.write_bytes(buf);
        Ok(())
    }

    /// Waits until the last byte has left the transmitter.
    fn flush(&mut self) -> Result<(), Infallible> {
        while read_register(STATE) & STATE_TX_FULL != 0 {}
        Ok(())
    }
}
